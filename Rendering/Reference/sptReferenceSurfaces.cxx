#include "sptReferenceSurfaces.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTriangleFilter.h"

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
    vtkNew<vtkPolyData> coloured;
    coloured->ShallowCopy(input.Surface);
    if (input.Colors)
    {
      vtkNew<vtkUnsignedCharArray> colors;
      colors->DeepCopy(input.Colors);
      colors->SetName(SurfaceColorsName);
      (input.CellColors ? static_cast<vtkDataSetAttributes*>(coloured->GetCellData())
                        : coloured->GetPointData())
        ->AddArray(colors);
    }
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(coloured);
    triangles->PassVertsOff();
    triangles->PassLinesOff();
    triangles->Update();
    vtkPolyData* mesh = triangles->GetOutput();
    vtkCellArray* polys = mesh->GetPolys();
    auto* colors = vtkUnsignedCharArray::SafeDownCast(input.CellColors
        ? mesh->GetCellData()->GetArray(SurfaceColorsName)
        : mesh->GetPointData()->GetArray(SurfaceColorsName));
    // Cell colours follow the output's cells: verts and lines come first.
    vtkIdType cellId = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines();
    vtkIdType npts;
    const vtkIdType* ids;
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids); ++cellId)
    {
      if (npts != 3)
      {
        continue;
      }
      std::array<PreparedSurfaces::RGBA, 3> vertexColors;
      bool opaque = true;
      for (int v = 0; v < 3; ++v)
      {
        PreparedSurfaces::RGBA& rgba = vertexColors[v];
        if (colors && colors->GetNumberOfComponents() == 4)
        {
          const vtkIdType at = input.CellColors ? cellId : ids[v];
          for (int c = 0; c < 4; ++c)
          {
            rgba[c] = colors->GetTypedComponent(at, c) / 255.0;
          }
        }
        else
        {
          rgba = { input.Color[0], input.Color[1], input.Color[2], input.Opacity };
        }
        opaque = opaque && rgba[3] >= 1.0;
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
    }
  }
  prepared.Hierarchy.Build(boxes);
}
}
