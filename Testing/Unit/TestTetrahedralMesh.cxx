// The mesh path on its own (sptTetrahedralMesh.h): the degenerate-cell rule
// (TetrahedronHasVolume, which the reference and the mapper both apply), and
// BuildTetrahedralMesh's splitting of linear cells, its NaN rule and its errors.
#include "sptTetrahedralMesh.h"

#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
bool HasVolume(double scale, const double a[3], const double b[3], const double c[3])
{
  const double e1[3] = { scale * a[0], scale * a[1], scale * a[2] };
  const double e2[3] = { scale * b[0], scale * b[1], scale * b[2] };
  const double e3[3] = { scale * c[0], scale * c[1], scale * c[2] };
  return spt::TetrahedronHasVolume(e1, e2, e3);
}

/// The signed volume of tetrahedron t of mesh (1/6 of the determinant).
double Volume(const spt::TetrahedralMesh& mesh, vtkIdType t)
{
  const double* p[4];
  for (int v = 0; v < 4; ++v)
  {
    p[v] = &mesh.Points[3 * mesh.Tetrahedra[4 * t + v]];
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
}

TEST(TetrahedralMesh, DegenerateCellRuleIsRelativeToTheCellsSize)
{
  const double x[3] = { 1, 0, 0 }, y[3] = { 0, 1, 0 }, z[3] = { 0, 0, 1 };
  const double diagonal[3] = { 1, 1, 0 };   // in the plane of x and y
  const double sliver[3] = { 0.3, 0.4, 1e-6 }; // relative thickness 1e-6: kept
  const double flat[3] = { 0.3, 0.4, 1e-13 };  // below the 1e-12 rule: dropped
  for (double scale : { 1e-6, 1.0, 1e6 })
  {
    EXPECT_TRUE(HasVolume(scale, x, y, z)) << scale;
    EXPECT_FALSE(HasVolume(scale, x, y, x)) << "repeated node, scale " << scale;
    EXPECT_FALSE(HasVolume(scale, x, y, diagonal)) << "coplanar, scale " << scale;
    EXPECT_TRUE(HasVolume(scale, x, y, sliver)) << "sliver, scale " << scale;
    EXPECT_FALSE(HasVolume(scale, x, y, flat)) << "flat, scale " << scale;
  }
  // Orientation does not matter (spx's cells are nearly all wound backwards).
  EXPECT_TRUE(HasVolume(1.0, y, x, z));
  const double zero[3] = { 0, 0, 0 };
  EXPECT_FALSE(HasVolume(1.0, zero, zero, zero));
}

TEST(TetrahedralMesh, HexahedronSplitsIntoTetrahedraFillingIt)
{
  // A 2 x 3 x 5 box as one hexahedron, scalar = x + y + z.
  vtkNew<vtkPoints> points;
  const double corners[8][3] = { { 0, 0, 0 }, { 2, 0, 0 }, { 2, 3, 0 }, { 0, 3, 0 },
    { 0, 0, 5 }, { 2, 0, 5 }, { 2, 3, 5 }, { 0, 3, 5 } };
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("s");
  for (const auto& c : corners)
  {
    points->InsertNextPoint(c);
    scalars->InsertNextValue(c[0] + c[1] + c[2]);
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  const vtkIdType hexahedron[8] = { 0, 1, 2, 3, 4, 5, 6, 7 };
  grid->InsertNextCell(VTK_HEXAHEDRON, 8, hexahedron);
  grid->GetPointData()->AddArray(scalars);

  spt::ScalarSelection selection;
  selection.ArrayName = "s";
  spt::TetrahedralMesh mesh;
  std::string error;
  ASSERT_TRUE(spt::BuildTetrahedralMesh(grid, selection, mesh, error)) << error;
  EXPECT_EQ(mesh.InputCells, 1);
  ASSERT_GE(mesh.GetNumberOfTetrahedra(), 5);
  double total = 0.0;
  for (vtkIdType t = 0; t < mesh.GetNumberOfTetrahedra(); ++t)
  {
    EXPECT_GT(std::abs(Volume(mesh, t)), 0.0) << "tetrahedron " << t;
    total += std::abs(Volume(mesh, t));
  }
  EXPECT_NEAR(total, 30.0, 1e-9); // no gap, no overlap
  EXPECT_DOUBLE_EQ(mesh.ScalarRange[0], 0.0);
  EXPECT_DOUBLE_EQ(mesh.ScalarRange[1], 10.0);
  // The field is carried over: each point's scalar is its x + y + z.
  for (std::size_t p = 0; p < mesh.Points.size() / 3; ++p)
  {
    EXPECT_DOUBLE_EQ(
      mesh.Scalars[p], mesh.Points[3 * p] + mesh.Points[3 * p + 1] + mesh.Points[3 * p + 2]);
  }
}

TEST(TetrahedralMesh, CellsTouchingANonFiniteScalarAreDroppedAndCounted)
{
  vtkNew<vtkPoints> points;
  const double coordinates[5][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
    { 1, 1, 1 } };
  for (const auto& c : coordinates)
  {
    points->InsertNextPoint(c);
  }
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("s");
  for (double value : { 1.0, 2.0, 3.0, 4.0, std::numeric_limits<double>::quiet_NaN() })
  {
    scalars->InsertNextValue(value);
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  const vtkIdType first[4] = { 0, 1, 2, 3 }, second[4] = { 1, 2, 3, 4 };
  grid->InsertNextCell(VTK_TETRA, 4, first);
  grid->InsertNextCell(VTK_TETRA, 4, second); // touches the NaN
  grid->GetPointData()->AddArray(scalars);

  spt::ScalarSelection selection;
  selection.ArrayName = "s";
  spt::TetrahedralMesh mesh;
  std::string error;
  ASSERT_TRUE(spt::BuildTetrahedralMesh(grid, selection, mesh, error)) << error;
  EXPECT_EQ(mesh.GetNumberOfTetrahedra(), 1);
  EXPECT_EQ(mesh.SkippedNonFinite, 1);
  EXPECT_DOUBLE_EQ(mesh.ScalarRange[0], 1.0);
  EXPECT_DOUBLE_EQ(mesh.ScalarRange[1], 4.0);

  // Every cell non-finite: an error, not an empty mesh.
  scalars->SetValue(0, std::numeric_limits<double>::infinity());
  scalars->Modified();
  spt::TetrahedralMesh none;
  EXPECT_FALSE(spt::BuildTetrahedralMesh(grid, selection, none, error));
  EXPECT_FALSE(error.empty());
}

TEST(TetrahedralMesh, NonLinearCellsAreRefusedByName)
{
  vtkNew<vtkPoints> points;
  for (int p = 0; p < 10; ++p)
  {
    points->InsertNextPoint(p % 2, (p / 2) % 2, p / 4);
  }
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("s");
  for (int p = 0; p < 10; ++p)
  {
    scalars->InsertNextValue(p);
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  const vtkIdType quadratic[10] = { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 };
  grid->InsertNextCell(VTK_QUADRATIC_TETRA, 10, quadratic);
  grid->GetPointData()->AddArray(scalars);
  spt::ScalarSelection selection;
  selection.ArrayName = "s";
  spt::TetrahedralMesh mesh;
  std::string error;
  EXPECT_FALSE(spt::BuildTetrahedralMesh(grid, selection, mesh, error));
  EXPECT_NE(error.find("vtkQuadraticTetra"), std::string::npos) << error;
}
