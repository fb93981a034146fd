/**
 * @file sptTetrahedralMesh.h
 * @brief An unstructured grid reduced to what the model needs: tetrahedra and
 *        one scalar per point or per cell.
 *
 * Both the reference renderer and the mapper go through BuildTetrahedralMesh,
 * so they see the same field: linear non-tetrahedral cells (hexahedron,
 * wedge, pyramid, voxel) are split by vtkDataSetTriangleFilter, vector arrays
 * reduce to a component or the magnitude, and cells touching a NaN or
 * infinite scalar are dropped (counted in SkippedNonFinite).
 */
#ifndef sptTetrahedralMesh_h
#define sptTetrahedralMesh_h

#include "sptStochasticModelModule.h" // For export macro
#include "vtkType.h"

#include <string>
#include <vector>

class vtkDataSet;

namespace spt
{
/// Which array a volume shows, as a scene file or a mapper names it.
struct ScalarSelection
{
  enum Association
  {
    PointData = 0,
    CellData = 1
  };
  std::string ArrayName;  ///< empty: the active scalars of the association
  int Association = PointData;
  int Component = -1;     ///< -1: magnitude of a vector array; ignored for scalars
};

struct TetrahedralMesh
{
  std::vector<double> Points;        ///< x, y, z per point, untransformed
  std::vector<vtkIdType> Tetrahedra; ///< four point ids per tetrahedron
  std::vector<double> Scalars;       ///< per point, or per tetrahedron if CellScalars
  bool CellScalars = false;
  double ScalarRange[2] = { 0.0, 0.0 };
  vtkIdType SkippedNonFinite = 0;    ///< tetrahedra dropped for NaN/inf scalars
  vtkIdType InputCells = 0;

  vtkIdType GetNumberOfTetrahedra() const
  {
    return static_cast<vtkIdType>(this->Tetrahedra.size() / 4);
  }
};

/**
 * Fills mesh from grid. Returns false with a sentence in error for: no grid,
 * no cells, no such array (the message lists the arrays there are), a
 * component out of range, a cell type that is not a linear 3-D cell (named),
 * or no finite scalar at all.
 */
SPTSTOCHASTICMODEL_EXPORT bool BuildTetrahedralMesh(
  vtkDataSet* grid, const ScalarSelection& selection, TetrahedralMesh& mesh, std::string& error);
}

#endif
