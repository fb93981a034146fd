"""pvbatch test on 2 ranks: a translucent Contour taken by a Stochastic Volume
whose cells and surface pieces lie on both ranks
(ParaView/docs/translucent-surfaces.md, "In parallel").

    mpiexec -np 2 pvbatch --mpi TestStochasticTranslucentParallel.py --output-dir DIR

The scene of TestStochasticTranslucentSurfaces.py (bluntfin, its Density 2.0
contour at Opacity 0.4, Examples/Scenes/bluntfin-isosurface.json's transfer
functions, colour and camera), with bluntfin's cells split into
slabs across the view direction: rank 0 the front and back thirds, rank 1 the
middle third, so the contour of each rank's cells (its surface pieces) lies
in front of and behind the other rank's, and no order of the ranks is a
visibility order.

- "Depth, per repetition": every rank draws its cells and its surface pieces
  into its own particle buffer, composited by depth. The screenshot agrees
  with the exact reference (BluntfinIsosurfaceReference.png) within the
  estimator's noise at the test's LR (sptpvtest.agreement, seeds 1 and 2, on the whole image
  and on the surface's pixels), as the serial test does;
- negative control: the same with rank 1's surface pieces dropped (a filter
  that empties the contour on rank 1) must fail the check on the surface's
  pixels;
- with --kd-tree, "Ordered" (ParaView's ordered compositing, the default), the cells
  redistributed into k-d tree boxes (RedistributeDataSet, and the view's own
  redistribution of the translucent contour into the same boxes): measured
  against the reference with the same check (the depth pair's noise), its
  verdict printed (what the docs state);
- "Ordered" with the slabs kept as they are (UseDataPartitions on): the
  ranks' bounds overlap, the check must fail on the surface's pixels, and the
  representation warns once (the ctest driver expect-output.sh requires the
  warning).

128 x 128, LR 8 (--repetitions), the Stratified Coverage estimator as the
serial test.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sptpvtest as t  # noqa: E402
from TestStochasticTranslucentSurfaces import (REFERENCE, REFERENCE_VOLUME, agrees,  # noqa: E402
                                               surface_pixels, taken)

from paraview import servermanager  # noqa: E402
from paraview.simple import (ColorBy, Contour, Hide, ProcessIdScalars, ProgrammableFilter,  # noqa: E402
                             ProgrammableSource, RedistributeDataSet, Show)
from TestStochasticParallel import PIECES_INFO, SLABS_SCRIPT  # noqa: E402

SIZE = (128, 128)
BLUNTFIN_CELLS = 187395

# Empties its input on rank 1 (the negative control: rank 1's pieces lost).
DROP_RANK_1 = """
from vtkmodules.vtkParallelCore import vtkMultiProcessController
if vtkMultiProcessController.GetGlobalController().GetLocalProcessId() == 1:
    self.GetOutput().Initialize()  # (the filter starts from a copy of its input)
else:
    self.GetOutput().ShallowCopy(self.GetInput())
