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
mapper.SetRepetitionCount(0)
checks["RepetitionCount clamps to 1"] = mapper.GetRepetitionCount() == 1

failed = [name for name, ok in checks.items() if not ok]
for name in failed:
    print("ERROR: expected", name)
print("vtkspt from", vtkspt.__file__)
sys.exit(1 if failed else 0)
