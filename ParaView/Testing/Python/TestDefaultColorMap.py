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


def render_warnings(view, capture):
    """What VTK reports (warnings and errors) while the view renders."""
    capture.Initialize()
    Render(view)
    return capture.GetOutput()


def main():
    args = t.parse_args(__doc__)
    t.load_plugin(args.plugin)
    view = t.make_view(SIZE)
    reader = t.read_grid(args.data_dir, "post_small.vtu")
    capture = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(capture)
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
        opacity.Points = [low, 0.02, 0.5, 1.0, 0.5 * (low + high), 0.3, 0.5, 0.0, high, 0.6, 0.5, 0.0]
        view.ResetCamera()
        output = render_warnings(view, capture)
        t.check("Warning" not in output,
                "%s with the default colour map and a step in opacity: no warning%s"
                % (representation, "" if "Warning" not in output else " (got: %s)" % output))
        opacity.Points = [low, 0.02, 0.5, 0.0, high, 1.5, 0.5, 0.0]
        output = render_warnings(view, capture)
        t.check("Warning" in output and "outside [0, 1]" in output,
                "%s: negative control, an opacity of 1.5 is reported in the capture"
                % representation)
        Hide(reader, view)
    vtkOutputWindow.SetInstance(None)


if __name__ == "__main__":
    main()