"""


def options(parser):
    parser.add_argument("--repetitions", type=int, default=8)
    parser.add_argument("--kd-tree", action="store_true",
                        help="also measure Ordered compositing of k-d tree partitions")


def on_both_ranks(source, label, ranks):
    owners = ProcessIdScalars(Input=source)
    owners.UpdatePipeline()
    span = tuple(owners.PointData["ProcessId"].GetRange())
    t.check(span == (0.0, ranks - 1.0), "%s lies on every rank (ProcessId %g ... %g)"
            % (label, span[0], span[1]))


def show_contour(source, view, surface):
    contour = Contour(Input=source)
    contour.ContourBy = ["POINTS", "Density"]
    contour.Isosurfaces = [2.0]
    return contour, style(Show(contour, view), surface)


def style(shown, surface):
    shown.SetRepresentationType("Surface")
    ColorBy(shown, None)
    shown.AmbientColor = surface["color"]
    shown.DiffuseColor = surface["color"]
    shown.Opacity = surface["opacity"]
    return shown


def main():
    args = t.parse_args(__doc__, options)
    t.load_plugin(args.plugin)
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    t.check(ranks == 2, "running on %d MPI ranks" % ranks)
    scene = t.read_scene("bluntfin-isosurface.json")
    volume_tf, surface = scene["volumes"][0], scene["surfaces"][0]
    out = lambda name: os.path.join(args.output_dir, name + ".png")  # noqa: E731
    reference = t.read_png(os.path.join(args.baseline_dir, REFERENCE))
    mask = surface_pixels(reference, t.read_png(os.path.join(args.baseline_dir, REFERENCE_VOLUME)))
    view = t.make_view(SIZE)
    t.place_camera(view, scene["camera"])
    direction = [f - p for f, p in zip(view.CameraFocalPoint, view.CameraPosition)]

    # Depth compositing: slabs, each rank's contour pieces its own.
    slabs = ProgrammableSource(
        OutputDataSetType="vtkUnstructuredGrid",
        Script=SLABS_SCRIPT % {"file": os.path.join(args.data_dir, "bluntfin.vtu"),
                               "direction": direction},
        ScriptRequestInformation=PIECES_INFO)
    on_both_ranks(slabs, "bluntfin's cells (slabs)", ranks)
    t.check(slabs.GetDataInformation().GetNumberOfCells() == BLUNTFIN_CELLS,
            "each of the %d cells on one rank" % BLUNTFIN_CELLS)
    volume = t.show_stochastic(slabs, view, volume_tf, repetitions=args.repetitions, seed=1)
    volume.UseDataPartitions = 1
    volume.ParallelCompositing = "Depth, per repetition"
    contour, shown = show_contour(slabs, view, surface)
    slab_contour = contour
    on_both_ranks(contour, "the contour", ranks)
    t.place_camera(view, scene["camera"])
    first = t.read_png(t.screenshot(view, out("depth")))
    t.check(taken(volume) == 1, "depth compositing: the Stochastic Volume takes the contour")
    volume.Seed = 2
    second = t.read_png(t.screenshot(view, out("depth-seed2")))
    noise = (first, second)
    whole, on_surface = agrees(first, reference, noise, mask, "Depth, 2 ranks, contour on both")
    t.check(whole and on_surface,
            "depth compositing on 2 ranks: the reference within the noise at LR %d"
            % args.repetitions)

    # Negative control: rank 1's surface pieces dropped.
    volume.Seed = 1
    Hide(contour, view)
    dropped = ProgrammableFilter(Input=contour, Script=DROP_RANK_1)
    dropped.UpdatePipeline()
    dropped_cells = dropped.GetDataInformation().GetNumberOfCells()
    all_cells = contour.GetDataInformation().GetNumberOfCells()
    print("      contour: %d triangles, %d of them on rank 0 (kept by the control)"
          % (all_cells, dropped_cells))
    t.check(0 < dropped_cells < all_cells, "the control drops rank 1's pieces only")
    style(Show(dropped, view), surface)
    control = t.read_png(t.screenshot(view, out("control-rank1-pieces-dropped")))
    t.check(taken(volume) == 1, "control: the rank-0 pieces taken")
    t.check(not agrees(control, reference, noise, mask, "control: rank 1's pieces dropped")[1],
            "control: without rank 1's pieces the check fails on the surface's pixels")
    Hide(dropped, view)
    Hide(slabs, view)

    if args.kd_tree:
        kd_tree(args, view, scene, reference, noise, mask, out)

    # Ordered with the slabs kept as they are (UseDataPartitions): rank 0's
    # bounds hold rank 1's, so the view hands each rank the contour inside
    # its bounds (rank 0 all of it) and orders the ranks by overlapping
    # boxes: wrong, and the representation warns (the test's driver looks
    # for the warning).
    volume = Show(slabs, view)
    volume.ParallelCompositing = "Ordered"
    style(Show(slab_contour, view), surface)
    t.place_camera(view, scene["camera"])
    overlapping = t.read_png(t.screenshot(view, out("ordered-overlapping-partitions")))
    t.check(taken(volume) == 1, "ordered, overlapping partitions: the contour taken")
    t.check(not agrees(overlapping, reference, noise, mask,
                       "Ordered, 2 ranks, overlapping partitions (UseDataPartitions)")[1],
            "ordered compositing of overlapping partitions fails the check on the surface's pixels")
    volume.RepetitionCount = 1
    t.screenshot(view, out("ordered-overlapping-partitions-again"))  # no second warning
    print("TestStochasticTranslucentParallel: all checks passed")


def kd_tree(args, view, scene, reference, noise, mask, out):
    """Ordered compositing (the default) of k-d tree partitions: measured."""
    volume_tf, surface = scene["volumes"][0], scene["surfaces"][0]
    ranks = 2
    spread = RedistributeDataSet(Input=t.read_grid(args.data_dir))
    on_both_ranks(spread, "bluntfin's cells (k-d tree)", ranks)
    ordered = t.show_stochastic(spread, view, volume_tf, repetitions=args.repetitions, seed=1)
    contour, shown = show_contour(spread, view, surface)
    on_both_ranks(contour, "the contour of the k-d tree partitions", ranks)
    t.place_camera(view, scene["camera"])
    image = t.read_png(t.screenshot(view, out("ordered")))
    t.check(taken(ordered) == 1, "ordered compositing: the Stochastic Volume takes the contour")
    # The noise of the depth-composited pair: the same estimator and LR.
    verdict = agrees(image, reference, noise, mask, "Ordered, 2 ranks, k-d tree partitions")
    print("      Ordered compositing with the contour taken: %s the check (whole image %s, "
          "surface's pixels %s)" % ("passes" if verdict[0] and verdict[1] else "fails",
                                    "ok" if verdict[0] else "out", "ok" if verdict[1] else "out"))
    Hide(contour, view)
    Hide(spread, view)


if __name__ == "__main__":
    main()
