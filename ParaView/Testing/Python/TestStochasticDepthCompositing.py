"""pvbatch test of depth compositing (ParallelCompositing = Depth) on N ranks.

    mpiexec -np N pvbatch --mpi TestStochasticDepthCompositing.py --cases a,b,...

Every case keeps its cells where a ProgrammableSource puts them (no
redistribution) and must give the serial estimator: its images of seeds 1
and 2 are checked against the serial images of seeds 11 and 12 (all cells on
rank 0, every other rank empty, ordered compositing: one image over empty
ones) with the statistical check of TestStochasticParallel.py (sptpvtest.
agreement: D = MSE(P1, S1) - MSE(P1, P2)/2 - MSE(S1, S2)/2 <= 3 SE + (1/255)^2
per channel). Independent seeds make the parallel and serial noise
independent whatever the cells' numbering.

Cases (ranks: N):
  slabs           rank 0 the front and back thirds along the view, the others
                  the middle third (cell id modulo N-1): not separable in depth
  slabs-ordered   the same partitions with ordered compositing: must FAIL the
                  check (the negative control: the check can fail)
  modulo          cell id modulo N (every rank a thinned copy of the volume)
  modulo-all      the same, the repetitions composited all at once
  enclosed        the last rank a core (the cells nearest the centre), the
                  others the shell around it (cell id modulo N-1)
  two-volumes     bluntfin on rank 0 and a moved, rotated copy through it on
                  rank 1 (serial: both on rank 0)
  empty-rank      cell id modulo N-1 on ranks 0 ... N-2, nothing on the last
With --connect HOST:PORT it runs as a pvpython client of a pvserver (the
plugin loaded on both sides) and the cases run on the server's ranks.

  rank-fails      rank 1 holds cells without the colour array: an error on
                  every rank, no volume drawn, and no hang (the test's driver
                  looks for the error in the output)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sptpvtest as t  # noqa: E402

from paraview import servermanager  # noqa: E402
from paraview.simple import Connect, Hide, LoadPlugin, ProgrammableSource  # noqa: E402

# Every rank builds its own part of the cells; case and view direction are
# substituted. Cell centres, a depth along the view, ids: numpy only.
PARTS_SCRIPT = """
import numpy
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkAppendFilter
from vtkmodules.vtkFiltersGeneral import vtkTransformFilter
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
from vtkmodules.vtkParallelCore import vtkMultiProcessController
try:
    from vtkmodules.vtkFiltersCore import vtkCellCenters, vtkExtractCells  # VTK 9.2
except ImportError:
    from vtkmodules.vtkFiltersCore import vtkCellCenters
    from vtkmodules.vtkFiltersExtraction import vtkExtractCells
controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId()
ranks = controller.GetNumberOfProcesses()
case = %(case)r
reader = vtkXMLUnstructuredGridReader()
reader.SetFileName(%(file)r)
reader.Update()
grid = reader.GetOutput()

def moved_copy():
    transform = vtkTransform()
    transform.Translate(6.0, 2.0, 1.5)
    transform.RotateZ(30.0)
    moved = vtkTransformFilter()
    moved.SetInputData(grid)
    moved.SetTransform(transform)
    moved.Update()
    return moved.GetOutput()

def cells(keep):
    ids = vtkIdList()
    for cell in numpy.nonzero(keep)[0]:
        ids.InsertNextId(int(cell))
    extract = vtkExtractCells()
    extract.SetInputData(grid)
    extract.SetCellList(ids)
    extract.Update()
    return extract.GetOutput()

n = grid.GetNumberOfCells()
index = numpy.arange(n)
centers = vtkCellCenters()
centers.SetInputData(grid)
centers.Update()
xyz = numpy.asarray(dsa.WrapDataObject(centers.GetOutput()).Points)
if case == "serial":
    part = cells(index >= 0) if rank == 0 else cells(index < 0)
elif case == "serial-two-volumes":
    if rank == 0:
        append = vtkAppendFilter()
        append.AddInputData(grid)
        append.AddInputData(moved_copy())
        append.Update()
        part = append.GetOutput()
    else:
        part = cells(index < 0)
elif case == "two-volumes":
    part = grid if rank == 0 else (moved_copy() if rank == 1 else cells(index < 0))
elif case in ("modulo", "modulo-all"):
    part = cells(index %% ranks == rank)
elif case == "empty-rank":
    part = cells(index %% (ranks - 1) == rank) if rank < ranks - 1 else cells(index < 0)
elif case in ("slabs", "slabs-ordered"):
    depth = xyz @ numpy.array(%(direction)r)
    third = (depth.max() - depth.min()) / 3.0
    outer = (depth < depth.min() + third) | (depth > depth.max() - third)
    part = cells(outer if rank == 0 else (~outer & (index %% (ranks - 1) == rank - 1)))
