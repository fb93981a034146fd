#!/usr/bin/python3
"""What the mapper could know about a scene before drawing, per volume: cells, the
bounding box's diagonal D, the optical depth scale (mean and median extinction over the
dataset's points times D), the mean optical depth per cell (mean extinction times
D / cells^(1/3)) and the extinction-weighted spread (standard deviation) of the colour
map over the points. docs/estimator-track-length.md ("The default") uses it to look for
a per-scene rule between the estimators.

    /usr/bin/python3 scripts/scene-optical-scales.py [SPT_DATA_DIR]   (from the source tree)
"""
import glob
import json
import math
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

data = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join("..", "shared", "data"))
grids = {}


def read(path):
    if path not in grids:
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(path)
        reader.Update()
        grids[path] = reader.GetOutput()
    return grids[path]


def piecewise(nodes, s, k):
    return np.interp(s, [n[0] for n in nodes], [n[k] for n in nodes])


for scene in sorted(glob.glob("Examples/Scenes/*.json")):
    description = json.load(open(scene))
    rows = []
    for v in description["volumes"]:
        path = v["file"].replace("${DATA}", data)
        path = path if os.path.isabs(path) else os.path.join(os.path.dirname(scene), path)
        grid = read(path)
        array = grid.GetPointData().GetArray(v["array"]) or grid.GetCellData().GetArray(v["array"])
        s = vtk_to_numpy(array).astype(float)
        if s.ndim > 1:
            component = v.get("component", -1)
            s = np.linalg.norm(s, axis=1) if component < 0 else s[:, component]
        # The model's extinction: sigma = -ln(1 - a) / unit distance, a clamped below 1.
        alpha = np.clip(piecewise(v["opacity"], s, 1), 0.0, 1.0 - 1e-6)
        sigma = -np.log(1.0 - alpha) / v.get("unit_distance", 1.0)
        b = grid.GetBounds()
        diagonal = math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
        cells = grid.GetNumberOfCells()
        colours = v.get("color", [[0.0, 1.0, 1.0, 1.0]])
        c = np.stack([piecewise(colours, s, k) for k in (1, 2, 3)], 1)
        w = sigma / max(sigma.sum(), 1e-30)
        mean = (w[:, None] * c).sum(0)
        spread = math.sqrt((w * ((c - mean) ** 2).sum(1)).sum())
        rows.append("cells %d, D %.2f, mean sigma D %.2f, median sigma D %.2f, "
                    "mean sigma per cell %.3f, colour spread %.3f"
                    % (cells, diagonal, sigma.mean() * diagonal, np.median(sigma) * diagonal,
                       sigma.mean() * diagonal / cells ** (1.0 / 3.0), spread))
    print("%s (%d volumes, %d surfaces): %s" % (os.path.basename(scene), len(description["volumes"]),
          len(description.get("surfaces", [])), " | ".join(rows)))
