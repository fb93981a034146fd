// Unit tests of spt::SubdivideTetrahedra (spt-bench --subdivide): the refined
// grid must show the same piecewise-linear field with 8 times the cells.
#include "sptTetrahedraSubdivision.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
double SignedVolume(vtkUnstructuredGrid* grid, vtkIdType cell)
{
  vtkIdType count;
  const vtkIdType* ids;
  grid->GetCellPoints(cell, count, ids);
  double p[4][3];
  for (int i = 0; i < 4; ++i)
  {
    grid->GetPoint(ids[i], p[i]);
  }
  double e[3][3];
  for (int i = 0; i < 3; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      e[i][k] = p[i + 1][k] - p[0][k];
    }
  }
  return (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
           e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
           e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0])) /
    6.0;
}

double Linear(const double x[3])
{
  return 0.5 + 2.0 * x[0] - 3.0 * x[1] + 0.25 * x[2];
}

/// Two tetrahedra sharing the face (1, 2, 3), the second one wound the other
/// way, with a linear point field "f" and a cell field "id".
vtkSmartPointer<vtkUnstructuredGrid> TwoTetrahedra()
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0.0, 0.0, 0.0);
  points->InsertNextPoint(2.0, 0.0, 0.0);
  points->InsertNextPoint(0.0, 1.5, 0.0);
  points->InsertNextPoint(0.0, 0.0, 1.0);
  points->InsertNextPoint(1.5, 1.5, 1.5);
  grid->SetPoints(points);
  const vtkIdType first[4] = { 0, 1, 2, 3 };
  const vtkIdType second[4] = { 4, 1, 2, 3 }; // negative volume
  grid->InsertNextCell(VTK_TETRA, 4, first);
  grid->InsertNextCell(VTK_TETRA, 4, second);
  vtkNew<vtkDoubleArray> f;
  f->SetName("f");
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    double x[3];
    points->GetPoint(p, x);
    f->InsertNextValue(Linear(x));
  }
  grid->GetPointData()->SetScalars(f);
  vtkNew<vtkIdTypeArray> id;
  id->SetName("id");
  id->InsertNextValue(10);
  id->InsertNextValue(20);
  grid->GetCellData()->AddArray(id);
  return grid;
}
}

TEST(TetrahedraSubdivision, EightChildrenPerCellAndSharedMidpoints)
{
  auto grid = TwoTetrahedra();
  std::string error;
  auto fine = spt::SubdivideTetrahedra(grid, error);
  ASSERT_TRUE(fine) << error;
  EXPECT_EQ(fine->GetNumberOfCells(), 8 * grid->GetNumberOfCells());
  // 5 corners + 9 distinct edges (6 + 6 - 3 on the shared face).
  EXPECT_EQ(fine->GetNumberOfPoints(), 5 + 9);
  for (vtkIdType c = 0; c < fine->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(fine->GetCellType(c), VTK_TETRA);
  }
  // Refining again: 64 cells per original one.
  auto finer = spt::SubdivideTetrahedra(fine, error);
  ASSERT_TRUE(finer) << error;
  EXPECT_EQ(finer->GetNumberOfCells(), 64 * grid->GetNumberOfCells());
}

TEST(TetrahedraSubdivision, VolumeAndOrientationArePreserved)
{
  auto grid = TwoTetrahedra();
  std::string error;
  auto fine = spt::SubdivideTetrahedra(grid, error);
  ASSERT_TRUE(fine) << error;
  for (vtkIdType parent = 0; parent < grid->GetNumberOfCells(); ++parent)
  {
    const double volume = SignedVolume(grid, parent);
    double sum = 0.0;
    for (vtkIdType child = 8 * parent; child < 8 * parent + 8; ++child)
    {
      const double v = SignedVolume(fine, child);
      // Each child is a non-degenerate piece of the same orientation.
      EXPECT_GT(v * volume, 0.0) << "child " << child;
      EXPECT_NEAR(std::abs(v), std::abs(volume) / 8.0, 1e-12) << "child " << child;
      sum += v;
    }
    EXPECT_NEAR(sum, volume, 1e-12);
  }
}

TEST(TetrahedraSubdivision, PointDataIsTheLinearFieldAtMidpoints)
{
  auto grid = TwoTetrahedra();
  std::string error;
  auto fine = spt::SubdivideTetrahedra(grid, error);
  ASSERT_TRUE(fine) << error;
  auto* f = vtkDoubleArray::SafeDownCast(fine->GetPointData()->GetArray("f"));
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(f->GetNumberOfTuples(), fine->GetNumberOfPoints());
  for (vtkIdType p = 0; p < fine->GetNumberOfPoints(); ++p)
  {
    double x[3];
    fine->GetPoint(p, x);
    EXPECT_NEAR(f->GetValue(p), Linear(x), 1e-12) << "point " << p;
  }
  // The scalars attribute survives (the mappers' default array).
  EXPECT_EQ(fine->GetPointData()->GetScalars(), f);
}

TEST(TetrahedraSubdivision, CellDataIsCopiedToEachChild)
{
  auto grid = TwoTetrahedra();
  std::string error;
  auto fine = spt::SubdivideTetrahedra(grid, error);
  ASSERT_TRUE(fine) << error;
  auto* id = vtkIdTypeArray::SafeDownCast(fine->GetCellData()->GetArray("id"));
  ASSERT_NE(id, nullptr);
  ASSERT_EQ(id->GetNumberOfTuples(), 16);
  for (vtkIdType c = 0; c < 16; ++c)
  {
    EXPECT_EQ(id->GetValue(c), c < 8 ? 10 : 20);
  }
}

TEST(TetrahedraSubdivision, OtherCellsAreRefusedOrTetrahedralizedFirst)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  for (int k = 0; k < 8; ++k)
  {
    points->InsertNextPoint(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  }
  grid->SetPoints(points);
  const vtkIdType hexahedron[8] = { 0, 1, 3, 2, 4, 5, 7, 6 };
  grid->InsertNextCell(VTK_HEXAHEDRON, 8, hexahedron);
  std::string error;
  EXPECT_FALSE(spt::SubdivideTetrahedra(grid, error));
  EXPECT_NE(error.find("not a tetrahedron"), std::string::npos) << error;

  auto tetrahedra = spt::AsTetrahedra(grid);
  ASSERT_TRUE(tetrahedra);
  ASSERT_GT(tetrahedra->GetNumberOfCells(), 0);
  auto fine = spt::SubdivideTetrahedra(tetrahedra, error);
  ASSERT_TRUE(fine) << error;
  double total = 0.0;
  for (vtkIdType c = 0; c < fine->GetNumberOfCells(); ++c)
  {
    total += std::abs(SignedVolume(fine, c));
  }
  EXPECT_NEAR(total, 1.0, 1e-12); // the unit cube
}

TEST(TetrahedraSubdivision, InterleavedPartsHoldEveryCellOnce)
{
  auto grid = TwoTetrahedra();
  std::string error;
  auto fine = spt::SubdivideTetrahedra(grid, error);
  ASSERT_TRUE(fine) << error;
  const auto parts = spt::InterleaveCells(fine, 3);
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[0]->GetNumberOfCells() + parts[1]->GetNumberOfCells() +
      parts[2]->GetNumberOfCells(),
    fine->GetNumberOfCells());
  EXPECT_EQ(parts[1]->GetNumberOfCells(), 5); // cells 1, 4, 7, 10, 13
}
