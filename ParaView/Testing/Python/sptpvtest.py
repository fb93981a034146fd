"""Helpers shared by the plugin's pvbatch tests: arguments, the scenes, images.

The scenes follow the main project's scene files (Examples/Scenes/*.json): the
same transfer functions, unit distance and camera moves, read from the JSON, so
the plugin and spt-render show the same volume.
"""
import argparse
import json
import os
import sys

# pvpython of a python3-paraview unpacked outside /usr (scripts/test-paraview
# does that: it conflicts with python3-vtk9) puts the system's dist-packages,
# where Debian's VTK 9.1 Python lives, ahead of PYTHONPATH; importing those
# modules into ParaView's VTK 9.2 crashes. Keep PYTHONPATH first. (pvbatch, and
# pvpython of an installed python3-paraview, need nothing.)
for _entry in reversed([p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]):
    _entry = os.path.abspath(_entry)
    sys.path[:] = [_entry] + [p for p in sys.path if os.path.abspath(p) != _entry]

import paraview.simple  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import (ColorBy, CreateRenderView, GetActiveCamera,  # noqa: E402
                             GetColorTransferFunction, GetOpacityTransferFunction, GroupDatasets,
                             LoadPlugin, SaveScreenshot, Show, Transform,
                             XMLUnstructuredGridReader)

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", "..", ".."))


def parse_args(description, extra=None):
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--plugin", default=os.environ.get("SPT_PARAVIEW_PLUGIN", ""),
                        help="StochasticTetra.so to load (not needed when it is on PV_PLUGIN_PATH)")
    parser.add_argument("--data-dir", default=os.environ.get(
        "SPT_DATA_DIR", os.path.join(REPO, "..", "shared", "data")),
        help="folder with bluntfin.vtu (default: ../shared/data next to the checkout)")
    parser.add_argument("--baseline-dir", default=os.path.join(HERE, "..", "Data", "Baseline"))
    parser.add_argument("--output-dir", default=os.environ.get("TMPDIR", "/tmp"),
                        help="where test images (and failed comparisons) are written")
    if extra:
        extra(parser)
    args = parser.parse_args()
    os.makedirs(args.output_dir, exist_ok=True)
    return args


def fail(message):
    print("FAIL: " + message, flush=True)
    sys.exit(1)


def check(condition, message):
    print(("ok:   " if condition else "FAIL: ") + message, flush=True)
    if not condition:
        sys.exit(1)


def load_plugin(path):
    """Loads the plugin unless PV_PLUGIN_PATH already did (on every rank)."""
    if servermanager.ProxyManager().GetPrototypeProxy("representations",
                                                      "StochasticVolumeRepresentation"):
        print("plugin already loaded (PV_PLUGIN_PATH)")
        return
    if not path:
        fail("the plugin is not loaded: pass --plugin PATH or set PV_PLUGIN_PATH")
    LoadPlugin(path, remote=False, ns=globals())
    check(servermanager.ProxyManager().GetPrototypeProxy(
        "representations", "StochasticVolumeRepresentation") is not None,
        "LoadPlugin(%s) defines the Stochastic Volume representation" % path)


def read_scene(name):
    with open(os.path.join(REPO, "Examples", "Scenes", name)) as f:
        return json.load(f)


def make_view(size):
    # The scene's camera, not the reset simple.Render() does on a first render.
    paraview.simple._DisableFirstRenderCameraReset()
    view = CreateRenderView()
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    # FXAA (on by default) smooths the stochastic noise; in parallel runs it is
    # applied to the composited image, which correlates neighbouring pixels.
    view.UseFXAA = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    return view


def read_grid(data_dir, name="bluntfin.vtu"):
    path = os.path.join(data_dir, name)
    if not os.path.isfile(path):
        fail("dataset not found: %s (set --data-dir or SPT_DATA_DIR)" % path)
    return XMLUnstructuredGridReader(FileName=[path])


def two_volumes(reader):
    """bluntfin and a moved copy that passes through it, as two blocks."""
    moved = Transform(Input=reader)
    moved.Transform.Translate = [6.0, 2.0, 1.5]
    moved.Transform.Rotate = [0.0, 0.0, 30.0]
    return GroupDatasets(Input=[reader, moved])


def show_stochastic(source, view, volume, repetitions=16, seed=1, unit_scale=1.0):
    """Shows source as "Stochastic Volume" with the transfer functions of one
    volume of a scene file; unit_scale multiplies its unit distance."""
    display = Show(source, view)
    display.SetRepresentationType("Stochastic Volume")
    array = volume["array"]
    ColorBy(display, ("POINTS", array))
    lut = GetColorTransferFunction(array)
    lut.ColorSpace = "RGB"  # the scene files' colour nodes are linear in RGB
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RGBPoints = [x for node in volume["color"] for x in node]
    opacity = GetOpacityTransferFunction(array)
    opacity.Points = [x for node in volume["opacity"] for x in (node[0], node[1], 0.5, 0.0)]
    display.LookupTable = lut
    display.ScalarOpacityFunction = opacity
    display.ScalarOpacityUnitDistance = volume.get("unit_distance", 1.0) * unit_scale
    display.RepetitionCount = repetitions
    display.Seed = seed
    display.ProgressiveRefinement = 0
    display.DepthMode = "Sampled"
    return display


