"""Examples/Python/render_volume.py runs as a user runs it (DISPLAY unset) and
does what it says:

- each of 4 renders adds 4 repetitions (4, 8, 12, 16 printed);
- it writes the PNG and the mean as a float32 rows x columns x RGBA array,
  and the PNG is that mean over the black background (8-bit rounding);
- progressive refinement lowers the noise: with seeds 1 and 2, the noise
  variance MSE(A - B) / 2 over the covered pixels after 16 repetitions is at
  most 0.35 of that after one render of 4 (independent numbers give 1/4,
  stratified ones less; fixed seeds, 0.35 leaves 40 % for the estimate's own
  spread over some 4000 pixels).

    TestExampleRenderVolume.py EXAMPLE.py GRID.vtu OUTPUT_DIR
"""
import os
import re
import subprocess
import sys

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

example, grid, output_dir = sys.argv[1:4]
os.makedirs(output_dir, exist_ok=True)
SIZE = 160
failures = []


def check(ok, what):
    print(("ok: " if ok else "ERROR: expected ") + what)
    if not ok:
        failures.append(what)


def run(seed, renders):
    png = os.path.join(output_dir, "render_volume-seed%d-renders%d.png" % (seed, renders))
    for stale in (png, png[:-4] + ".npy"):
        if os.path.exists(stale):
            os.remove(stale)
    environment = dict(os.environ)
    environment.pop("DISPLAY", None)
    result = subprocess.run(
        [sys.executable, example, grid, "--size", str(SIZE), "--renders", str(renders),
         "--repetitions", "4", "--seed", str(seed), "--output", png],
        env=environment, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=300)
    print(result.stdout.rstrip())
    check(result.returncode == 0 and "ERR|" not in result.stdout,
          "the example exits normally with no VTK error (seed %d, %d renders)" % (seed, renders))
    counts = [int(n) for n in re.findall(r"render: (\d+) repetitions", result.stdout)]
    check(counts == [4 * (i + 1) for i in range(renders)],
          "each render adds 4 repetitions (got %s)" % counts)
    return png, numpy.load(png[:-4] + ".npy")


png, mean16 = run(1, 4)
check(mean16.dtype == numpy.float32 and mean16.shape == (SIZE, SIZE, 4),
      "the mean is float32 %d x %d x 4 (got %s %s)" % (SIZE, SIZE, mean16.dtype, mean16.shape))
reader = vtkPNGReader()
reader.SetFileName(png)
reader.Update()
pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()).astype(float)
difference = numpy.abs(pixels[:, :3] - 255.0 * mean16.reshape(-1, 4)[:, :3])
check(difference.max() <= 1.0,
      "the PNG is the mean over black, up to rounding (max difference %.2f)" % difference.max())

_, other16 = run(2, 4)
_, mean4 = run(1, 1)
_, other4 = run(2, 1)
covered = (mean16[..., 3] > 0.01) & (other16[..., 3] > 0.01)
check(covered.sum() > 1000, "more than 1000 covered pixels (got %d)" % covered.sum())
noise16 = numpy.mean((mean16 - other16)[covered][:, :3] ** 2) / 2
noise4 = numpy.mean((mean4 - other4)[covered][:, :3] ** 2) / 2
ratio = noise16 / noise4
print("noise variance: %.3g after 4 repetitions, %.3g after 16 (ratio %.3f)"
      % (noise4, noise16, ratio))
check(0.0 < ratio <= 0.35, "progressive refinement lowers the noise variance to <= 0.35 of one "
      "render's (ratio %.3f)" % ratio)
sys.exit(1 if failures else 0)
