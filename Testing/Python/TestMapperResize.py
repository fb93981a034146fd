"""The mapper keeps drawing after its window is resized (found through
ParaView, whose screenshots at another resolution resize the window: the
reallocated ensemble textures were not re-attached, and nothing showed).
spx, LR 2, seed 1, one window resized 100 x 100 -> 200 x 200 -> 100 x 100 ->
160 x 120: after each render the image equals, pixel for pixel, that of a new
window rendered at the same size (the fixed seed makes both the same).
DISPLAY unset (OSMesa).

    TestMapperResize.py SCENE.json
"""
import sys

import vtkspt  # noqa: F401  (first: it prepares the OSMesa window)

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkRenderingCore import vtkCamera, vtkRenderer, vtkWindowToImageFilter

scene_file = sys.argv[1]
failures = []


def view():
    """A window showing spx with the mapper (LR 2, seed 1)."""
    scene = vtkspt.vtkStochasticScene()
    if not scene.ReadFile(scene_file):
        raise RuntimeError(scene.GetErrorMessage())
    renderer = vtkRenderer()
    camera = vtkCamera()
    scene.ConfigureCamera(camera)
    renderer.SetActiveCamera(camera)
    mapper = vtkspt.vtkStochasticTetrahedraMapper()
    mapper.SetRepetitionCount(2)
    mapper.SetSeed(1)
    renderer.AddVolume(scene.NewVolume(0, mapper))
    window = vtkspt.NewRenderWindow()
    window.AddRenderer(renderer)
    return window


def render(window, size):
    window.SetSize(*size)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ShouldRerenderOff()
    grab.ReadFrontBufferOff()
    grab.Update()
    return vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).astype(int)


resized = view()
for size in ([100, 100], [200, 200], [100, 100], [160, 120]):
    image = render(resized, size)
    fresh = render(view(), size)
    covered = (image.max(axis=1) > 2).mean()
    same = image.shape == fresh.shape and numpy.array_equal(image, fresh)
    ok = same and covered > 0.1
    print("%s: %d x %d: covered %.3f, %s a new window's image"
          % ("ok" if ok else "ERROR", size[0], size[1], covered, "equal to" if same else "NOT"))
    if not ok:
        failures.append(size)
sys.exit(1 if failures else 0)
