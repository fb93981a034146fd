// A surface cut into triangles with its vertices' colours (sptSurfaceTriangles):
// a cell's colour follows the triangles it is cut into, point colours follow
// the points, vertices and lines are left out, and without 4-component
// colours every vertex has the flat colour.
#include "sptSurfaceTriangles.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace
{
using spt::SurfaceRGBA;
using spt::SurfaceTriangles;

struct Seen
{
  std::array<vtkIdType, 3> Ids;
  std::array<SurfaceRGBA, 3> Colors;
};

std::vector<Seen> Visit(const SurfaceTriangles& triangles)
{
  std::vector<Seen> seen;
  triangles.ForEachTriangle([&](const vtkIdType ids[3], const std::array<SurfaceRGBA, 3>& colors) {
    seen.push_back({ { ids[0], ids[1], ids[2] }, colors });
  });
  return seen;
}

/// Points 0..3 of a unit square, a vertex at 0, a line 0-1, the square as
/// one quad (cells: vertex, line, quad).
vtkNew<vtkPolyData> SquareWithVertexAndLine()
{
  vtkNew<vtkPolyData> surface;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(1, 1, 0);
  points->InsertNextPoint(0, 1, 0);
  surface->SetPoints(points);
  vtkNew<vtkCellArray> verts, lines, polys;
  const vtkIdType vertex[1] = { 0 }, line[2] = { 0, 1 }, quad[4] = { 0, 1, 2, 3 };
  verts->InsertNextCell(1, vertex);
  lines->InsertNextCell(2, line);
  polys->InsertNextCell(4, quad);
  surface->SetVerts(verts);
  surface->SetLines(lines);
  surface->SetPolys(polys);
  return surface;
}

vtkNew<vtkUnsignedCharArray> Bytes(int components, const std::vector<unsigned char>& values)
{
  vtkNew<vtkUnsignedCharArray> array;
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()) / components);
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    array->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  return array;
}
}

TEST(SurfaceTriangles, CellColoursFollowTheTrianglesOfTheirCell)
{
  auto surface = SquareWithVertexAndLine();
  // The vertex and the line have colours of their own, which no triangle takes.
  auto colors = Bytes(4, { 255, 0, 0, 255, 0, 255, 0, 255, 51, 102, 153, 204 });
  const SurfaceTriangles triangles(surface, colors, true, { 0.5, 0.5, 0.5, 0.5 });
  const std::vector<Seen> seen = Visit(triangles);
  ASSERT_EQ(seen.size(), 2u); // the quad, cut in two; no vertex, no line
  EXPECT_EQ(triangles.GetMesh()->GetNumberOfVerts(), 0);
  EXPECT_EQ(triangles.GetMesh()->GetNumberOfLines(), 0);
  std::vector<int> uses(4, 0);
  for (const Seen& triangle : seen)
  {
    for (int v = 0; v < 3; ++v)
    {
      ++uses[triangle.Ids[v]];
      EXPECT_DOUBLE_EQ(triangle.Colors[v][0], 0.2);
      EXPECT_DOUBLE_EQ(triangle.Colors[v][1], 0.4);
      EXPECT_DOUBLE_EQ(triangle.Colors[v][2], 0.6);
      EXPECT_DOUBLE_EQ(triangle.Colors[v][3], 0.8);
    }
  }
  // Two triangles over the square's four corners: a diagonal's ends twice.
  EXPECT_EQ(uses[0] + uses[1] + uses[2] + uses[3], 6);
  for (int use : uses)
  {
    EXPECT_GE(use, 1);
    EXPECT_LE(use, 2);
  }
}

TEST(SurfaceTriangles, PointColoursFollowThePointsOfAStrip)
{
  vtkNew<vtkPolyData> surface;
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 5; ++i)
  {
    points->InsertNextPoint(i / 2, i % 2, 0);
  }
  surface->SetPoints(points);
  vtkNew<vtkCellArray> strips;
  const vtkIdType strip[5] = { 0, 1, 2, 3, 4 };
  strips->InsertNextCell(5, strip);
  surface->SetStrips(strips);
  auto colors = Bytes(4, { 0, 0, 0, 255, 51, 0, 0, 255, 102, 0, 0, 255, 153, 0, 0, 255, 204, 0, 0, 0 });
  const SurfaceTriangles triangles(surface, colors, false, { 1.0, 1.0, 1.0, 1.0 });
  const std::vector<Seen> seen = Visit(triangles);
  ASSERT_EQ(seen.size(), 3u);
  for (const Seen& triangle : seen)
  {
    for (int v = 0; v < 3; ++v)
    {
      const vtkIdType id = triangle.Ids[v];
      ASSERT_GE(id, 0);
      ASSERT_LT(id, 5);
      EXPECT_DOUBLE_EQ(triangle.Colors[v][0], 0.2 * id) << id;
      EXPECT_DOUBLE_EQ(triangle.Colors[v][3], id == 4 ? 0.0 : 1.0) << id;
    }
  }
}

TEST(SurfaceTriangles, WithoutFourComponentColoursEveryVertexIsFlat)
{
  auto surface = SquareWithVertexAndLine();
  const SurfaceRGBA flat = { 0.25, 0.5, 0.75, 0.3 };
  auto rgb = Bytes(3, { 255, 0, 0, 0, 255, 0, 0, 0, 255, 9, 9, 9 });
  for (vtkUnsignedCharArray* colors : { static_cast<vtkUnsignedCharArray*>(nullptr), rgb.Get() })
  {
    const std::vector<Seen> seen = Visit(SurfaceTriangles(surface, colors, false, flat));
    ASSERT_EQ(seen.size(), 2u);
    for (const Seen& triangle : seen)
    {
      for (int v = 0; v < 3; ++v)
      {
        EXPECT_EQ(triangle.Colors[v], flat);
      }
    }
  }
}

TEST(SurfaceTriangles, TheSurfaceIsNotChanged)
{
  auto surface = SquareWithVertexAndLine();
  auto colors = Bytes(4, { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12 });
  const SurfaceTriangles triangles(surface, colors, true, { 0.0, 0.0, 0.0, 1.0 });
  EXPECT_EQ(surface->GetNumberOfCells(), 3);
  EXPECT_EQ(surface->GetPolys()->GetNumberOfCells(), 1);
  EXPECT_EQ(surface->GetCellData()->GetNumberOfArrays(), 0);
  EXPECT_EQ(triangles.GetMesh()->GetNumberOfPoints(), 4);
}
