#include "sptSurfaceTriangles.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkMapper.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

namespace
{
/// The name the mapped colours travel under through the triangle filter.
const char* const ColorsName = "sptSurfaceColors";
}

namespace spt
{
//------------------------------------------------------------------------------
SurfaceTriangles::SurfaceTriangles(
  vtkPolyData* surface, vtkUnsignedCharArray* colors, bool cellColors, const SurfaceRGBA& flat)
  : CellColors(cellColors)
  , Flat(flat)
{
  vtkNew<vtkPolyData> coloured;
  coloured->ShallowCopy(surface);
  if (colors)
  {
    vtkNew<vtkUnsignedCharArray> copy;
    copy->DeepCopy(colors);
    copy->SetName(ColorsName);
    (cellColors ? static_cast<vtkDataSetAttributes*>(coloured->GetCellData())
                : coloured->GetPointData())
      ->AddArray(copy);
  }
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(coloured);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  this->Mesh = triangulate->GetOutput();
  this->Colors = vtkUnsignedCharArray::SafeDownCast(cellColors
      ? this->Mesh->GetCellData()->GetArray(ColorsName)
      : this->Mesh->GetPointData()->GetArray(ColorsName));
  if (this->Colors && this->Colors->GetNumberOfComponents() != 4)
  {
    this->Colors = nullptr;
  }
}

//------------------------------------------------------------------------------
SurfaceTriangles SurfaceTriangles::ColouredAsActor(vtkPolyData* surface, vtkActor* actor)
{
  vtkProperty* property = actor->GetProperty();
  int cellFlag = 0;
  vtkUnsignedCharArray* mapped =
    actor->GetMapper()->MapScalars(surface, property->GetOpacity(), cellFlag);
  double color[3];
  property->GetColor(color);
  return SurfaceTriangles(
    surface, mapped, cellFlag == 1, { color[0], color[1], color[2], property->GetOpacity() });
}

//------------------------------------------------------------------------------
vtkPolyData* SurfaceTriangles::GetMesh() const
{
  return this->Mesh;
}

//------------------------------------------------------------------------------
void SurfaceTriangles::ForEachTriangle(const Visitor& visit) const
{
  vtkCellArray* polys = this->Mesh->GetPolys();
  // Cell colours follow the output's cells: verts and lines come first.
  vtkIdType cellId = this->Mesh->GetNumberOfVerts() + this->Mesh->GetNumberOfLines();
  vtkIdType npts;
  const vtkIdType* ids;
  std::array<SurfaceRGBA, 3> colors;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids); ++cellId)
  {
    if (npts != 3)
    {
      continue;
    }
    for (int v = 0; v < 3; ++v)
    {
      if (this->Colors)
      {
        const vtkIdType at = this->CellColors ? cellId : ids[v];
        for (int c = 0; c < 4; ++c)
        {
          colors[v][c] = this->Colors->GetTypedComponent(at, c) / 255.0;
        }
      }
      else
      {
        colors[v] = this->Flat;
      }
    }
    visit(ids, colors);
  }
}
}
