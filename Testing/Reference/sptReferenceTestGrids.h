/**
 * @file sptReferenceTestGrids.h
 * @brief The grid the reference's closed-form tests share: the unit square
 *        times [0, depth] as one hexahedron of constant point scalar "s".
 */
#ifndef sptReferenceTestGrids_h
#define sptReferenceTestGrids_h

#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

namespace spt
{
namespace test
{
/// [0,1] x [0,1] x [0,depth] as one hexahedron whose eight points carry scalar.
inline vtkSmartPointer<vtkUnstructuredGrid> UnitBox(double depth, double scalar)
{
  vtkNew<vtkPoints> points;
  for (int k = 0; k < 2; ++k)
  {
    points->InsertNextPoint(0, 0, k * depth);
    points->InsertNextPoint(1, 0, k * depth);
    points->InsertNextPoint(1, 1, k * depth);
    points->InsertNextPoint(0, 1, k * depth);
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  const vtkIdType hexahedron[8] = { 0, 1, 2, 3, 4, 5, 6, 7 };
  grid->InsertNextCell(VTK_HEXAHEDRON, 8, hexahedron);
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  for (int i = 0; i < 8; ++i)
  {
    s->InsertNextValue(scalar);
  }
  grid->GetPointData()->AddArray(s);
  return grid;
}
}
}

#endif
