"""Cost of depth compositing against ordered compositing (not a test).

    mpiexec -np N pvbatch --mpi BenchDepthCompositing.py [--size 128] [--repetitions 16,64]

scripts/bench-depth-compositing runs it for N = 1 ... 4 and prints one table.
For each compositing mode and LR, bluntfin (Density, 187,395 cells) is
rendered for --frames frames (a new seed each: a whole ensemble per frame);
one CSV row per mode and LR gives the time per frame on rank 0 (the whole
parallel frame: drawing, compositing, IceT) and the bytes each rank handed to
the depth-compositing collectives per frame (CompositedBytes: the same on
every rank). The depth modes keep the cells where they are (cell id modulo
N); the ordered mode starts from the reader (all cells on rank 0) and lets
ParaView redistribute them: its first frame, minus a steady frame, is the
redistribution, reported in its own column with the mesh's size in bytes.
"""
import builtins
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sptpvtest as t  # noqa: E402

from paraview import servermanager  # noqa: E402
from paraview.simple import Hide, ProgrammableSource, Render  # noqa: E402

MODULO_SCRIPT = """
import numpy
from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
from vtkmodules.vtkParallelCore import vtkMultiProcessController
try:
    from vtkmodules.vtkFiltersCore import vtkExtractCells
except ImportError:
    from vtkmodules.vtkFiltersExtraction import vtkExtractCells
controller = vtkMultiProcessController.GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
reader = vtkXMLUnstructuredGridReader()
reader.SetFileName(%(file)r)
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
OUTPUT = "."
PIECES_INFO = """
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm
self.GetOutputInformation(0).Set(vtkAlgorithm.CAN_HANDLE_PIECE_REQUEST(), 1)
"""


def options(parser):
    parser.add_argument("--size", type=int, default=128)
    parser.add_argument("--repetitions", default="16,64")
    parser.add_argument("--frames", type=int, default=2)
    parser.add_argument("--mesh-size", type=int, default=0)
    parser.add_argument("--modes", default="ordered,per-repetition,all-at-once")


def frame_times(view, display, frames):
    times = []
    for f in range(frames):
        display.Seed = 100 + f
        start = time.perf_counter()
        t.screenshot(view, os.path.join(OUTPUT, "bench.png"))
        times.append(time.perf_counter() - start)
    return times


def main():
    args = t.parse_args(__doc__, options)
    global OUTPUT
    OUTPUT = args.output_dir
    t.load_plugin(args.plugin)
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    scene = t.read_scene("bluntfin.json")
    volume = scene["volumes"][0]
    view = t.make_view((args.size, args.size))
    path = os.path.join(args.data_dir, "bluntfin.vtu")
    modes = {"ordered": "Ordered", "per-repetition": "Depth, per repetition",
             "all-at-once": "Depth, all repetitions at once"}
    print("csv,ranks,mode,size,LR,ms_per_frame,bytes_per_rank_per_frame,"
          "redistribution_ms,mesh_bytes", flush=True)
    for lr in [int(x) for x in args.repetitions.split(",")]:
        for mode in args.modes.split(","):
            if mode == "ordered":
                source = t.read_grid(args.data_dir)  # all cells on rank 0: ParaView redistributes
            else:
                source = ProgrammableSource(OutputDataSetType="vtkUnstructuredGrid",
                                            Script=MODULO_SCRIPT % {"file": path},
                                            ScriptRequestInformation=PIECES_INFO)
            source.UpdatePipeline()
            display = t.show_stochastic(source, view, volume, lr, seed=99)
            display.ParallelCompositing = modes[mode]
            display.UseDataPartitions = 0 if mode == "ordered" else 1
            t.place_camera(view, scene["camera"])
            start = time.perf_counter()
            t.screenshot(view, os.path.join(OUTPUT, "bench.png"))  # the first frame: shaders, uploads, (ordered) redistribution
            first = time.perf_counter() - start
            times = frame_times(view, display, args.frames)
            # builtins.min: pvbatch's __main__ has VTK's numpy_interface
            # algorithms star-imported, whose min() is a collective over every
            # rank; only rank 0 runs this script, so it would wait forever.
            steady = builtins.min(times)
            display.UpdatePropertyInformation()
            sent = display.GetPropertyValue("CompositedBytes")
            mesh = source.GetDataInformation().GetMemorySize() * 1024 if args.mesh_size else 0
            redistribution = (first - steady) * 1000.0 if mode == "ordered" and ranks > 1 else 0.0
            print("csv,%d,%s,%d,%d,%.1f,%d,%.1f,%d" % (ranks, mode, args.size, lr, steady * 1000.0,
                                                       sent, redistribution, mesh), flush=True)
            Hide(source, view)
            del display


if __name__ == "__main__":
    main()
