"""pvbatch test: a translucent Contour drawn in a Stochastic Volume's buffer
(ParaView/docs/translucent-surfaces.md).

    pvbatch TestStochasticTranslucentSurfaces.py --plugin StochasticTetra.so --output-dir DIR

bluntfin.vtu as "Stochastic Volume" and a Contour of it (Density 2.0) shown as
Surface at Opacity 0.4, with the transfer functions, surface colour and camera
of Examples/Scenes/bluntfin-isosurface.json, 128 x 128, LR 16:

- the screenshot agrees with the project's reference of that scene
  (BluntfinIsosurfaceReference.png: spt-render --method reference --raw,
  quantized as ParaView writes its screenshots; ParaView/Testing/make-translucent-reference.sh)
  within the estimator's noise at LR 16 (sptpvtest.agreement, noise from
  seeds 1 and 2, the reference exact), on the whole image and on the pixels
  where the surface shows (where the reference differs from the reference of
  the volume alone by more than 1/255);
- the same check must fail, on the surface's pixels, for the same view with
  ParaView's own Volume representation, with the Stochastic Volume's
  TranslucentSurfaces off (ParaView's translucent pass draws the contour), and
  without the contour;
- toggles (LR 2): opacity 1 and back, visibility off and on, Wireframe and
  back, Surface With Edges, the volume hidden and shown, a second volume added
  and removed, give the images of the same state rendered before, exactly
  (fixed seed), and the
  count of surfaces taken follows; progressive refinement accumulates with the
  surface taken (the view's unchanged frames keep the ensemble);
- the same view as "Exact Volume (CPU)": the reference to 2/255 in every
  pixel, and not so with its TranslucentSurfaces off.

Prints the frame time with the contour against without it (same LR).
"""
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sptpvtest as t  # noqa: E402

from paraview.simple import ColorBy, Contour, Delete, Hide, Render, Show, Transform  # noqa: E402

SIZE = (128, 128)
LR = 16
TOGGLE_LR = 2
REFERENCE = "BluntfinIsosurfaceReference.png"
REFERENCE_VOLUME = "BluntfinIsosurfaceVolumeReference.png"


def surface_pixels(reference, volume_reference):
    return abs(reference - volume_reference).max(axis=2) > 1.5 * t.QUANTUM


def masked(image, mask):
    return image * mask[:, :, None]


def agrees(image, reference, noise, mask, label):
    """sptpvtest.agreement on the whole image and on the surface's pixels."""
    whole = t.agreement(image, reference, noise, (reference, reference), label=label + ", whole image")
    surface = t.agreement(masked(image, mask), masked(reference, mask),
                          tuple(masked(n, mask) for n in noise),
                          (masked(reference, mask),) * 2, label=label + ", surface's pixels")
    return whole, surface


def taken(display):
    display.UpdatePropertyInformation()
    return display.GetPropertyValue("NumberOfTranslucentSurfaces")