def place_camera(view, camera):
    """The scene's camera moves, from VTK's default view (down -z, +y up)."""
    view.CameraPosition = [0.0, 0.0, 1.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.ResetCamera(False)
    cam = GetActiveCamera()
    cam.Azimuth(camera.get("azimuth", 0.0))
    cam.Elevation(camera.get("elevation", 0.0))
    cam.Zoom(camera.get("zoom", 1.0))
    view.CameraParallelProjection = 0


def screenshot(view, path):
    """Renders the view (once) and writes it as an 8-bit RGB PNG."""
    SaveScreenshot(path, view, ImageResolution=list(view.ViewSize), TransparentBackground=0)
    return path


def read_png(path):
    """The PNG as a float array (height, width, 3) in [0, 1]."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    values = vtk_to_numpy(image.GetPointData().GetScalars()).astype("float64") / 255.0
    return values.reshape(h, w, -1)[:, :, :3]


def compare_with_baseline(path, baseline, threshold, output_dir):
    """ParaView's (VTK's) regression comparison; returns the error, raises on failure."""
    from vtkmodules.test import Testing
    from vtkmodules.vtkIOImage import vtkPNGReader
    Testing.VTK_TEMP_DIR = output_dir
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    Testing.compareImageWithSavedImage(reader, baseline, threshold)


def image_error(path, baseline):
    """vtkImageDifference's thresholded error (what compare_with_baseline tests)."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.vtkImagingCore import vtkImageDifference
    readers = []
    for p in (path, baseline):
        r = vtkPNGReader()
        r.SetFileName(p)
        r.Update()
        readers.append(r)
    diff = vtkImageDifference()
    diff.SetInputConnection(readers[0].GetOutputPort())
    diff.SetImageConnection(readers[1].GetOutputPort())
    diff.Update()
    return diff.GetThresholdedError()


def coverage_fraction(image):
    """Fraction of pixels that are not background (black)."""
    return float((image.max(axis=2) > 2.0 / 255.0).mean())


QUANTUM = 1.0 / 255.0


def agreement(test, reference, test_noise, reference_noise=None, label=""):
    """Whether test and reference are estimates of the same expected image.

    test_noise and reference_noise are pairs of independent estimates (seeds 1
    and 2) with the noise of test and of reference (reference_noise defaults to
    test_noise). Per channel, over the pixels any image covers,

        D = MSE(test, ref) - MSE(test_noise)/2 - MSE(reference_noise)/2

    estimates the squared bias: E[MSE(test, ref)] = Var(test) + Var(ref) + b^2
    and E[MSE(a pair)] = 2 Var. The noise of the pixels is independent, so D
    has the standard error SE = std(d) / sqrt(N) of its per-pixel terms d, and
    the check is D <= 3 SE + (1/255)^2, i.e.

        RMSE(test, ref) <= bound = sqrt(MSE(test_noise)/2 + MSE(reference_noise)/2
                                        + 3 SE + (1/255)^2)

    (three standard errors; one 8-bit step for rounding and compositing 8-bit
    images). The bias estimate printed is sqrt(max(D, 0)).
    """
    import numpy
    reference_noise = test_noise if reference_noise is None else reference_noise
    images = (test, reference) + tuple(test_noise) + tuple(reference_noise)
    mask = numpy.maximum.reduce(images).max(axis=2) > 0.0
    n = int(mask.sum())
    d_test = (test[mask] - reference[mask]) ** 2
    noise_test = (test_noise[1][mask] - test_noise[0][mask]) ** 2
    noise_ref = (reference_noise[1][mask] - reference_noise[0][mask]) ** 2
    d = d_test - 0.5 * noise_test - 0.5 * noise_ref
    ok = True
    print("      %s, %d pixels:" % (label, n))
    print("        channel  RMSE(test,ref)  noise RMSE test/ref  bound    bias estimate  D/SE")
    for c, name in enumerate("RGB"):
        mean_d = d[:, c].mean()
        se = d[:, c].std(ddof=1) / numpy.sqrt(n)
        rmse = numpy.sqrt(d_test[:, c].mean())
        bound = numpy.sqrt(max(0.0, 0.5 * noise_test[:, c].mean() + 0.5 * noise_ref[:, c].mean()
                               + 3.0 * se + QUANTUM ** 2))
        passed = bool(mean_d <= 3.0 * se + QUANTUM ** 2)
        ok &= passed
        print("        %s        %.5f         %.5f / %.5f    %.5f  %.5f        %+7.1f  %s"
              % (name, rmse, numpy.sqrt(0.5 * noise_test[:, c].mean()),
                 numpy.sqrt(0.5 * noise_ref[:, c].mean()), bound, numpy.sqrt(max(0.0, mean_d)),
                 mean_d / se if se > 0 else 0.0, "ok" if passed else "OUT OF BOUND"))
    return ok
