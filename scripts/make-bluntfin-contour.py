#!/usr/bin/python3
"""Writes Examples/Scenes/data/bluntfin-density-2.0.vtp: the isosurface
Density = 2.0 of the shared bluntfin.vtu (vtkContourFilter, no normals, no
scalars; 8,555 triangles), the translucent surface of the scene
bluntfin-isosurface.json (an isosurface at opacity 0.4 inside the volume it
comes from). Regenerate with:
/usr/bin/python3 scripts/make-bluntfin-contour.py [DATA_DIR]  (default ../shared/data)"""
import os
import sys
from vtkmodules.vtkFiltersCore import vtkContourFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridReader

here = os.path.dirname(os.path.abspath(__file__))
data = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "shared", "data")
reader = vtkXMLUnstructuredGridReader()
reader.SetFileName(os.path.join(data, "bluntfin.vtu"))
contour = vtkContourFilter()
contour.SetInputConnection(reader.GetOutputPort())
contour.SetInputArrayToProcess(0, 0, 0, 0, "Density")  # point data
contour.SetValue(0, 2.0)
contour.ComputeNormalsOff()
contour.ComputeScalarsOff()
writer = vtkXMLPolyDataWriter()
writer.SetInputConnection(contour.GetOutputPort())
writer.SetDataModeToBinary()
writer.SetCompressorTypeToZLib()
writer.SetFileName(os.path.join(here, "..", "Examples", "Scenes", "data", "bluntfin-density-2.0.vtp"))
if not writer.Write():
    sys.exit("could not write the contour")
