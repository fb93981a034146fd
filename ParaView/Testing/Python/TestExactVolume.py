"""pvbatch test of the plugin's "Exact Volume (CPU)" representation
(vtkExactTetrahedraMapper), serially and on several MPI ranks.

    pvbatch TestExactVolume.py --plugin StochasticTetra.so --output-dir DIR
    mpirun -np 2 pvbatch --mpi TestExactVolume.py --reference-dir DIR

Serially it shows bluntfin.vtu (Density, Examples/Scenes/bluntfin.json's
transfer functions) as "Exact Volume (CPU)", checks the representation and its
properties, and compares the image with its baseline (ParaView's regression
comparison), and ten times the extinction against the same baseline, which must
fail; it leaves the image in DIR as exact.png.

With --reference-dir (several ranks) the cells are spread over the ranks
(RedistributeDataSet) and ParaView composites the ranks' images in visibility
order. The integral factors exactly over consecutive pieces, so the parallel
image must be the serial one up to the 8-bit compositing: at most 2/255 per
channel in any pixel, mean below 0.5/255. A negative control with partitions
that are not separable in depth (TestStochasticParallel.py's slabs) must fail
the same check.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sptpvtest as t  # noqa: E402

from paraview import servermanager  # noqa: E402
from paraview.simple import (ColorBy, GetColorTransferFunction,  # noqa: E402
                             GetOpacityTransferFunction, Hide, ProgrammableSource,
                             RedistributeDataSet, Show)

SIZE = (128, 128)
BLUNTFIN_CELLS = 187395


def options(parser):
    parser.add_argument("--reference-dir", default="",
                        help="the serial run's output: compare the parallel image with it")
    parser.add_argument("--threshold", type=float, default=0.003,
                        help="vtkImageDifference's thresholded error allowed against the baseline")


def show_exact(source, view, volume):
    """Shows source as "Exact Volume (CPU)" with one scene volume's transfer functions."""
    display = Show(source, view)
    display.SetRepresentationType("Exact Volume (CPU)")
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
    display.ScalarOpacityUnitDistance = volume.get("unit_distance", 1.0)
    return display


def largest_and_mean(a, b):
    difference = abs(a - b)
    return float(difference.max()), float(difference.mean())


def serial(args, scene, view, reader):
    volume = scene["volumes"][0]
    display = show_exact(reader, view, volume)
    available = display.GetProperty("Representation").Available
    t.check("Exact Volume (CPU)" in available and "Stochastic Volume" in available,
            "an unstructured grid offers 'Exact Volume (CPU)' next to 'Stochastic Volume'")
    t.check(abs(display.Tolerance - 1e-5) < 1e-12 and display.InteractivePixelSize == 2,
            "Tolerance 1e-5 and InteractivePixelSize 2 by default")
    t.place_camera(view, scene["camera"])
    png = t.screenshot(view, os.path.join(args.output_dir, "exact.png"))
    t.check(t.coverage_fraction(t.read_png(png)) > 0.15, "the image shows the volume")
    baseline = os.path.join(args.baseline_dir, "ExactVolumeBluntfin.png")
    print("      vtkImageDifference error %.4f" % t.image_error(png, baseline))
    t.compare_with_baseline(png, baseline, args.threshold, args.output_dir)
    t.check(True, "exact.png matches ExactVolumeBluntfin.png")
    # Ten times the extinction is another image: the comparison can fail
    # (twice is within vtkImageDifference's per-pixel threshold on this smooth image).
    display.ScalarOpacityUnitDistance = 0.1 * volume.get("unit_distance", 1.0)
    other = t.screenshot(view, os.path.join(args.output_dir, "exact-denser.png"))
    try:
        t.compare_with_baseline(other, baseline, args.threshold, args.output_dir)
        failed = False
    except RuntimeError:
        failed = True
    t.check(failed, "ten times the extinction does NOT match the baseline (the comparison can fail)")
    print("TestExactVolume (serial): all checks passed")


def parallel(args, scene, view, reader):
    import TestStochasticParallel as sp
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    t.check(ranks >= 2, "running on %d MPI ranks" % ranks)
    path = os.path.join(args.reference_dir, "exact.png")
    if not os.path.isfile(path):
        t.fail("serial image %s missing: run the serial test first" % path)
    reference = t.read_png(path)
    volume = scene["volumes"][0]
    spread = RedistributeDataSet(Input=reader)
    spread.UpdatePipeline()
    t.check(spread.GetDataInformation().GetNumberOfCells() == BLUNTFIN_CELLS,
            "each of the %d cells is on one rank only" % BLUNTFIN_CELLS)
    show_exact(spread, view, volume)
    t.place_camera(view, scene["camera"])
    image = t.read_png(t.screenshot(view, os.path.join(args.output_dir, "exact-parallel.png")))
    largest, mean = largest_and_mean(image, reference)
    print("      parallel vs serial: largest %.4f (%.1f/255), mean %.5f" % (largest, 255 * largest, mean))
    t.check(largest <= 2.0 / 255 + 1e-9 and mean < 0.5 / 255,
            "the parallel image is the serial one up to 8-bit compositing")
    Hide(spread, view)

    # Negative control: partitions not separable in depth, kept as they are.
    direction = [f - p for f, p in zip(view.CameraFocalPoint, view.CameraPosition)]
    slabs = ProgrammableSource(
        OutputDataSetType="vtkUnstructuredGrid",
        Script=sp.SLABS_SCRIPT % {"file": os.path.join(args.data_dir, "bluntfin.vtu"),
                                  "direction": direction},
        ScriptRequestInformation=sp.PIECES_INFO)
    wrong = show_exact(slabs, view, volume)
    wrong.UseDataPartitions = 1
    bad = t.read_png(t.screenshot(view, os.path.join(args.output_dir, "exact-slabs.png")))
    largest, mean = largest_and_mean(bad, reference)
    print("      slabs vs serial: largest %.4f (%.1f/255), mean %.5f" % (largest, 255 * largest, mean))
    t.check(not (largest <= 2.0 / 255 + 1e-9 and mean < 0.5 / 255),
            "the check fails for partitions not separable in depth (it can fail)")
    print("TestExactVolume (parallel): all checks passed")


def main():
    args = t.parse_args(__doc__, options)
    t.load_plugin(args.plugin)
    scene = t.read_scene("bluntfin.json")
    view = t.make_view(SIZE)
    reader = t.read_grid(args.data_dir)
    if args.reference_dir:
        parallel(args, scene, view, reader)
    else:
        serial(args, scene, view, reader)


if __name__ == "__main__":
    main()
