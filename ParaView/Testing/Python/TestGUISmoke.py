"""Run inside the paraview GUI (`paraview --script=TestGUISmoke.py`) by
TestGUISmokeDriver.py: the plugin comes from PV_PLUGIN_PATH; opens bluntfin in
the GUI's render view, switches it to "Stochastic Volume" with the settings of
the pvbatch baseline (TestStochasticVolume.py: Density, the transfer functions
and camera of Examples/Scenes/bluntfin.json, the Plain estimator, LR 16, seed
1, 256 x 256, no FXAA), renders, saves a screenshot and compares it with
StochasticVolumeBluntfin.png (vtkImageDifference, threshold 0.003, as the
pvbatch test); twice the extinction must not match; a screenshot at another
resolution (200 x 150) shows the volume too; a Contour (Density 2.0) at
Opacity 0.4 is taken into the volume's buffer and shows. Settings come from the environment (the GUI passes no
arguments to the script): SPT_DATA_DIR, SPT_GUI_BASELINE, SPT_GUI_OUTPUT_DIR,
SPT_GUI_SCRIPT_DIR (this folder).
Every check prints "ok:" or "FAIL:"; the last line says all passed.
"""
import os
import sys

# The GUI runs the script with no __file__: the driver names its folder.
sys.path.insert(0, os.environ["SPT_GUI_SCRIPT_DIR"])
import sptpvtest as t  # noqa: E402

import paraview.simple  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import (ColorBy, Contour, GetActiveViewOrCreate, GetLayout, Hide,  # noqa: E402
                             SaveScreenshot, Show)

SIZE = [256, 256]
THRESHOLD = 0.003


def main():
    output_dir = os.environ["SPT_GUI_OUTPUT_DIR"]
    baseline = os.environ["SPT_GUI_BASELINE"]
    os.makedirs(output_dir, exist_ok=True)
    t.check(servermanager.ProxyManager().GetPrototypeProxy(
        "representations", "StochasticVolumeRepresentation") is not None,
        "the GUI loaded the plugin from PV_PLUGIN_PATH")

    # The scene's camera, not the reset of a first render (as make_view).
    paraview.simple._DisableFirstRenderCameraReset()
    view = GetActiveViewOrCreate("RenderView")
    # The render window at the baseline's size (synchronously; PreviewMode
    # resizes the widget only once Qt's event loop runs). A screenshot at
    # another resolution than the window's shows no Stochastic Volume in the
    # GUI (ParaView/README.md, "Not done"), so the two must agree.
    GetLayout(view).SetSize(*SIZE)
    view.OrientationAxesVisibility = 0
    view.UseFXAA = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]

    scene = t.read_scene("bluntfin.json")
    volume = scene["volumes"][0]
    reader = t.read_grid(os.environ.get("SPT_DATA_DIR", ""))
    # One repetition while it is set up: the GUI may render after each change.
    display = t.show_stochastic(reader, view, volume, repetitions=1, seed=1)
    display.Estimator = "Plain"  # the baseline's estimator (TestStochasticVolume.py)
    t.check(display.Representation == "Stochastic Volume",
            "the GUI's display of bluntfin is 'Stochastic Volume'")
    t.place_camera(view, scene["camera"])
    t.check(list(view.GetRenderWindow().GetSize()) == SIZE,
            "the GUI's render window is %d x %d (got %s)"
            % (SIZE[0], SIZE[1], view.GetRenderWindow().GetSize()))

    def screenshot(name):
        display.RepetitionCount = 16
        png = os.path.join(output_dir, name)
        SaveScreenshot(png, view, ImageResolution=SIZE, TransparentBackground=0)  # renders
        display.RepetitionCount = 1
        t.check(os.path.isfile(png), "the screenshot was saved: " + png)
        return png

    def matches(png):
        error = t.image_error(png, baseline)
        print("      vtkImageDifference error %.4f against %s (threshold %.4f)"
              % (error, os.path.basename(baseline), THRESHOLD))
        try:
            t.compare_with_baseline(png, baseline, THRESHOLD, output_dir)
            return True
        except RuntimeError as e:
            print("      " + str(e).strip())
            return False
        finally:
            sys.tracebacklimit = 1000

    png = screenshot("gui-bluntfin.png")
    image = t.read_png(png)
    t.check(list(image.shape[:2]) == SIZE[::-1], "the screenshot is %d x %d" % tuple(SIZE))
    t.check(t.coverage_fraction(image) > 0.1,
            "the volume covers part of the screenshot (%.3f)" % t.coverage_fraction(image))
    t.check(matches(png), "the GUI's screenshot matches the pvbatch baseline")
    # Twice the extinction (0.0105 in the pvbatch test) must not match.
    display.ScalarOpacityUnitDistance = volume.get("unit_distance", 1.0) / 2.0
    t.check(not matches(screenshot("gui-bluntfin-denser.png")),
            "twice the extinction does NOT match the baseline (the comparison can fail)")
    # File > Save Screenshot at another resolution than the view's (a resize
    # of the window the mapper draws into; it used to come out empty).
    display.ScalarOpacityUnitDistance = volume.get("unit_distance", 1.0)
    other = os.path.join(output_dir, "gui-bluntfin-200x150.png")
    SaveScreenshot(other, view, ImageResolution=[200, 150], TransparentBackground=0)
    shown = t.coverage_fraction(t.read_png(other))
    t.check(shown > 0.1, "a 200 x 150 screenshot of the 256 x 256 view shows the volume "
            "(covers %.3f)" % shown)
    # A Contour at Opacity 0.4 in the GUI's view: drawn in the volume's buffer
    # (ParaView/docs/translucent-surfaces.md; checked against the reference by
    # ParaView.TranslucentSurfaces), so the image changes where it shows.
    contour = Contour(Input=reader, ContourBy=["POINTS", "Density"], Isosurfaces=[2.0])
    surface = Show(contour, view)
    surface.SetRepresentationType("Surface")
    ColorBy(surface, None)
    surface.DiffuseColor = [0.95, 0.85, 0.3]
    surface.Opacity = 0.4
    with_contour = t.read_png(screenshot("gui-bluntfin-contour.png"))
    display.UpdatePropertyInformation()
    t.check(display.GetPropertyValue("NumberOfTranslucentSurfaces") == 1,
            "the GUI's Stochastic Volume takes the translucent contour")
    changed = float((abs(with_contour - image).max(axis=2) > 8.0 / 255).mean())
    t.check(changed > 0.002, "the contour shows in the screenshot (%.2f%% of the pixels change)"
            % (100 * changed))
    Hide(contour, view)
    Hide(reader, view)  # the GUI's own repaints after the script draw nothing
    print("TestGUISmoke: all checks passed", flush=True)


try:
    main()
except SystemExit:
    pass  # t.check printed FAIL:; the GUI goes on to --exit
except Exception as error:  # noqa: BLE001  (reported, and the driver fails)
    print("FAIL: %s: %s" % (type(error).__name__, error), flush=True)
