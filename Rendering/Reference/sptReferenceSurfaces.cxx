#include "sptReferenceSurfaces.h"

#include "sptSurfaceTriangles.h"

#include <algorithm>

namespace spt
{
//------------------------------------------------------------------------------
void PrepareSurfaces(
  const std::vector<SurfaceInput>& inputs, const Vec3& origin, PreparedSurfaces& prepared)
{
  std::vector<BoundingVolumeHierarchy::Box> boxes;
  for (std::size_t index = 0; index < inputs.size(); ++index)
  {
    const SurfaceInput& input = inputs[index];
    const SurfaceTriangles triangles(input.Surface, input.Colors, input.CellColors,
      { input.Color[0], input.Color[1], input.Color[2], input.Opacity });
    vtkPolyData* mesh = triangles.GetMesh();
    triangles.ForEachTriangle([&](const vtkIdType ids[3],
                                const std::array<PreparedSurfaces::RGBA, 3>& vertexColors) {
      bool opaque = true;
      for (int v = 0; v < 3; ++v)
      {
        opaque = opaque && vertexColors[v][3] >= 1.0;
      }
      std::array<Vec3, 3> triangle;
      BoundingVolumeHierarchy::Box box;
      for (int v = 0; v < 3; ++v)
      {
        triangle[v] = ToEyeCentered(input.Matrix, mesh->GetPoint(ids[v]), origin);
      }
      for (int axis = 0; axis < 3; ++axis)
      {
        box[2 * axis] = std::min({ triangle[0][axis], triangle[1][axis], triangle[2][axis] });
        box[2 * axis + 1] = std::max({ triangle[0][axis], triangle[1][axis], triangle[2][axis] });
      }
      prepared.Triangles.push_back(triangle);
      prepared.Colors.push_back(vertexColors);
      prepared.Surface.push_back(static_cast<int>(index));
      prepared.Opaque.push_back(opaque);
      prepared.AnyTranslucent = prepared.AnyTranslucent || !opaque;
      boxes.push_back(box);
    });
  }
  prepared.Hierarchy.Build(boxes);
}
}
