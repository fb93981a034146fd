"""pvbatch test of the StochasticTetra plugin in one process.

Loads the plugin, shows bluntfin.vtu (Density, the transfer functions of
Examples/Scenes/bluntfin.json) as "Stochastic Volume" and checks:
the representation and its properties; the image against its baseline with
ParaView's (VTK's) regression comparison, and a changed transfer function
against the same baseline, which must fail (the comparison can fail); a fixed
seed repeats the image exactly and another seed gives other noise; progressive
refinement accumulates, restarts when the camera moves and stops at its
maximum; a two-block dataset (bluntfin and a moved copy through it) goes to the
mapper as one grid (one shared stochastic buffer) and matches its baseline.

    pvbatch TestStochasticVolume.py --plugin StochasticTetra.so [--data-dir DIR]
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sptpvtest as t  # noqa: E402

from paraview.simple import Hide, Render  # noqa: E402

SIZE = (256, 256)
BLUNTFIN_CELLS = 187395


def options(parser):
    parser.add_argument("--repetitions", type=int, default=16)
    parser.add_argument("--threshold", type=float, default=0.003,
                        help="vtkImageDifference's thresholded error allowed against a baseline: "
                             "another seed gives 0.0000 on bluntfin, twice the extinction 0.01")


def baseline_check(args, png, name, noise, expect_match=True, baseline_noise=None):
    """png against the baseline name: ParaView's (VTK's) regression comparison,
    and the statistical check of sptpvtest.agreement with noise, two images of
    this run with other seeds, and baseline_noise, two images of the baseline's
    estimator (default: noise, when png was made the baseline's way).
    expect_match=False: both must fail."""
    baseline = os.path.join(args.baseline_dir, name)
    error = t.image_error(png, baseline) if os.path.isfile(baseline) else float("inf")
    print("      %s: vtkImageDifference error %.4f (threshold %.4f)" % (name, error, args.threshold))
    try:
        t.compare_with_baseline(png, baseline, args.threshold, args.output_dir)
        compared = True
    except RuntimeError as e:
        compared = False
        print("      " + str(e).strip())
    agrees = os.path.isfile(baseline) and t.agreement(
        t.read_png(png), t.read_png(baseline), noise, baseline_noise, label="vs " + name)
    if expect_match:
        t.check(compared and agrees, "%s matches %s (test image in %s)"
                % (os.path.basename(png), name, args.output_dir))
    else:
        t.check(not compared and not agrees, "%s does NOT match %s (the comparison can fail)"
                % (os.path.basename(png), name))


def main():
    args = t.parse_args(__doc__, options)
    t.load_plugin(args.plugin)
    reps = args.repetitions
    scene = t.read_scene("bluntfin.json")
    volume = scene["volumes"][0]
    out = lambda name: os.path.join(args.output_dir, name)  # noqa: E731

    view = t.make_view(SIZE)
    reader = t.read_grid(args.data_dir)

    # The representation and its properties.
    display = t.show_stochastic(reader, view, volume, reps, seed=1, estimator=None)
    available = display.GetProperty("Representation").Available
    t.check("Stochastic Volume" in available and "Volume" in available,
            "an unstructured grid offers 'Stochastic Volume' next to 'Volume'")
    t.check(display.Representation == "Stochastic Volume", "Representation = 'Stochastic Volume'")
    t.check(display.GetProperty("DepthMode").Available == ["Sampled", "Front", "Middle", "Back"],
            "DepthMode offers Sampled, Front, Middle, Back")
    t.check(display.GetProperty("Estimator").Available
            == ["Plain", "Stratified", "Coverage", "Stratified Coverage", "Track Length"]
            and display.Estimator == "Track Length",
            "Estimator offers Plain, Stratified, Coverage, Stratified Coverage, Track Length (the default)")
    # The images below (and TestStochasticParallel.py's serial reference) name theirs.
    display.Estimator = "Stratified Coverage"
    t.check((display.RepetitionCount, display.Seed, display.ProgressiveRefinement) == (reps, 1, 0),
            "RepetitionCount, Seed, ProgressiveRefinement are properties of the display")

    # bluntfin against its baseline.
    t.place_camera(view, scene["camera"])
    first = t.screenshot(view, out("bluntfin.png"))
    display.UpdatePropertyInformation()
    t.check(display.AccumulatedRepetitionCount == reps,
            "the image holds RepetitionCount = %d repetitions" % reps)
    t.check(0 < display.NumberOfDrawnCells <= BLUNTFIN_CELLS,
            "%d of %d cells drawn" % (display.NumberOfDrawnCells, BLUNTFIN_CELLS))
    image = t.read_png(first)
    covered = t.coverage_fraction(image)
    t.check(covered > 0.15 and image.max() > 0.5,
            "the volume is visible: %.0f%% of the pixels, brightest %.2f" % (100 * covered, image.max()))

    # Another seed: other noise. (These two images, of stratified-coverage,
    # are also the serial reference of TestStochasticParallel.py.)
    display.Seed = 2
    other = t.screenshot(view, out("bluntfin-seed2.png"))
    noise = (image, t.read_png(other))
    rmse = ((noise[1] - noise[0]) ** 2).mean(axis=(0, 1)) ** 0.5
    t.check(rmse.max() > 0.0, "seed 2 gives other noise (RMSE vs seed 1 per channel: %s)"
            % " / ".join("%.4f" % n for n in rmse))

    # The baseline was rendered with the paper's plain estimator (before the
    # estimators existed): plain's images must match it, and stratified-coverage's
    # must agree with it within both estimators' noise.
    display.Estimator = "Plain"
    plain_pngs = []
    for seed, name in ((1, "bluntfin-plain.png"), (2, "bluntfin-plain-seed2.png")):
        display.Seed = seed
        plain_pngs.append(t.screenshot(view, out(name)))
    plain_noise = tuple(t.read_png(png) for png in plain_pngs)
    display.Estimator = "Stratified Coverage"
    default_rmse = ((noise[1] - noise[0]) ** 2).mean() ** 0.5
    plain_rmse = ((plain_noise[1] - plain_noise[0]) ** 2).mean() ** 0.5
    print("      noise RMSE between seeds: stratified-coverage %.4f, plain %.4f"
          % (default_rmse, plain_rmse))
    t.check(default_rmse < 0.5 * plain_rmse,
            "stratified-coverage's noise is below half of plain's at the same LR")
    for png in plain_pngs:
        baseline_check(args, png, "StochasticVolumeBluntfin.png", plain_noise)
    for png in (first, other):
        baseline_check(args, png, "StochasticVolumeBluntfin.png", noise, baseline_noise=plain_noise)

    # Negative control: twice the extinction must not match the baseline.
    display.Seed = 1
    display.ScalarOpacityUnitDistance = volume["unit_distance"] / 2
    denser = t.screenshot(view, out("bluntfin-denser.png"))
    baseline_check(args, denser, "StochasticVolumeBluntfin.png", noise, expect_match=False,
                   baseline_noise=plain_noise)
    display.ScalarOpacityUnitDistance = volume["unit_distance"]

    # A fixed seed repeats the image exactly (checked at 2 repetitions, to be quick).
    display.RepetitionCount = 2
    few = [t.read_png(t.screenshot(view, out("few-%d.png" % i))) for i in (1, 2)]
    t.check(abs(few[0] - few[1]).max() == 0.0, "a fixed seed renders the same image again")

    # Progressive refinement: accumulates, restarts on a camera move, stops at the
    # maximum. (Render(), not screenshots: SaveScreenshot modifies the transfer
    # functions' times, which restarts the accumulation.)
    display.ProgressiveRefinement = 1
    display.MaximumRepetitionCount = 5
    view.CameraPosition = [p + 0.25 for p in view.CameraPosition]  # a fresh start
    for i in range(4):
        Render(view)
        display.UpdatePropertyInformation()
        t.check(display.AccumulatedRepetitionCount == min(2 * (i + 1), 5),
                "progressive render %d holds %d repetitions (2 more each, at most 5)"
                % (i + 1, display.AccumulatedRepetitionCount))
    view.CameraPosition = [p + 0.5 for p in view.CameraPosition]
    Render(view)
    display.UpdatePropertyInformation()
    t.check(display.AccumulatedRepetitionCount == 2,
            "a camera move restarts the accumulation (%d)" % display.AccumulatedRepetitionCount)
    display.ProgressiveRefinement = 0
    display.RepetitionCount = reps
    Hide(reader, view)

    # Two volumes as two blocks: merged into one grid, one shared stochastic buffer.
    blocks = t.two_volumes(reader)
    both = t.show_stochastic(blocks, view, volume, reps, seed=1)
    both.Estimator = "Plain"  # the estimator its baseline was rendered with
    t.place_camera(view, scene["camera"])
    two = t.screenshot(view, out("two-blocks.png"))
    both.UpdatePropertyInformation()
    t.check(both.NumberOfDrawnCells == 2 * display.NumberOfDrawnCells,
            "both blocks reach the one mapper (%d cells drawn per repetition)" % both.NumberOfDrawnCells)
    two_covered = t.coverage_fraction(t.read_png(two))
    t.check(two_covered > 0.15, "the two volumes are visible: %.0f%% of the pixels" % (100 * two_covered))
    both.Seed = 2
    two_other = t.screenshot(view, out("two-blocks-seed2.png"))
    noise = (t.read_png(two), t.read_png(two_other))
    for png in (two, two_other):
        baseline_check(args, png, "StochasticVolumeTwoBlocks.png", noise)
    print("TestStochasticVolume: all checks passed")


if __name__ == "__main__":
    main()
