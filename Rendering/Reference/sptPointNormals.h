/**
 * @file sptPointNormals.h
 * @brief Point normals for the CPU ray casters (docs/model.md section 8):
 *        the vertex gradients interpolated linearly inside each cell.
 *
 * A vertex's gradient is the volume-weighted mean of its cells' gradients
 * (spt::ComputeVertexGradients, here of the cells placed where the rays are,
 * so the gradients are in world axes). Inside a cell their linear
 * interpolation is an affine field G(x) = Constant + Jacobian x, whose row i
 * is the gradient of the interpolated component i (spt::LinearGradient of the
 * four vertex values). Along a ray it is linear in t, so a segment carries it
 * exactly as its gradients at its two ends (RaySegment::GradientFront and
 * GradientBack), and spt::IntegrateRay shades every quadrature node with the
 * normal there.
 */
#ifndef sptPointNormals_h
#define sptPointNormals_h

#include "sptRayIntegral.h"
#include "sptRenderingReferenceModule.h" // For export macro
#include "sptTetrahedronCells.h"

#include <array>
#include <vector>

namespace spt
{
struct TetrahedralMesh;

/// The interpolated vertex gradient inside one cell: Constant + Jacobian x.
struct CellGradientField
{
  std::array<double, 3> Constant = { 0.0, 0.0, 0.0 };
  std::array<double, 9> Jacobian = { 0, 0, 0, 0, 0, 0, 0, 0, 0 }; ///< row-major
};

inline void GradientAtPoint(const CellGradientField& field, const double x[3], double g[3])
{
  for (int i = 0; i < 3; ++i)
  {
    g[i] = field.Constant[i] + field.Jacobian[3 * i] * x[0] + field.Jacobian[3 * i + 1] * x[1] +
      field.Jacobian[3 * i + 2] * x[2];
  }
}

/**
 * One field per entry of tetrahedra (ids into mesh's tetrahedra), with
 * placed[p] the position of mesh point p where the rays are (the same
 * placement as the cells'). Cell scalars give zero fields (no gradient).
 */
SPTRENDERINGREFERENCE_EXPORT void PrepareCellGradientFields(const TetrahedralMesh& mesh,
  const std::vector<Vec3>& placed, const std::vector<vtkIdType>& tetrahedra,
  std::vector<CellGradientField>& fields);

/**
 * As ShadeSegmentByCell (the gradient opacity of the cell's own gradient),
 * with the shading's gradients at the segment's ends taken from field along
 * origin + t * direction (point normals).
 */
inline void ShadeSegmentByPoints(const VolumeShading& volume, const SegmentShading* shaded,
  const double cellGradient[3], const CellGradientField& field, const double origin[3],
  const double direction[3], RaySegment& segment)
{
  ShadeSegmentByCell(volume, shaded, cellGradient, segment);
  if (shaded)
  {
    const double front[3] = { origin[0] + segment.TFront * direction[0],
      origin[1] + segment.TFront * direction[1], origin[2] + segment.TFront * direction[2] };
    const double back[3] = { origin[0] + segment.TBack * direction[0],
      origin[1] + segment.TBack * direction[1], origin[2] + segment.TBack * direction[2] };
    GradientAtPoint(field, front, segment.GradientFront.data());
    GradientAtPoint(field, back, segment.GradientBack.data());
  }
}
}

#endif
