"""pvbatch test of the StochasticTetra plugin on several MPI ranks.

    mpirun -np 2 pvbatch --mpi TestStochasticParallel.py --reference-dir DIR

Renders the scene of TestStochasticVolume.py (bluntfin, seed 1) with the cells
spread over the ranks (RedistributeDataSet: spatial partitions, each cell on
one rank) and ParaView's ordered compositing, and compares it with the serial
images that TestStochasticVolume.py left in DIR (seed 1 and seed 2).

The check is statistical (ParaView/docs/parallel-rendering.md). Serial and parallel
images are independent estimates of the same expected image (the parallel one
draws its cells in another order, so its random numbers differ). With P1, P2
the parallel images of seeds 1 and 2 and S1, S2 the serial ones, per channel,
over the pixels the volume covers,

    D = MSE(P1, S1) - MSE(P1, P2)/2 - MSE(S1, S2)/2

estimates the squared bias b^2 of the parallel image (E[MSE(P1, S1)] =
Var(P) + Var(S) + b^2, E[MSE(X1, X2)] = 2 Var(X)); the pixels' noise is
independent, so D has the standard error SE = std(d)/sqrt(N) of its per-pixel
terms, and the test asks D <= 3 SE + (1/255)^2, i.e.

    RMSE(P1, S1) <= sqrt(MSE(P1, P2)/2 + MSE(S1, S2)/2 + 3 SE + (1/255)^2)

(three standard errors, one 8-bit step for the compositing of 8-bit images).

A negative control then renders partitions that are not separable in depth
(rank 0: the front and back thirds along the view direction, rank 1: the
middle third; kept as they are with UseDataPartitions): no visibility order of
the ranks exists, the compositor's is wrong, and the same check must fail; if
it passed, the test could not detect a wrong parallel image.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sptpvtest as t  # noqa: E402

from paraview import servermanager  # noqa: E402
from paraview.simple import Hide, ProcessIdScalars, ProgrammableSource, RedistributeDataSet  # noqa: E402

SIZE = (256, 256)
BLUNTFIN_CELLS = 187395

# Rank 0 keeps the cells of the front and back thirds along the view
# direction, the other ranks those of the middle third: rank 0's part encloses
# the others' in depth, so no order of the ranks is a visibility order.
SLABS_SCRIPT = """
import numpy
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
from vtkmodules.vtkParallelCore import vtkMultiProcessController
try:
    from vtkmodules.vtkFiltersCore import vtkCellCenters, vtkExtractCells  # VTK 9.2
except ImportError:
    from vtkmodules.vtkFiltersCore import vtkCellCenters
    from vtkmodules.vtkFiltersExtraction import vtkExtractCells
controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId()
reader = vtkXMLUnstructuredGridReader()
reader.SetFileName(%(file)r)
reader.Update()
centers = vtkCellCenters()
centers.SetInputData(reader.GetOutput())
centers.Update()
depth = numpy.asarray(dsa.WrapDataObject(centers.GetOutput()).Points) @ numpy.array(%(direction)r)
third = (depth.max() - depth.min()) / 3.0
outer = (depth < depth.min() + third) | (depth > depth.max() - third)
ids = vtkIdList()
for cell in numpy.nonzero(outer if rank == 0 else ~outer)[0]:
    ids.InsertNextId(int(cell))
extract = vtkExtractCells()
extract.SetInputData(reader.GetOutput())
extract.SetCellList(ids)
extract.Update()
self.GetOutput().ShallowCopy(extract.GetOutput())
"""
# Every rank produces its own part (a source makes piece 0 only, otherwise).
PIECES_INFO = """
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm
self.GetOutputInformation(0).Set(vtkAlgorithm.CAN_HANDLE_PIECE_REQUEST(), 1)
"""


def options(parser):
    parser.add_argument("--reference-dir", required=True,
                        help="where TestStochasticVolume.py wrote bluntfin.png and bluntfin-seed2.png")
    parser.add_argument("--repetitions", type=int, default=16)


def main():
    args = t.parse_args(__doc__, options)
    t.load_plugin(args.plugin)
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    t.check(ranks >= 2, "running on %d MPI ranks" % ranks)
    reference = [os.path.join(args.reference_dir, name)
                 for name in ("bluntfin.png", "bluntfin-seed2.png")]
    for path in reference:
        if not os.path.isfile(path):
            t.fail("serial image %s missing: run TestStochasticVolume.py first" % path)
    serial1, serial2 = (t.read_png(path) for path in reference)
    scene = t.read_scene("bluntfin.json")
    volume = scene["volumes"][0]
    view = t.make_view(SIZE)
    reader = t.read_grid(args.data_dir)

    # The cells spread over the ranks, each on one: the reader alone gives all
    # of them to rank 0.
    spread = RedistributeDataSet(Input=reader)
    owners = ProcessIdScalars(Input=spread)
    owners.UpdatePipeline()
    t.check(tuple(owners.PointData["ProcessId"].GetRange()) == (0.0, ranks - 1.0),
            "RedistributeDataSet puts cells on every rank (ProcessId 0 ... %d)" % (ranks - 1))
    t.check(spread.GetDataInformation().GetNumberOfCells() == BLUNTFIN_CELLS,
            "each of the %d cells is on one rank only" % BLUNTFIN_CELLS)

    display = t.show_stochastic(spread, view, volume, args.repetitions, seed=1)
    t.place_camera(view, scene["camera"])
    parallel = t.read_png(t.screenshot(view, os.path.join(args.output_dir, "parallel.png")))
    t.check(t.coverage_fraction(parallel) > 0.15, "the parallel image shows the volume")
    display.Seed = 2
    parallel2 = t.read_png(t.screenshot(view, os.path.join(args.output_dir, "parallel-seed2.png")))
    t.check(t.agreement(parallel, serial1, (parallel, parallel2), (serial1, serial2),
                        "spatial partitions"),
            "the parallel image agrees with the serial one within the noise")
    Hide(spread, view)

    # Negative control: partitions that are not separable in depth.
    direction = [f - p for f, p in zip(view.CameraFocalPoint, view.CameraPosition)]
    slabs = ProgrammableSource(
        OutputDataSetType="vtkUnstructuredGrid",
        Script=SLABS_SCRIPT % {"file": os.path.join(args.data_dir, "bluntfin.vtu"),
                               "direction": direction},
        ScriptRequestInformation=PIECES_INFO)
    owners = ProcessIdScalars(Input=slabs)
    owners.UpdatePipeline()
    t.check(tuple(owners.PointData["ProcessId"].GetRange()) == (0.0, ranks - 1.0)
            and slabs.GetDataInformation().GetNumberOfCells() == BLUNTFIN_CELLS,
            "slab partitions: rank 0 the front and back thirds, rank 1 the middle")
    wrong = t.show_stochastic(slabs, view, volume, args.repetitions, seed=1)
    wrong.UseDataPartitions = 1  # keep the partitions: ParaView would otherwise redistribute
    bad = t.read_png(t.screenshot(view, os.path.join(args.output_dir, "parallel-slabs.png")))
    wrong.Seed = 2
    bad2 = t.read_png(t.screenshot(view, os.path.join(args.output_dir, "parallel-slabs-seed2.png")))
    t.check(not t.agreement(bad, serial1, (bad, bad2), (serial1, serial2),
                            "front+back / middle slabs"),
            "the check fails for partitions not separable in depth (it can fail)")
    print("TestStochasticParallel: all checks passed")


if __name__ == "__main__":
    main()
