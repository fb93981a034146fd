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

#include <algorithm>
#include <cmath>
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
 * Whether a tetrahedron with edges e1, e2, e3 from its first vertex holds
 * any medium: its volume must exceed 1e-12 of the cube of its longest of
 * those edges. Repeated nodes and coplanar vertices (spx and bluntfin have
 * such cells) give zero, and their face planes would be undefined; slivers
 * of relative thickness 1e-6 still count. The reference and the mapper
 * apply the same rule, so they draw the same cells.
 */
inline bool TetrahedronHasVolume(const double e1[3], const double e2[3], const double e3[3])
{
  const double det = e1[0] * (e2[1] * e3[2] - e2[2] * e3[1]) -
    e1[1] * (e2[0] * e3[2] - e2[2] * e3[0]) + e1[2] * (e2[0] * e3[1] - e2[1] * e3[0]);
  double longest = 0.0;
  for (const double* e : { e1, e2, e3 })
  {
    longest = std::max(longest, e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  }
  longest = std::sqrt(longest);
  return std::abs(det) > 1e-12 * longest * longest * longest;
}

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
