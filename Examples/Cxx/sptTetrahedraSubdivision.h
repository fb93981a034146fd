/**
 * @file sptTetrahedraSubdivision.h
 * @brief Grows a tetrahedral grid without changing the field it shows, for
 *        spt-bench's cost-against-cell-count rows (--subdivide).
 *
 * SubdivideTetrahedra splits every tetrahedron into 8 (the regular red
 * refinement): a new point at each edge midpoint, shared by the cells around
 * the edge, the four corner tetrahedra and the inner octahedron cut into four
 * along one diagonal. Every point array is averaged on the edge, which is
 * exact for the piecewise-linear field the mappers and the reference
 * interpolate: the refined grid shows the same image, only with 8 times the
 * cells. Cell data is copied to each child. Children keep the parent's
 * orientation (sign of the volume).
 *
 * Pure: no GL, no pipeline; unit-tested in Testing/Unit/TestTetrahedraSubdivision.cxx.
 */
#ifndef sptTetrahedraSubdivision_h
#define sptTetrahedraSubdivision_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkUnstructuredGrid;

namespace spt
{
/// grid refined once (8 children per tetrahedron); nullptr with error when a
/// cell is not a VTK_TETRA.
vtkSmartPointer<vtkUnstructuredGrid> SubdivideTetrahedra(
  vtkUnstructuredGrid* grid, std::string& error);

/// grid as tetrahedra only: itself when it already is, else through
/// vtkDataSetTriangleFilter (as the mappers split hexahedra, wedges, ...).
vtkSmartPointer<vtkUnstructuredGrid> AsTetrahedra(vtkUnstructuredGrid* grid);

/// grid as n grids: cells interleaved (cell id modulo n), points and point data shared.
std::vector<vtkSmartPointer<vtkUnstructuredGrid>> InterleaveCells(vtkUnstructuredGrid* grid, int n);
}

#endif
