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
import argparse
import statistics
import sys
import time

import vtkspt  # first: it prepares the offscreen window

from vtkmodules.vtkCommonDataModel import vtkPlane, vtkPlaneCollection
from vtkmodules.vtkRenderingCore import vtkCamera, vtkRenderer


def make_view(scene, size, repetitions, planes):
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
    if scene.GetNumberOfVolumes() > 1:
        volume = scene.NewMultiVolume(mapper)
    else:
        volume = scene.NewVolume(0, mapper)
    mapper.RemoveAllClippingPlanes()  # the scene's planes, if any, were given to it
    if planes is not None:
        mapper.SetClippingPlanes(planes)
    renderer.AddVolume(volume)
    window.AddRenderer(renderer)
    return window, mapper


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("scene")
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--repetitions", type=int, default=4)
    parser.add_argument("--rounds", type=int, default=9)
    args = parser.parse_args()

    scene = vtkspt.vtkStochasticScene()
    if not scene.ReadFile(args.scene):
        print("bench-clipping: " + scene.GetErrorMessage())
        return 1
    scene.SetSize(args.size, args.size)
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
    for window, _ in views:
        window.Render()  # warm-up: uploads, shader compilation
    times = [[] for _ in configs]
    for _ in range(args.rounds):
        for index, (window, _) in enumerate(views):
            start = time.perf_counter()
            window.Render()
            times[index].append(1000.0 * (time.perf_counter() - start))
    print("scene %s, %dx%d, LR %d, %d rounds, frames interleaved" % (
        args.scene, args.size, args.size, args.repetitions, args.rounds))
    print("| configuration | defines | median ms | min ms | paired ratio (median) | ratio min .. max |")
    print("|---|---|---|---|---|---|")
    for index, (name, _) in enumerate(configs):
        ratios = [t / u for t, u in zip(times[index], times[0])]
        mapper = views[index][1]
        defines = mapper.GetShaderDefines() if hasattr(mapper, "GetShaderDefines") else "?"
        defines = "clip: " + ("SPT_CLIP_PLANES " + defines.split("SPT_CLIP_PLANES ")[1].split()[0]
                              if "SPT_CLIP_PLANES" in defines else "none")
        print("| %s | %s | %.1f | %.1f | %.3f | %.3f .. %.3f |" % (
            name, defines, statistics.median(times[index]), min(times[index]),
            statistics.median(ratios), min(ratios), max(ratios)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
