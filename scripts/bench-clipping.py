#!/usr/bin/python3
"""What clipping planes cost the stochastic mapper: a scene's frame time with
no plane, with one plane that keeps everything (the clipping code's cost
alone: the same fragments, the same image) and with the scene's own planes
("clip"; fewer fragments survive them), measured in one process with the
three windows' frames interleaved (A B C A B C ...), so that the load of a
shared machine drifts into all three alike. Each round's ratio to the
unclipped frame of the same round is a paired measurement; the table gives
the median frame time and the median and spread of the paired ratios.

    PYTHONPATH=build/lib/python3/dist-packages scripts/bench-clipping.py \\
        Examples/Scenes/bluntfin-clip.json [--size 256] [--repetitions 4] [--rounds 9]
"""
import sys

# First: spt_interleaved imports vtkspt, which prepares the offscreen window.
from spt_interleaved import make_view as make_window, read_scene, summary, time_interleaved

from vtkmodules.vtkCommonDataModel import vtkPlane, vtkPlaneCollection


def make_view(scene, size, repetitions, planes):
    window, renderer, mapper = make_window(scene, size, repetitions)
    if scene.GetNumberOfVolumes() > 1:
        volume = scene.NewMultiVolume(mapper)
    else:
        volume = scene.NewVolume(0, mapper)
    mapper.RemoveAllClippingPlanes()  # the scene's planes, if any, were given to it
    if planes is not None:
        mapper.SetClippingPlanes(planes)
    renderer.AddVolume(volume)
    return window, mapper


def main():
    args, scene = read_scene("bench-clipping", rounds=9)
    own = scene.GetClippingPlanes()
    if own.GetNumberOfItems() == 0:
        print("bench-clipping: the scene has no clip planes")
        return 1
    keep_all = vtkPlaneCollection()
    bounds = [0.0] * 6
    scene.GetVolumeBounds(bounds)
    plane = vtkPlane()
    plane.SetOrigin(0.0, 0.0, bounds[4] - 10.0 * (bounds[5] - bounds[4] + 1.0))
    plane.SetNormal(0.0, 0.0, 1.0)
    keep_all.AddItem(plane)

    configs = [("no plane", None), ("1 plane keeping everything", keep_all),
               ("the scene's %d plane(s)" % own.GetNumberOfItems(), own)]
    views = [make_view(scene, args.size, args.repetitions, planes) for _, planes in configs]
    times = time_interleaved([window for window, _ in views], args.rounds)
    print("scene %s, %dx%d, LR %d, %d rounds, frames interleaved" % (
        args.scene, args.size, args.size, args.repetitions, args.rounds))
    print("| configuration | defines | median ms | min ms | paired ratio (median) | ratio min .. max |")
    print("|---|---|---|---|---|---|")
    for index, (name, _) in enumerate(configs):
        mapper = views[index][1]
        defines = mapper.GetShaderDefines() if hasattr(mapper, "GetShaderDefines") else "?"
        defines = "clip: " + ("SPT_CLIP_PLANES " + defines.split("SPT_CLIP_PLANES ")[1].split()[0]
                              if "SPT_CLIP_PLANES" in defines else "none")
        print("| %s | %s | %.1f | %.1f | %.3f | %.3f .. %.3f |" % (
            (name, defines) + summary(times, index)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
