"""The mapper renders from Python with no X server and nothing preloaded by the
user (ctest runs it with DISPLAY unset):

- `import vtkspt` first, then a plain vtkRenderWindow() is the OSMesa window
  (the EGL window with SPT_RENDER_WINDOW=egl, or on a machine whose EGL has a
  GPU);
- spx (Examples/Scenes/spx.json, 200 x 200, LR 16, seed 1: the C++ test
  TestStochasticSPX's settings, its estimator named: stratified-coverage)
  matches that test's baseline through VTK's image comparison
  (vtkmodules.test.Testing, vtkImageDifference, threshold 0.15 as
  vtkRegressionTestImage) and the C++ test's strict one (sptStrictImageCompare.h:
  RMSE at most 1 level of 255, at most 0.5 % of the pixels more than 16 levels
  off), and so does the factory's window;
- twice the extinction does not match it (the comparison can fail: VTK's
  comparison alone passes it, and even four times the extinction, against
  this smooth baseline; the strict one fails it, RMSE about 7 levels);
- the float ensemble, read into numpy, is the image in the window: over a
  black background each 8-bit channel is the premultiplied colour times 255.

    TestHeadlessMapper.py SCENE.json BASELINE.png OUTPUT_DIR
"""
import os
import sys

if os.environ.get("DISPLAY"):
    print("ERROR: run this test with DISPLAY unset (it checks rendering without an X server)")
    sys.exit(1)

import vtkspt  # noqa: E402  (first: it prepares the OSMesa window)

import numpy  # noqa: E402
from vtkmodules.test import Testing  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkImageData  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402
from vtkmodules.vtkRenderingCore import (vtkCamera, vtkRenderer,  # noqa: E402
                                         vtkRenderWindow, vtkWindowToImageFilter)

scene_file, baseline, output_dir = sys.argv[1:4]
_factory = vtkspt.vtkOffscreenRenderWindowFactory
EXPECTED = ("vtkHeadlessEGLRenderWindow"
            if _factory.GetBackendFromEnvironment() == _factory.EGL else "vtkOSMesaRenderWindow")
os.makedirs(output_dir, exist_ok=True)
Testing.VTK_TEMP_DIR = output_dir
SIZE, REPETITIONS, THRESHOLD = 200, 16, 0.15
failures = []


def check(ok, what):
    print(("ok: " if ok else "ERROR: expected ") + what)
    if not ok:
        failures.append(what)


def render(window, extinction_scale=1.0):
    """spx into window as TestStochasticMapperScene renders it; the mapper."""
    scene = vtkspt.vtkStochasticScene()
    if not scene.ReadFile(scene_file):
        raise RuntimeError(scene.GetErrorMessage())
    scene.SetSize(SIZE, SIZE * scene.GetHeight() // scene.GetWidth())
    renderer = vtkRenderer()
    background = [0.0, 0.0, 0.0]
    scene.GetBackground(background)
    renderer.SetBackground(background)
    camera = vtkCamera()
    scene.ConfigureCamera(camera)
    renderer.SetActiveCamera(camera)
    mapper = vtkspt.vtkStochasticTetrahedraMapper()
    mapper.SetRepetitionCount(REPETITIONS)
    mapper.SetSeed(1)
    mapper.SetEstimatorToStratifiedCoverage()  # the baseline's, never the default
    volume = scene.NewVolume(0, mapper)
    prop = volume.GetProperty()
    prop.SetScalarOpacityUnitDistance(prop.GetScalarOpacityUnitDistance() / extinction_scale)
    renderer.AddVolume(volume)
    window.SetSize(scene.GetWidth(), scene.GetHeight())
    window.AddRenderer(renderer)
    window.Render()
    return mapper


def strictly_matches(window, name):
    """The C++ test's strict comparison (sptStrictImageCompare.h)."""
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.ShouldRerenderOff()
    grab.Update()
    reader = vtkPNGReader()
    reader.SetFileName(baseline)
    reader.Update()
    image = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).astype(float)
    base = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()).astype(float)[:, :3]
    if image.shape != base.shape:
        print("      %s: image %s, baseline %s" % (name, image.shape, base.shape))
        return False
    difference = numpy.abs(image - base)
    rmse = numpy.sqrt((difference ** 2).mean())
    steps = (difference.max(axis=1) > 16).mean()
    print("      %s: strict comparison: RMSE %.4f levels (limit 1), %.4f %% of the pixels "
          "more than 16 levels off (limit 0.5 %%)" % (name, rmse, 100 * steps))
    return rmse <= 1.0 and steps <= 0.005


