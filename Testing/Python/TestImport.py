"""`import vtkspt` gives the mapper, and the object factory returns the OpenGL
implementation (the package imports every module)."""
import sys

import vtkspt

mapper = vtkspt.vtkStochasticTetrahedraMapper()
checks = {
    "New() returns the OpenGL override":
        mapper.GetClassName() == "vtkOpenGLStochasticTetrahedraMapper",
    "it is a vtkUnstructuredGridVolumeMapper":
        mapper.IsA("vtkUnstructuredGridVolumeMapper") == 1,
    "RepetitionCount defaults to 32": mapper.GetRepetitionCount() == 32,
    "the window factory is wrapped":
        vtkspt.vtkOffscreenRenderWindowFactory.GetBackendName(1) == "glx",
}
checks["the estimator defaults to track-length"] = (
    mapper.GetEstimator() == vtkspt.vtkStochasticTetrahedraMapper.TrackLength
    and vtkspt.vtkStochasticTetrahedraMapper.GetEstimatorName(mapper.GetEstimator())
    == "track-length")
mapper.SetEstimatorToPlain()
checks["SetEstimatorToPlain is wrapped"] = (
    mapper.GetEstimator() == vtkspt.vtkStochasticTetrahedraMapper.Plain)
mapper.SetRepetitionCount(0)
checks["RepetitionCount clamps to 1"] = mapper.GetRepetitionCount() == 1
checks["the mapper has one input port per volume"] = (
    mapper.GetNumberOfInputPorts() == vtkspt.vtkStochasticTetrahedraMapper.MaximumNumberOfInputs)
multi = vtkspt.vtkStochasticMultiVolume()
checks["vtkStochasticMultiVolume is a vtkMultiVolume"] = multi.IsA("vtkMultiVolume") == 1
checks["a port without a volume is None, silently"] = multi.FindVolumeOfPort(3) is None

# The exact reference renders from Python: one tetrahedron of constant
# opacity seen head-on; the centre pixel's coverage is 1 - (1 - a)^(L / u).
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import (VTK_TETRA, vtkPiecewiseFunction,
                                           vtkUnstructuredGrid)
from vtkmodules.vtkRenderingCore import (vtkCamera, vtkColorTransferFunction,
                                         vtkVolumeProperty)

points = vtkPoints()
for p in [(-1, -1, 0), (3, -1, 0), (-1, 3, 0), (0, 0, 2)]:
    points.InsertNextPoint(p)
grid = vtkUnstructuredGrid()
grid.SetPoints(points)
grid.InsertNextCell(VTK_TETRA, 4, [0, 1, 2, 3])
scalars = vtkDoubleArray()
scalars.SetName("s")
for _ in range(4):
    scalars.InsertNextValue(0.5)
grid.GetPointData().AddArray(scalars)
opacity = vtkPiecewiseFunction()
opacity.AddPoint(0.0, 0.4)
opacity.AddPoint(1.0, 0.4)
color = vtkColorTransferFunction()
color.AddRGBPoint(0.0, 1.0, 1.0, 1.0)
prop = vtkVolumeProperty()
prop.SetScalarOpacity(opacity)
prop.SetColor(color)
prop.SetScalarOpacityUnitDistance(0.5)
camera = vtkCamera()
camera.SetPosition(0, 0, 10)
camera.SetFocalPoint(0, 0, 0)
camera.ParallelProjectionOn()
camera.SetParallelScale(0.5)
camera.SetClippingRange(1, 20)
reference = vtkspt.vtkStochasticReferenceRenderer()
reference.AddVolume(grid, "s", 0, -1, prop, None)
reference.SetCamera(camera)
reference.SetSize(5, 5)
reference.Update()
centre = reference.GetOutput().GetPointData().GetArray("RGBA").GetTuple4(12)
# The ray through (0, 0) crosses from z = 0 to the face through (0,0,2): L = 2.
expected = 1.0 - (1.0 - 0.4) ** (2.0 / 0.5)
checks["the reference renders from Python"] = abs(centre[3] - expected) < 1e-6

# Without an X server the import has loaded the OSMesa bridge ahead of VTK's
# OpenGL library, by its path relative to the package (build tree and install).
import os  # noqa: E402
if not os.environ.get("DISPLAY"):
    factory = vtkspt.vtkOffscreenRenderWindowFactory
    checks["with no DISPLAY the OSMesa window can work: '%s'" % factory.GetBackendProblem(
        factory.OSMesa)] = factory.GetBackendProblem(factory.OSMesa) == ""

failed = [name for name, ok in checks.items() if not ok]
for name in failed:
    print("ERROR: expected", name)
print("vtkspt from", vtkspt.__file__)
sys.exit(1 if failed else 0)
