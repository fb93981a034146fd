#!/usr/bin/python3
"""What shading costs the stochastic mapper: a shaded scene's frame time
unshaded, shaded with cell normals and shaded with point normals, measured in
one process with the three windows' frames interleaved (A B C A B C ...), so
that the load of a shared machine drifts into all three alike. Each round's
ratio to the unshaded frame of the same round is a paired measurement; the
table gives the median frame time and the median and spread of the paired
ratios, per estimator.

    PYTHONPATH=build/lib/python3/dist-packages scripts/bench-shading.py \\
        Examples/Scenes/bluntfin-shaded-point.json [--size 256] [--repetitions 4] \\
        [--rounds 5] [--estimators StratifiedCoverage,TrackLength]
"""
import sys

# First: spt_interleaved imports vtkspt, which prepares the offscreen window.
from spt_interleaved import make_view as make_window, read_scene, summary, time_interleaved

from vtkmodules.vtkRenderingCore import vtkVolumeProperty

CONFIGURATIONS = ("unshaded", "cell normals", "point normals")


def make_view(scene, size, repetitions, estimator, configuration):
    window, renderer, mapper = make_window(scene, size, repetitions)
    getattr(mapper, "SetEstimatorTo" + estimator)()
    volume = scene.NewVolume(0, mapper)
    # Its own copy of the property: the views must not share a change.
    shading = vtkVolumeProperty()
    shading.DeepCopy(volume.GetProperty())
    shading.SetShade(configuration != "unshaded")
    volume.SetProperty(shading)
    mapper.SetPointNormals(configuration == "point normals")
    renderer.AddVolume(volume)
    return window, mapper


def main():
    args, scene = read_scene("bench-shading", rounds=5,
                             extra=[("--estimators", "StratifiedCoverage,TrackLength")])
    print("scene %s, %dx%d, LR %d, %d rounds, frames interleaved" % (
        args.scene, args.size, args.size, args.repetitions, args.rounds))
    print("| estimator | configuration | defines | median ms | min ms | paired ratio (median) "
          "| ratio min .. max |")
    print("|---|---|---|---|---|---|---|")
    for estimator in args.estimators.split(","):
        views = [make_view(scene, args.size, args.repetitions, estimator, configuration)
                 for configuration in CONFIGURATIONS]
        times = time_interleaved([window for window, _ in views], args.rounds)
        for index, configuration in enumerate(CONFIGURATIONS):
            defines = views[index][1].GetShaderDefines()
            shown = " ".join(d for d in ("SPT_SHADE", "SPT_POINT_NORMALS") if d in defines)
            print("| %s | %s | %s | %.1f | %.1f | %.3f | %.3f .. %.3f |" % (
                (estimator, configuration, shown or "-") + summary(times, index)))
        sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