def compare_image(window):
    """Testing.compareImage on the image already drawn: its comparison (the back
    buffer, then the front buffer), without the render its window-to-image
    filter adds before each read (the mapper would draw its ensemble again)."""
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.ShouldRerenderOff()
    grab.Update()
    try:
        Testing.compareImageWithSavedImage(grab, baseline, threshold=THRESHOLD)
    except RuntimeError:
        grab.ReadFrontBufferOn()
        grab.Update()
        Testing.compareImageWithSavedImage(grab, baseline, threshold=THRESHOLD)


def matches(window, name):
    """VTK's regression comparison against the C++ baseline, and the strict one."""
    try:
        compare_image(window)
    except RuntimeError as error:
        print("      %s: %s" % (name, str(error).strip()))
        return False
    finally:
        sys.tracebacklimit = 1000  # the comparison sets it to 0 on a failure
    return strictly_matches(window, name)


# A plain vtkRenderWindow, as a VTK user would write it.
window = vtkRenderWindow()
check(window.GetClassName() == EXPECTED,
      "vtkRenderWindow() is %s with no DISPLAY (got %s)" % (EXPECTED, window.GetClassName()))
window.SetMultiSamples(0)  # one sample per pixel, as the baseline's window
mapper = render(window)
check(mapper.GetAccumulatedRepetitionCount() == REPETITIONS,
      "the mapper rendered %d repetitions (got %d)"
      % (REPETITIONS, mapper.GetAccumulatedRepetitionCount()))
check(matches(window, "vtkRenderWindow"), "the image matches TestStochasticSPX.png")

# The ensemble as numpy: the window shows it over black.
ensemble = vtkImageData()
check(mapper.GetLastImage(ensemble), "GetLastImage gives the last ensemble")
rgba = vtk_to_numpy(ensemble.GetPointData().GetArray("RGBA"))
dims = ensemble.GetDimensions()
grab = vtkWindowToImageFilter()
grab.SetInput(window)
grab.ReadFrontBufferOff()
grab.ShouldRerenderOff()  # the image the ensemble was drawn into
grab.Update()
pixels = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).astype(float)
check(rgba.dtype == numpy.float32 and rgba.shape == (SIZE * SIZE, 4)
      and dims[0] == SIZE and dims[1] == SIZE,
      "a float32 RGBA array of %d x %d pixels (got %s %s, %s)"
      % (SIZE, SIZE, rgba.dtype, rgba.shape, dims))
covered = rgba[:, 3] > 0.01
check(0.05 < covered.mean() < 0.95 and rgba.min() >= 0.0 and rgba[:, 3].max() <= 1.0,
      "part of the image is covered, coverage in [0, 1] (covered %.3f)" % covered.mean())
difference = numpy.abs(pixels[:, :3] - 255.0 * rgba[:, :3])
check(difference.max() <= 1.0,
      "each 8-bit pixel is 255 x the ensemble's colour, up to rounding (max difference %.3f)"
      % difference.max())
print("      mean RGBA over the covered pixels:", rgba[covered].mean(axis=0))

# The factory's window gives the same image; twice the extinction does not.
factory_window = vtkspt.NewRenderWindow()
check(factory_window.GetClassName() == EXPECTED,
      "vtkspt.NewRenderWindow() is %s" % EXPECTED)
render(factory_window)
check(matches(factory_window, "NewRenderWindow"), "the factory's image matches it too")
denser = vtkspt.vtkOffscreenRenderWindowFactory.NewRenderWindow()
render(denser, extinction_scale=2.0)
check(not matches(denser, "twice the extinction"),
      "twice the extinction does NOT match it (the comparison can fail)")

sys.exit(1 if failures else 0)
