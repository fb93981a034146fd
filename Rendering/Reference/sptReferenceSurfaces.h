#ifndef sptReferenceSurfaces_h
#define sptReferenceSurfaces_h
/**
 * The reference renderer's polygonal surfaces ready for rays: triangles in
 * the camera-centred frame, their colours and opacities per vertex, and a
 * hierarchy over their boxes (docs/scene-format.md, `surfaces`).
 */
#include "sptBoundingVolumeHierarchy.h"
#include "sptTetrahedronCells.h" // Vec3

#include "vtkMatrix4x4.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <array>
#include <vector>

namespace spt
{
/// p' = M p - origin, in double; the origin (the camera position) keeps the
/// numbers small where the rays are, whatever offset the mesh has.
inline Vec3 ToEyeCentered(vtkMatrix4x4* matrix, const double p[3], const Vec3& origin)
{
  double in[4] = { p[0], p[1], p[2], 1.0 }, out[4];
  if (matrix)
  {
    matrix->MultiplyPoint(in, out);
    for (int i = 0; i < 3; ++i)
    {
      out[i] /= out[3];
    }
  }
  else
  {
    std::copy(in, in + 3, out);
  }
  return { out[0] - origin[0], out[1] - origin[1], out[2] - origin[2] };
}

struct SurfaceInput
{
  vtkSmartPointer<vtkPolyData> Surface;
  Vec3 Color;
  vtkSmartPointer<vtkMatrix4x4> Matrix;
  double Opacity = 1.0;
  /// RGBA per point or per cell (an actor's mapped scalars), or none.
  vtkSmartPointer<vtkUnsignedCharArray> Colors;
  bool CellColors = false;
};

struct PreparedSurfaces
{
  using RGBA = std::array<double, 4>;
  std::vector<std::array<Vec3, 3>> Triangles;
  std::vector<std::array<RGBA, 3>> Colors; // per triangle vertex, opacity in [3]
  std::vector<int> Surface;                // which input each triangle is from
  std::vector<bool> Opaque;                // opacity 1 at all three vertices: ends the ray
  spt::BoundingVolumeHierarchy Hierarchy;
  bool AnyTranslucent = false;
};

/// Triangulates inputs and places them relative to origin (the camera).
void PrepareSurfaces(
  const std::vector<SurfaceInput>& inputs, const Vec3& origin, PreparedSurfaces& prepared);
}

#endif
