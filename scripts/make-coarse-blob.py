#!/usr/bin/python3
"""Writes Examples/Scenes/data/coarse-blob.vtu: a deliberately coarse tetrahedral
mesh (a 4 x 4 x 4 box of voxels, 5 tetrahedra each after vtkDataSetTriangleFilter,
over [-1, 1]^3) with the point scalar "r", the distance from the centre.

Why so coarse: the depth artifact of fixed particle depths (Front, Middle,
Back) grows with the optical depth of single cells, and the real datasets'
cells are too fine to show it above the noise (docs/several-volumes.md). Regenerate
with: /usr/bin/python3 scripts/make-coarse-blob.py"""
import math
import os
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

image = vtkImageData()
image.SetDimensions(5, 5, 5)
image.SetOrigin(-1.0, -1.0, -1.0)
image.SetSpacing(0.5, 0.5, 0.5)
r = vtkFloatArray()
r.SetName("r")
for k in range(5):
    for j in range(5):
        for i in range(5):
            x, y, z = -1 + 0.5 * i, -1 + 0.5 * j, -1 + 0.5 * k
            r.InsertNextValue(math.sqrt(x * x + y * y + z * z))
# vtkImageData orders points x fastest, as the loops above.
image.GetPointData().SetScalars(r)
tetra = vtkDataSetTriangleFilter()
tetra.SetInputData(image)
tetra.Update()
path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Examples", "Scenes",
                    "data", "coarse-blob.vtu")
writer = vtkXMLUnstructuredGridWriter()
writer.SetFileName(path)
writer.SetInputData(tetra.GetOutput())
writer.SetDataModeToAscii()
writer.Write()
print(path, tetra.GetOutput().GetNumberOfCells(), "tetrahedra")
