"""pvbatch test of the StochasticTetra plugin on several MPI ranks.

    mpirun -np 2 pvbatch --mpi TestStochasticParallel.py --reference-dir DIR

Renders the scene of TestStochasticVolume.py (bluntfin, seed 1) with the cells
spread over the ranks (RedistributeDataSet: spatial partitions, each cell on
one rank) and ParaView's ordered compositing, and compares it with the serial
images that TestStochasticVolume.py left in DIR (seed 1 and seed 2).

The check is statistical (README, "Parallel rendering"). Serial and parallel
images are independent estimates of the same expected image (the parallel one
draws its cells in another order, so its random numbers differ). Per channel,
over the pixels the volume covers:

    D  = mean (P - S1)^2 - mean (S2 - S1)^2

where P is the parallel image and S1, S2 the serial images of seeds 1 and 2.
Without bias E[D] = Var(P) - Var(S) <= 0 (a partitioned estimate is not noisier
than the serial one), and a bias b adds mean b^2. Pixels are independent, so D
has the standard error SE = std((P - S1)^2 - (S2 - S1)^2) / sqrt(N), and the
test asks, per channel,

    RMSE(P, S1) <= bound = sqrt(MSE(S2, S1) + 3 SE + (1/255)^2)

(3 standard errors, and one 8-bit step for the compositing of 8-bit images).

A negative control then renders partitions that interpenetrate (cell id modulo
the number of ranks, kept as they are with UseDataPartitions): no visibility
order of the ranks exists, the compositor's is wrong, and the same check must
fail; if it passed, the test could not detect a wrong parallel image.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sptpvtest as t  # noqa: E402

from paraview import servermanager  # noqa: E402
from paraview.simple import Hide, ProcessIdScalars, ProgrammableSource, RedistributeDataSet  # noqa: E402

SIZE = (256, 256)
BLUNTFIN_CELLS = 187395

INTERLEAVED_SCRIPT = """
from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkFiltersExtraction import vtkExtractCells
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
from vtkmodules.vtkParallelCore import vtkMultiProcessController
controller = vtkMultiProcessController.GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
reader = vtkXMLUnstructuredGridReader()
reader.SetFileName(%r)
reader.Update()
ids = vtkIdList()
for cell in range(rank, reader.GetOutput().GetNumberOfCells(), ranks):
    ids.InsertNextId(cell)
extract = vtkExtractCells()
extract.SetInputData(reader.GetOutput())
extract.SetCellList(ids)
extract.Update()
self.GetOutput().ShallowCopy(extract.GetOutput())
"""
# Every rank produces its own part (a source makes piece 0 only, otherwise).
INTERLEAVED_INFO = """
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
    t.check(t.agreement(parallel, serial1, serial2, "spatial partitions"),
            "the parallel image agrees with the serial one within the noise")
    Hide(spread, view)

    # Negative control: interpenetrating partitions, no visibility order.
    interleaved = ProgrammableSource(
        OutputDataSetType="vtkUnstructuredGrid",
        Script=INTERLEAVED_SCRIPT % os.path.join(args.data_dir, "bluntfin.vtu"),
        ScriptRequestInformation=INTERLEAVED_INFO)
    owners = ProcessIdScalars(Input=interleaved)
    owners.UpdatePipeline()
    t.check(tuple(owners.PointData["ProcessId"].GetRange()) == (0.0, ranks - 1.0)
            and interleaved.GetDataInformation().GetNumberOfCells() == BLUNTFIN_CELLS,
            "interleaved partitions: cell id modulo %d on every rank" % ranks)
    wrong = t.show_stochastic(interleaved, view, volume, args.repetitions, seed=1)
    wrong.UseDataPartitions = 1  # keep the partitions: ParaView would otherwise redistribute
    t.place_camera(view, scene["camera"])
    bad = t.read_png(t.screenshot(view, os.path.join(args.output_dir, "parallel-interleaved.png")))
    t.check(not t.agreement(bad, serial1, serial2, "interleaved partitions"),
            "the check fails for interpenetrating partitions (it can fail)")
    print("TestStochasticParallel: all checks passed")


if __name__ == "__main__":
    main()
