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
import argparse
import statistics
import sys
import time

import vtkspt  # first: it prepares the offscreen window

from vtkmodules.vtkRenderingCore import vtkCamera, vtkRenderer, vtkVolumeProperty

CONFIGURATIONS = ("unshaded", "cell normals", "point normals")


def make_view(scene, size, repetitions, estimator, configuration):
    window = vtkspt.vtkOffscreenRenderWindowFactory.NewRenderWindow()
    window.SetSize(size, size)
    renderer = vtkRenderer()
    background = [0.0, 0.0, 0.0]
    scene.GetBackground(background)
    renderer.SetBackground(background)
    camera = vtkCamera()
    scene.ConfigureCamera(camera)
    renderer.SetActiveCamera(camera)
    mapper = vtkspt.vtkStochasticTetrahedraMapper()
    mapper.SetRepetitionCount(repetitions)
    mapper.SetSeed(1)
    mapper.ProgressiveRefinementOff()
    getattr(mapper, "SetEstimatorTo" + estimator)()
    volume = scene.NewVolume(0, mapper)
    # Its own copy of the property: the views must not share a change.
    shading = vtkVolumeProperty()
    shading.DeepCopy(volume.GetProperty())
    shading.SetShade(configuration != "unshaded")
    volume.SetProperty(shading)
    mapper.SetPointNormals(configuration == "point normals")
    renderer.AddVolume(volume)
    window.AddRenderer(renderer)
    return window, mapper


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("scene")
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--repetitions", type=int, default=4)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--estimators", default="StratifiedCoverage,TrackLength")
    args = parser.parse_args()

    scene = vtkspt.vtkStochasticScene()
    if not scene.ReadFile(args.scene):
        print("bench-shading: " + scene.GetErrorMessage())
        return 1
    scene.SetSize(args.size, args.size)
    print("scene %s, %dx%d, LR %d, %d rounds, frames interleaved" % (
        args.scene, args.size, args.size, args.repetitions, args.rounds))
    print("| estimator | configuration | defines | median ms | min ms | paired ratio (median) "
          "| ratio min .. max |")
    print("|---|---|---|---|---|---|---|")
    for estimator in args.estimators.split(","):
        views = [make_view(scene, args.size, args.repetitions, estimator, configuration)
                 for configuration in CONFIGURATIONS]
        for window, _ in views:
            window.Render()  # warm-up: uploads, shader compilation
        times = [[] for _ in CONFIGURATIONS]
        for _ in range(args.rounds):
            for index, (window, _) in enumerate(views):
                start = time.perf_counter()
                window.Render()
                times[index].append(1000.0 * (time.perf_counter() - start))
        for index, configuration in enumerate(CONFIGURATIONS):
            ratios = [t / u for t, u in zip(times[index], times[0])]
            defines = views[index][1].GetShaderDefines()
            shown = " ".join(d for d in ("SPT_SHADE", "SPT_POINT_NORMALS") if d in defines)
            print("| %s | %s | %s | %.1f | %.1f | %.3f | %.3f .. %.3f |" % (
                estimator, configuration, shown or "-", statistics.median(times[index]),
                min(times[index]), statistics.median(ratios), min(ratios), max(ratios)))
        sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
