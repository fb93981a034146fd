"""pvbatch test: Shade and the lighting coefficients of the Stochastic Volume
and Exact Volume (CPU) representations (ParaView/docs/using.md, Lighting).

    pvbatch TestShadedVolume.py --plugin StochasticTetra.so --output-dir DIR

bluntfin.vtu with the transfer functions, shading coefficients and camera of
Examples/Scenes/bluntfin-shaded.json (cell normals), 128 x 128, the view's light
kit off (the mappers model one headlight at the camera):

- Shade is off by default; Shade, Ambient, Diffuse, Specular, Specular Power
  are set on the display (the coefficients shared with the Surface
  representation, as for ParaView's Volume);
- "Stochastic Volume", LR 16, Shade on: the screenshot agrees with the
  project's reference of that scene (BluntfinShadedReference.png: spt-render
  --method reference, quantized as ParaView writes its screenshots;
  ParaView/Testing/make-shaded-reference.sh) within the estimator's noise
  (sptpvtest.agreement, noise from seeds 1 and 2, the reference exact);
- negative control: the same check with Shade off must fail;
- "Exact Volume (CPU)", Shade on: the reference to 2/255 in every pixel (mean
  below 0.5/255); with another value of any one coefficient, or Shade off, it
  must not be.
"""
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sptpvtest as t  # noqa: E402

SIZE = (128, 128)
LR = 16
REFERENCE = "BluntfinShadedReference.png"


def set_lighting(display, shade):
    """The scene's shade block on the display (its normals are cell normals)."""
    t.check(shade.get("normals", "cell") == "cell", "the scene shades with cell normals")
    display.Shade = 1
    display.Ambient = shade["ambient"]
    display.Diffuse = shade["diffuse"]
    display.Specular = shade["specular"]
    display.SpecularPower = shade["specular_power"]


def headlight_only(view):
    """No light kit: the mappers light with the camera's headlight only and
    would warn once about the kit's lights."""
    view.UseLight = 0


def largest_and_mean(a, b):
    difference = abs(a - b)
    return float(difference.max()), float(difference.mean())


def main():
    args = t.parse_args(__doc__)
    t.load_plugin(args.plugin)
    scene = t.read_scene("bluntfin-shaded.json")
    volume = scene["volumes"][0]
    out = lambda name: os.path.join(args.output_dir, name + ".png")  # noqa: E731
    view = t.make_view(SIZE)
    headlight_only(view)
    reader = t.read_grid(args.data_dir)
    display = t.show_stochastic(reader, view, volume, repetitions=LR, seed=1)
    t.check(display.Shade == 0, "Shade is off by default")
    set_lighting(display, volume["shade"])
    t.place_camera(view, scene["camera"])
    reference = t.read_png(os.path.join(args.baseline_dir, REFERENCE))
    t.check(t.coverage_fraction(reference) > 0.15, "the reference shows the volume")

    # Stochastic Volume: the image and the noise of its estimator (seeds 1, 2).
    start = time.perf_counter()
    first = t.read_png(t.screenshot(view, out("shaded")))
    shaded_time = time.perf_counter() - start
    display.Seed = 2
    second = t.read_png(t.screenshot(view, out("shaded-seed2")))
    noise = (first, second)
    t.check(t.agreement(first, reference, noise, (reference, reference),
                        label="Stochastic Volume, Shade on"),
            "Stochastic Volume, Shade on: the reference within the noise at LR %d" % LR)

    # Negative control: Shade off is another image; the same check must fail.
    display.Shade = 0
    display.Seed = 1
    start = time.perf_counter()
    unshaded = t.read_png(t.screenshot(view, out("control-unshaded")))
    unshaded_time = time.perf_counter() - start
    display.Seed = 2
    unshaded2 = t.read_png(t.screenshot(view, out("control-unshaded-seed2")))
    t.check(not t.agreement(unshaded, reference, (unshaded, unshaded2), (reference, reference),
                            label="control, Shade off"),
            "control: with Shade off the check fails (it can fail)")
    print("      frame time (screenshot, LR %d): shaded %.2f s, unshaded %.2f s, ratio %.2f"
          % (LR, shaded_time, unshaded_time, shaded_time / unshaded_time))

    # Exact Volume (CPU): the same property (shared) and the same scene.
    display.Shade = 1
    display.SetRepresentationType("Exact Volume (CPU)")
    exact = t.read_png(t.screenshot(view, out("exact-shaded")))
    largest, mean = largest_and_mean(exact, reference)
    print("      Exact Volume (CPU), Shade on, vs the reference: largest %d/255, mean %.3f/255"
          % (round(255 * largest), 255 * mean))
    t.check(largest <= 2.0 / 255 + 1e-9 and mean <= 0.5 / 255,
            "Exact Volume (CPU), Shade on: the reference to 2/255 in every pixel (mean below 0.5/255)")
    # Each coefficient reaches the mapper: another value is another image.
    for name, value in (("Ambient", 0.5), ("Diffuse", 0.3), ("Specular", 0.6), ("SpecularPower", 2.0)):
        kept = display.GetPropertyValue(name)
        display.SetPropertyWithName(name, value)
        changed = t.read_png(t.screenshot(view, out("exact-control-" + name)))
        display.SetPropertyWithName(name, kept)
        largest, mean = largest_and_mean(changed, reference)
        print("      control, %s %g instead of %g: largest %d/255, mean %.3f/255"
              % (name, value, kept, round(255 * largest), 255 * mean))
        t.check(largest > 2.0 / 255, "control: %s %g is not the reference's image" % (name, value))
    display.Shade = 0
    control = t.read_png(t.screenshot(view, out("exact-control-unshaded")))
    largest, mean = largest_and_mean(control, reference)
    print("      control, Exact Volume (CPU) with Shade off: largest %d/255, mean %.3f/255"
          % (round(255 * largest), 255 * mean))
    t.check(largest > 2.0 / 255, "control: with Shade off the exact image is not the reference")
    print("TestShadedVolume: all checks passed")


if __name__ == "__main__":
    main()
