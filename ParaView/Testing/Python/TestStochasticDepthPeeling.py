"""pvbatch test: a Stochastic Volume and a translucent Contour with ParaView's
default view settings (docs/depth-peeling.md).

    pvbatch TestStochasticDepthPeeling.py --plugin StochasticTetra.so --output-dir DIR

bluntfin.vtu as "Stochastic Volume" (Examples/Scenes/bluntfin-isosurface.json's
transfer functions and camera, 16 repetitions, seed 1) and a Contour of it
(Density 2.0, the scene's surface) shown as Surface at Opacity 0.4, in a view
with ParaView's defaults: Depth Peeling on and Depth Peeling for Volumes on,
so VTK's dual depth peeling calls the mapper inside its volumetric peel. The
image must be the one of the same view with Depth Peeling for Volumes off (the
volume over the translucent surface over the opaque scene): per channel at
most 3/255 in any pixel and an RMS difference below 0.5/255 (the volume goes
once more through the peel's 8-bit layer: 1/255 expected). The same for
"Exact Volume (CPU)". Teeth: the view without the contour, and the view
without the volume, must fail that check by four times its bound at least
(more than 12/255 in some pixel), so a lost volume or surface fails. (The
contour lies deep in the medium: in this order it shows in few pixels.)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sptpvtest as t  # noqa: E402

from paraview.simple import ColorBy, Contour, Hide, Show  # noqa: E402

SIZE = (128, 128)
LARGEST, RMS = 3.0 / 255, 0.5 / 255
CONTROL_LARGEST = 4 * LARGEST


def peel_property(view, names):
    for name in names:
        if view.GetProperty(name) is not None:
            return name
    t.fail("the render view has none of the properties %s" % ", ".join(names))


def difference(a, b):
    d = abs(a - b)
    return float(d.max()), float((d ** 2).mean() ** 0.5)


def report(label, d):
    print("      %-48s largest %5.1f/255  RMS %6.2f/255" % (label, 255 * d[0], 255 * d[1]))


def check_case(args, name, view, volume_display, contour_display, peel_volumes):
    out = lambda what: os.path.join(args.output_dir, "%s-%s.png" % (name, what))  # noqa: E731
    setattr(view, peel_volumes, 0)
    expected = t.read_png(t.screenshot(view, out("unpeeled")))
    setattr(view, peel_volumes, 1)  # back to ParaView's default
    peeled = t.read_png(t.screenshot(view, out("peeled")))
    again = t.read_png(t.screenshot(view, out("peeled-again")))
    first, second = difference(peeled, expected), difference(again, expected)
    report(name + ": peeled vs unpeeled", first)
    report(name + ": peeled vs unpeeled, next frame", second)
    t.check(first[0] <= LARGEST and first[1] <= RMS,
            "%s: with depth peeling for volumes, the image of the view without it" % name)
    t.check(second[0] <= LARGEST and second[1] <= RMS,
            "%s: and so on the next frame" % name)
    contour_display.Visibility = 0
    no_contour = difference(t.read_png(t.screenshot(view, out("no-contour"))), expected)
    contour_display.Visibility = 1
    volume_display.Visibility = 0
    no_volume = difference(t.read_png(t.screenshot(view, out("no-volume"))), expected)
    volume_display.Visibility = 1
    report(name + ": control, without the contour", no_contour)
    report(name + ": control, without the volume", no_volume)
    t.check(no_contour[0] > CONTROL_LARGEST,
            "%s: the view without the contour differs (the check sees the surface)" % name)
    t.check(no_volume[0] > CONTROL_LARGEST,
            "%s: the view without the volume differs (the check sees the volume)" % name)


def main():
    args = t.parse_args(__doc__)
    t.load_plugin(args.plugin)
    scene = t.read_scene("bluntfin-isosurface.json")
    view = t.make_view(SIZE)
    peeling = peel_property(view, ["DepthPeeling", "UseDepthPeeling", "EnableDepthPeeling"])
    peel_volumes = peel_property(view, ["DepthPeelingForVolumes", "UseDepthPeelingForVolumes"])
    t.check(getattr(view, peeling) == 1 and getattr(view, peel_volumes) == 1,
            "ParaView's defaults: %s and %s on" % (peeling, peel_volumes))

    reader = t.read_grid(args.data_dir)
    # The representation's default estimator, deliberately: the peel must hold for what users get.
    volume_display = t.show_stochastic(reader, view, scene["volumes"][0], repetitions=16, seed=1,
                                       estimator=None)
    # The contour left to ParaView's translucent pass, so that the peel calls
    # the mapper (with TranslucentSurfaces on, the default, the volume takes
    # the contour and the renderer has no translucent prop left to peel).
    volume_display.TranslucentSurfaces = 0
    surface = scene["surfaces"][0]
    contour = Contour(Input=reader)
    contour.ContourBy = ["POINTS", "Density"]
    contour.Isosurfaces = [2.0]
    contour_display = Show(contour, view)
    contour_display.SetRepresentationType("Surface")
    ColorBy(contour_display, None)
    contour_display.AmbientColor = surface["color"]
    contour_display.DiffuseColor = surface["color"]
    contour_display.Opacity = surface["opacity"]
    t.check(contour.GetDataInformation().GetNumberOfCells() > 100, "a Density 2.0 isosurface")
    t.place_camera(view, scene["camera"])

    check_case(args, "stochastic", view, volume_display, contour_display, peel_volumes)
    # The same view through "Exact Volume (CPU)".
    import TestExactVolume as ev
    volume_display = ev.show_exact(reader, view, scene["volumes"][0])
    volume_display.TranslucentSurfaces = 0  # as above: the contour stays in the peel
    check_case(args, "exact", view, volume_display, contour_display, peel_volumes)
    print("TestStochasticDepthPeeling: all checks passed")


if __name__ == "__main__":
    main()
