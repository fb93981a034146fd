"""pvbatch test: ParaView's default colour map is drawn without a warning.

Shows post_small.vtu (Pressure) as "Stochastic Volume" and as "Exact Volume
(CPU)" with the colour map and opacity function ParaView gives the array by
default (its default preset interpolates in another colour space than RGB),
plus an opacity node with sharpness 1, and checks that rendering emits no VTK
warning: both mappers sample such functions as VTK evaluates them
(docs/model.md section 2). Negative control: an opacity value above 1, which
the mappers clamp with a warning, must show up in the same capture, so the
capture does see the mappers' warnings.

    pvbatch TestDefaultColorMap.py --plugin StochasticTetra.so [--data-dir DIR]
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sptpvtest as t  # noqa: E402

from paraview.simple import (ColorBy, GetColorTransferFunction, Hide,  # noqa: E402
                             GetOpacityTransferFunction, Render, Show)
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow  # noqa: E402

SIZE = (64, 64)


def render_warnings(view):
    """What VTK reports (warnings and errors) while the view renders."""
    capture = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(capture)
    try:
        Render(view)
    finally:
        vtkOutputWindow.SetInstance(None)
    return capture.GetOutput()


def main():
    args = t.parse_args(__doc__)
    t.load_plugin(args.plugin)
    view = t.make_view(SIZE)
    reader = t.read_grid(args.data_dir, "post_small.vtu")
    for representation in ("Stochastic Volume", "Exact Volume (CPU)"):
        display = Show(reader, view)
        display.SetRepresentationType(representation)
        if representation == "Stochastic Volume":
            display.RepetitionCount = 4
        ColorBy(display, ("POINTS", "Pressure"))
        display.RescaleTransferFunctionToDataRange(True, False)
        lut = GetColorTransferFunction("Pressure")
        t.check(lut.ColorSpace != "RGB",
                "%s: ParaView's default colour map interpolates in %s" % (representation,
                                                                          lut.ColorSpace))
        opacity = GetOpacityTransferFunction("Pressure")
        points = list(opacity.Points)
        low, high = points[0], points[-4]
        middle = 0.5 * (low + high)
        opacity.Points = [low, 0.02, 0.5, 1.0, middle, 0.3, 0.5, 0.0, high, 0.6, 0.5, 0.0]
        view.ResetCamera()
        output = render_warnings(view)
        t.check("Warning" not in output,
                "%s with the default colour map and a step in opacity: no warning%s"
                % (representation, "" if "Warning" not in output else " (got: %s)" % output))
        opacity.Points = [low, 0.02, 0.5, 0.0, high, 1.5, 0.5, 0.0]
        output = render_warnings(view)
        t.check("Warning" in output and "outside [0, 1]" in output,
                "%s: negative control, an opacity of 1.5 is reported in the capture"
                % representation)
        Hide(reader, view)


if __name__ == "__main__":
    try:
        main()
    except Exception:
        import traceback
        traceback.print_exc()
        sys.stdout.flush()
        sys.exit(1)
