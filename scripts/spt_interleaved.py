"""What scripts/bench-clipping.py and scripts/bench-shading.py share: a view
of a scene through the stochastic mapper in its own offscreen window, and the
frames of several views timed interleaved (A B C A B C ...), so that the load
of a shared machine drifts into all of them alike; each round's ratio to the
first view's frame of the same round is a paired measurement."""
import argparse
import statistics
import sys
import time

import vtkspt  # first: it prepares the offscreen window

from vtkmodules.vtkRenderingCore import vtkCamera, vtkRenderer


def read_scene(name, rounds, extra=()):
    """The command line (SCENE --size --repetitions --rounds, and extra's
    (flag, default) options) and the scene read at that size; exits with the
    scene's error message if it cannot be read."""
    parser = argparse.ArgumentParser(prog=name)
    parser.add_argument("scene")
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--repetitions", type=int, default=4)
    parser.add_argument("--rounds", type=int, default=rounds)
    for flag, default in extra:
        parser.add_argument(flag, default=default)
    args = parser.parse_args()
    scene = vtkspt.vtkStochasticScene()
    if not scene.ReadFile(args.scene):
        print(name + ": " + scene.GetErrorMessage())
        sys.exit(1)
    scene.SetSize(args.size, args.size)
    return args, scene


def make_view(scene, size, repetitions):
    """A window, its renderer and a mapper at the scene's camera and
    background: LR repetitions per frame, seed 1, no progressive refinement.
    The caller adds the volume to the renderer."""
    window = vtkspt.vtkOffscreenRenderWindowFactory.NewRenderWindow()
    window.SetSize(size, size)
    renderer = vtkRenderer()
    background = [0.0, 0.0, 0.0]
    scene.GetBackground(background)
    renderer.SetBackground(background)
    camera = vtkCamera()
    scene.ConfigureCamera(camera)
    renderer.SetActiveCamera(camera)
    window.AddRenderer(renderer)
    mapper = vtkspt.vtkStochasticTetrahedraMapper()
    mapper.SetRepetitionCount(repetitions)
    mapper.SetSeed(1)
    mapper.ProgressiveRefinementOff()
    return window, renderer, mapper


def time_interleaved(windows, rounds):
    """Each window's frame times in ms, after one warm-up frame each (uploads,
    shader compilation), the windows taken in turn in every round."""
    for window in windows:
        window.Render()
    times = [[] for _ in windows]
    for _ in range(rounds):
        for index, window in enumerate(windows):
            start = time.perf_counter()
            window.Render()
            times[index].append(1000.0 * (time.perf_counter() - start))
    return times


def summary(times, index):
    """(median ms, min ms, median paired ratio, min ratio, max ratio) of view
    index against view 0, round by round."""
    ratios = [t / u for t, u in zip(times[index], times[0])]
    return (statistics.median(times[index]), min(times[index]), statistics.median(ratios),
            min(ratios), max(ratios))