elif case == "enclosed":
    lo, hi = xyz.min(axis=0), xyz.max(axis=0)
    r = numpy.linalg.norm((xyz - 0.5 * (lo + hi)) / (hi - lo), axis=1)
    core = r < numpy.quantile(r, 0.4)
    part = cells(core if rank == ranks - 1 else (~core & (index %% (ranks - 1) == rank)))
elif case == "rank-fails":
    part = cells(index %% ranks == rank)
    if rank == 1:
        part.GetPointData().RemoveArray("Density")
self.GetOutput().ShallowCopy(part)
"""
# Every rank produces its own part (a source makes piece 0 only, otherwise).
PIECES_INFO = """
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm
self.GetOutputInformation(0).Set(vtkAlgorithm.CAN_HANDLE_PIECE_REQUEST(), 1)
"""
CASES = ("slabs", "slabs-ordered", "modulo", "modulo-all", "enclosed", "two-volumes",
         "empty-rank", "rank-fails")
MODES = {"Ordered": 0, "Depth, per repetition": 1, "Depth, all repetitions at once": 2}


def options(parser):
    parser.add_argument("--cases", default=",".join(CASES))
    parser.add_argument("--repetitions", type=int, default=16)
    parser.add_argument("--size", type=int, default=96)
    parser.add_argument("--connect", default="",
                        help="HOST:PORT of a pvserver to run on (client-server mode)")


class Scene:
    def __init__(self, args):
        self.args = args
        self.scene = t.read_scene("bluntfin.json")
        self.volume = self.scene["volumes"][0]
        self.view = t.make_view((args.size, args.size))
        self.shown = []

    def source(self, case, direction):
        return ProgrammableSource(
            OutputDataSetType="vtkUnstructuredGrid",
            Script=PARTS_SCRIPT % {"case": case, "direction": direction,
                                   "file": os.path.join(self.args.data_dir, "bluntfin.vtu")},
            ScriptRequestInformation=PIECES_INFO)

    def render(self, case, mode, seeds, direction=None):
        """The images (seeds) of case's partition in mode."""
        for shown in self.shown:
            Hide(shown, self.view)
        source = self.source(case, direction or [0.0, 0.0, -1.0])
        self.shown = [source]
        display = t.show_stochastic(source, self.view, self.volume, self.args.repetitions,
                                    seed=seeds[0])
        display.UseDataPartitions = 1  # ordered mode: keep the partitions, no redistribution
        display.ParallelCompositing = mode
        t.place_camera(self.view, self.scene["camera"])
        images = []
        for seed in seeds:
            display.Seed = seed
            name = "%s-%s-seed%d.png" % (case, mode.split(",")[0].lower(), seed)
            images.append(t.read_png(t.screenshot(self.view, os.path.join(self.args.output_dir,
                                                                          name))))
        return images


def main():
    args = t.parse_args(__doc__, options)
    if args.connect:
        # Client-server: the plugin on the server (its ranks) and on this client.
        host, port = args.connect.rsplit(":", 1)
        Connect(host, int(port))
        LoadPlugin(args.plugin, remote=True, ns=globals())
        LoadPlugin(args.plugin, remote=False, ns=globals())
        ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
        t.check(ranks >= 2, "connected to pvserver on %d ranks" % ranks)
    else:
        t.load_plugin(args.plugin)
        ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
        t.check(ranks >= 2, "running on %d MPI ranks" % ranks)
    cases = [c for c in args.cases.split(",") if c]
    for case in cases:
        if case not in CASES:
            t.fail("unknown case %s (known: %s)" % (case, ", ".join(CASES)))
    scene = Scene(args)
    t.place_camera(scene.view, scene.scene["camera"])
    direction = [f - p for f, p in zip(scene.view.CameraFocalPoint, scene.view.CameraPosition)]
    serial = None
    for case in cases:
        if case == "rank-fails":
            images = scene.render(case, "Depth, per repetition", [1])
            t.check(t.coverage_fraction(images[0]) == 0.0,
                    "rank-fails: no volume is drawn when rank 1 cannot render (and no rank hangs)")
            continue
        if case == "two-volumes":
            reference = scene.render("serial-two-volumes", "Ordered", [11, 12])
        else:
            if serial is None:
                serial = scene.render("serial", "Ordered", [11, 12], direction)
                t.check(t.coverage_fraction(serial[0]) > 0.15, "the serial image shows the volume")
            reference = serial
        mode = ("Ordered" if case == "slabs-ordered" else
                "Depth, all repetitions at once" if case == "modulo-all" else
                "Depth, per repetition")
        parallel = scene.render(case, mode, [1, 2], direction)
        agrees = t.agreement(parallel[0], reference[0], parallel, reference,
                             "%s, %s, %d ranks" % (case, mode, ranks))
        if case == "slabs-ordered":
            t.check(not agrees, "slabs-ordered: ordered compositing of partitions not separable "
                    "in depth fails the check (it can fail)")
        else:
            t.check(agrees, "%s: the depth-composited image agrees with the serial one" % case)
    print("TestStochasticDepthCompositing: all checks passed")


if __name__ == "__main__":
    main()