def main():
    args = t.parse_args(__doc__)
    t.load_plugin(args.plugin)
    scene = t.read_scene("bluntfin-isosurface.json")
    out = lambda name: os.path.join(args.output_dir, name + ".png")  # noqa: E731
    view = t.make_view(SIZE)
    reader = t.read_grid(args.data_dir)
    volume = t.show_stochastic(reader, view, scene["volumes"][0], repetitions=LR, seed=1)
    t.check(volume.TranslucentSurfaces == 1, "TranslucentSurfaces is on by default")
    surface = scene["surfaces"][0]
    contour = Contour(Input=reader)
    contour.ContourBy = ["POINTS", "Density"]
    contour.Isosurfaces = [2.0]
    shown = Show(contour, view)
    shown.SetRepresentationType("Surface")
    ColorBy(shown, None)
    shown.AmbientColor = surface["color"]
    shown.DiffuseColor = surface["color"]
    shown.Opacity = surface["opacity"]
    t.place_camera(view, scene["camera"])

    reference = t.read_png(os.path.join(args.baseline_dir, REFERENCE))
    mask = surface_pixels(reference, t.read_png(os.path.join(args.baseline_dir, REFERENCE_VOLUME)))
    print("      the surface shows in %d pixels of the reference" % int(mask.sum()))
    t.check(mask.sum() > 100, "the reference shows the surface")

    # The image, and the noise of its estimator (seeds 1 and 2).
    first = t.read_png(t.screenshot(view, out("contour")))
    t.check(taken(volume) == 1, "the Stochastic Volume takes the contour")
    volume.Seed = 2
    start = time.perf_counter()
    second = t.read_png(t.screenshot(view, out("contour-seed2")))
    with_contour = time.perf_counter() - start
    noise = (first, second)
    whole, on_surface = agrees(first, reference, noise, mask, "Stochastic Volume + contour")
    t.check(whole and on_surface, "the screenshot agrees with the reference within the noise at LR %d" % LR)
    volume.Seed = 1

    # Negative controls: the same check must fail on the surface's pixels.
    shown.Visibility = 0
    start = time.perf_counter()
    no_contour = t.read_png(t.screenshot(view, out("control-no-contour")))
    without_contour = time.perf_counter() - start
    shown.Visibility = 1
    print("      frame time (screenshot, LR %d): with the contour %.2f s, without %.2f s, ratio %.2f"
          % (LR, with_contour, without_contour, with_contour / without_contour))
    volume.TranslucentSurfaces = 0
    paraview_pass = t.read_png(t.screenshot(view, out("control-paraview-translucent-pass")))
    t.check(taken(volume) == 0, "TranslucentSurfaces off: the volume takes no surface")
    volume.TranslucentSurfaces = 1
    # ParaView's Volume (its default mapper, projected tetrahedra): with depth
    # peeling for volumes off, as inside the peel it reports an OpenGL error
    # next to a translucent surface (ParaView 5.11, llvmpipe).
    volume.SetRepresentationType("Volume")
    view.DepthPeelingForVolumes = 0
    paraview_volume = t.read_png(t.screenshot(view, out("control-paraview-volume")))
    view.DepthPeelingForVolumes = 1
    volume.SetRepresentationType("Stochastic Volume")
    for name, image in (("without the contour", no_contour),
                        ("with ParaView's translucent pass", paraview_pass),
                        ("ParaView's Volume representation", paraview_volume)):
        t.check(not agrees(image, reference, noise, mask, "control: " + name)[1],
                "control %s fails the check on the surface's pixels" % name)

    # Toggles, at LR 2: each state's image is the one rendered before in it.
    volume.RepetitionCount = TOGGLE_LR
    base = t.read_png(t.screenshot(view, out("toggle-base")))
    t.check(taken(volume) == 1, "toggles: the contour taken")
    shown.Visibility = 0
    hidden = t.read_png(t.screenshot(view, out("toggle-hidden")))
    t.check(taken(volume) == 0 and abs(hidden - base).max() > 0, "contour hidden: not taken, another image")

    def same(label, count, expected):
        image = t.read_png(t.screenshot(view, out("toggle-" + label.replace(" ", "-"))))
        t.check(taken(volume) == count and abs(image - expected).max() == 0,
                "%s: %d taken, the image of that state exactly (largest difference %d/255)"
                % (label, count, round(255 * abs(image - expected).max())))
        return image

    shown.Visibility = 1
    same("contour shown again", 1, base)
    shown.Opacity = 1.0
    opaque = t.read_png(t.screenshot(view, out("toggle-opaque")))
    t.check(taken(volume) == 0 and abs(opaque - base).max() > 0,
            "opacity 1: ParaView draws the contour (opaque), not the volume")
    shown.Opacity = surface["opacity"]
    same("opacity back to 0.4", 1, base)
    shown.SetRepresentationType("Wireframe")
    wire = t.read_png(t.screenshot(view, out("toggle-wireframe")))
    t.check(taken(volume) == 0 and abs(wire - base).max() > 0, "Wireframe: not taken")
    shown.SetRepresentationType("Surface With Edges")
    same("Surface With Edges (its surface; the edges are not drawn)", 1, base)
    shown.SetRepresentationType("Surface")
    same("Surface again", 1, base)
    volume.Visibility = 0
    alone = t.read_png(t.screenshot(view, out("toggle-volume-hidden")))
    t.check(taken(volume) == 0 and t.coverage_fraction(alone) > 0.01,
            "volume hidden: ParaView draws the contour (%.1f%% of the pixels)"
            % (100 * t.coverage_fraction(alone)))
    volume.Visibility = 1
    same("volume shown again", 1, base)

    # A second Stochastic Volume: the first of the view takes the surfaces.
    moved = Transform(Input=reader)
    moved.Transform.Translate = [0.0, 0.0, 40.0]
    second_volume = t.show_stochastic(moved, view, scene["volumes"][0], repetitions=TOGGLE_LR, seed=1)
    t.screenshot(view, out("toggle-two-volumes"))
    t.check(taken(volume) == 1 and taken(second_volume) == 0,
            "two volumes: the first takes the contour, the second none")
    volume.Visibility = 0
    t.screenshot(view, out("toggle-second-volume-only"))
    t.check(taken(volume) == 0 and taken(second_volume) == 1,
            "the first hidden: the second takes the contour")
    volume.Visibility = 1
    Hide(moved, view)
    Delete(moved)
    same("second volume removed", 1, base)

    # Progressive refinement goes on while the view is unchanged.
    volume.ProgressiveRefinement = 1
    for _ in range(2):
        Render(view)  # (a screenshot leaves the transfer functions modified: it restarts)
    volume.UpdatePropertyInformation()
    t.check(volume.AccumulatedRepetitionCount >= 2 * TOGGLE_LR,
            "progressive refinement accumulates with the contour taken (%d repetitions)"
            % volume.AccumulatedRepetitionCount)
    # "Exact Volume (CPU)": the contour integrated exactly with the volume.
    import TestExactVolume as ev
    exact = ev.show_exact(reader, view, scene["volumes"][0])
    t.check(exact.TranslucentSurfaces == 1, "one TranslucentSurfaces for both volume representations")
    exact_image = t.read_png(t.screenshot(view, out("exact")))
    shown.Visibility = 0  # the volume alone, for the frame time
    start = time.perf_counter()
    t.screenshot(view, out("exact-no-contour"))
    exact_without = time.perf_counter() - start
    shown.Visibility = 1
    start = time.perf_counter()
    t.screenshot(view, out("exact-again"))
    exact_with = time.perf_counter() - start
    print("      Exact Volume (CPU) frame time (screenshot): with the contour %.2f s, without %.2f s, "
          "ratio %.2f" % (exact_with, exact_without, exact_with / exact_without))
    largest = abs(exact_image - reference).max()
    mean = abs(exact_image - reference).mean()
    print("      Exact Volume (CPU) + contour vs the reference: largest %d/255, mean %.3f/255"
          % (round(255 * largest), 255 * mean))
    t.check(largest <= 2.0 / 255 and mean <= 0.5 / 255,
            "Exact Volume (CPU): the reference to 2/255 in every pixel (mean below 0.5/255)")
    exact.TranslucentSurfaces = 0
    exact_control = t.read_png(t.screenshot(view, out("exact-control-paraview-translucent-pass")))
    control = abs(exact_control - reference)[mask].max()
    print("      control, ParaView's translucent pass: largest %d/255 on the surface's pixels"
          % round(255 * control))
    t.check(control > 2.0 / 255, "control: with ParaView's translucent pass the check fails")
    print("TestStochasticTranslucentSurfaces: all checks passed")


if __name__ == "__main__":
    main()
