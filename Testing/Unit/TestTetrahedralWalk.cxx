// The walk through face neighbours (sptTetrahedralWalk.h) against closed forms
// and against the test of every cell: a block of cubes with a hole (not
// convex), two components, rays through edges and vertices, rays that start
// inside (a camera inside: from the cell that holds the eye, or the fallback
// where the eye is on a face, an edge or a vertex), and a non-conforming
// mesh whose hanging faces the walk re-enters.
#include "sptTetrahedralWalk.h"
#include "sptTetrahedralMesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

namespace
{
/// Cubes of side 1 at the given integer corners, each split into the six
/// tetrahedra of the Freudenthal triangulation (conforming between cubes);
/// points shared by id through a map of the lattice. Scalar x + 2y + 3z.
void AddCubes(spt::TetrahedralMesh& mesh, const std::vector<std::array<int, 3>>& corners,
  double scale = 1.0, std::array<double, 3> offset = { 0, 0, 0 })
{
  std::map<std::tuple<long, long, long>, vtkIdType> ids;
  // Keys of points already in the mesh, so cubes added later share them.
  for (std::size_t p = 0; p < mesh.Points.size(); p += 3)
  {
    ids[std::make_tuple(std::lround(mesh.Points[p] * 1024), std::lround(mesh.Points[p + 1] * 1024),
      std::lround(mesh.Points[p + 2] * 1024))] = static_cast<vtkIdType>(p / 3);
  }
  auto point = [&](double x, double y, double z) {
    const auto key = std::make_tuple(std::lround(x * 1024), std::lround(y * 1024), std::lround(z * 1024));
    auto found = ids.find(key);
    if (found != ids.end())
    {
      return found->second;
    }
    const vtkIdType id = static_cast<vtkIdType>(mesh.Points.size() / 3);
    mesh.Points.insert(mesh.Points.end(), { x, y, z });
    mesh.Scalars.push_back(x + 2 * y + 3 * z);
    ids[key] = id;
    return id;
  };
  const int permutations[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
    { 2, 1, 0 } };
  for (const auto& corner : corners)
  {
    for (const auto& order : permutations)
    {
      double p[3] = { offset[0] + scale * corner[0], offset[1] + scale * corner[1],
        offset[2] + scale * corner[2] };
      mesh.Tetrahedra.push_back(point(p[0], p[1], p[2]));
      for (int step = 0; step < 3; ++step)
      {
        p[order[step]] += scale;
        mesh.Tetrahedra.push_back(point(p[0], p[1], p[2]));
      }
    }
  }
}

spt::Vec3 Identity(const double* p)
{
  return { p[0], p[1], p[2] };
}

struct Traced
{
  std::vector<spt::TetrahedralWalk::Crossing> Crossings;
  double Length() const
  {
    double length = 0.0;
    for (const auto& crossing : this->Crossings)
    {
      length += crossing.TOut - crossing.TIn;
    }
    return length;
  }
};

Traced Trace(const spt::TetrahedralWalk& walk, const double origin[3], const double direction[3],
  double tEnd, spt::TetrahedralWalk::Workspace& workspace)
{
  double inverse[3];
  for (int i = 0; i < 3; ++i)
  {
    inverse[i] = 1.0 / direction[i];
  }
  Traced traced;
  walk.Trace(origin, direction, inverse, tEnd, workspace,
    [&](const spt::TetrahedralWalk::Crossing& crossing) { traced.Crossings.push_back(crossing); },
    [&]() { traced.Crossings.clear(); });
  return traced;
}

/// The crossings of every cell, by the shared clip: what the walk must find.
Traced TraceEveryCell(const spt::TetrahedralMesh& mesh, const double origin[3],
  const double direction[3], double tEnd)
{
  std::vector<spt::PreparedTetrahedron> cells;
  std::vector<vtkIdType> source;
  std::vector<std::array<double, 6>> boxes;
  spt::PrepareTetrahedronCells(mesh, Identity, cells, source, boxes);
  Traced traced;
  for (const auto& cell : cells)
  {
    spt::CellCrossing crossing;
    if (spt::ClipRayToTetrahedron(cell, origin, direction, 0.0, tEnd, crossing))
    {
      traced.Crossings.push_back({ crossing.TIn, crossing.TOut,
        spt::ScalarAlongRay(cell, origin, direction, crossing.TIn),
        spt::ScalarAlongRay(cell, origin, direction, crossing.TOut) });
    }
  }
  return traced;
}

void ExpectSameCrossings(Traced a, Traced b, const std::string& what)
{
  auto byStart = [](const spt::TetrahedralWalk::Crossing& x, const spt::TetrahedralWalk::Crossing& y) {
    return x.TIn < y.TIn;
  };
  std::sort(a.Crossings.begin(), a.Crossings.end(), byStart);
  std::sort(b.Crossings.begin(), b.Crossings.end(), byStart);
  ASSERT_EQ(a.Crossings.size(), b.Crossings.size()) << what;
  for (std::size_t i = 0; i < a.Crossings.size(); ++i)
  {
    EXPECT_EQ(a.Crossings[i].TIn, b.Crossings[i].TIn) << what << " crossing " << i;
    EXPECT_EQ(a.Crossings[i].TOut, b.Crossings[i].TOut) << what << " crossing " << i;
    EXPECT_NEAR(a.Crossings[i].SIn, b.Crossings[i].SIn, 1e-12) << what << " crossing " << i;
    EXPECT_NEAR(a.Crossings[i].SOut, b.Crossings[i].SOut, 1e-12) << what << " crossing " << i;
  }
}

/// A 4 x 4 x 4 block without the cube at (1, 1, 1) and the 2 x 2 column at
/// x, y in {2}, z any (a tunnel through it), and a second block apart.
spt::TetrahedralMesh BlockWithHoles()
{
  spt::TetrahedralMesh mesh;
  std::vector<std::array<int, 3>> corners;
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 4; ++y)
      for (int z = 0; z < 4; ++z)
      {
        if ((x == 1 && y == 1 && z == 1) || (x == 2 && y == 2))
        {
          continue;
        }
        corners.push_back({ x, y, z });
      }
  corners.push_back({ 6, 0, 0 });
  corners.push_back({ 7, 0, 0 });
  AddCubes(mesh, corners);
  return mesh;
}
}

TEST(TetrahedralWalk, AxisRaysThroughEdgesAndVerticesHaveTheLengthInsideTheBlock)
{
  const spt::TetrahedralMesh mesh = BlockWithHoles();
  spt::TetrahedralWalk walk;
  double bounds[6] = { 1e30, -1e30, 1e30, -1e30, 1e30, -1e30 };
  walk.Build(mesh, Identity, { 0, 0, 0 }, bounds);
  EXPECT_EQ(walk.GetNumberOfCells(), mesh.GetNumberOfTetrahedra());
  EXPECT_EQ(walk.GetNumberOfNonManifoldFaces(), 0u);
  spt::TetrahedralWalk::Workspace workspace;
  // Along x at every lattice point and half-lattice point of (y, z): through
  // vertices, edges and faces of the Freudenthal cells, and the open
  // interiors. The closed form: 4 per row of the block, less the holes, plus
  // 2 for the second block on its row.
  for (int j = 0; j <= 8; ++j)
  {
    for (int k = 0; k <= 8; ++k)
    {
      const double y = 0.5 * j, z = 0.5 * k;
      const double origin[3] = { -1.0, y, z }, direction[3] = { 1.0, 0.0, 0.0 };
      const Traced traced = Trace(walk, origin, direction, 20.0, workspace);
      ExpectSameCrossings(traced, TraceEveryCell(mesh, origin, direction, 20.0),
        "y " + std::to_string(y) + " z " + std::to_string(z));
      if (j % 2 == 1 && k % 2 == 1 && y < 4 && z < 4)
      {
        double expected = 4.0;
        expected -= (y > 1 && y < 2 && z > 1 && z < 2) ? 1.0 : 0.0;
        expected -= (y > 2 && y < 3) ? 1.0 : 0.0;
        expected += (y < 1 && z < 1) ? 2.0 : 0.0;
        EXPECT_NEAR(traced.Length(), expected, 1e-12) << "y " << y << " z " << z;
      }
    }
  }
  // The same rows off the cells' faces and edges: every ray walks (the
  // fallback is for the degenerate rays above), with the same closed form.
  spt::TetrahedralWalk::Workspace generic;
  for (int j = 0; j < 4; ++j)
  {
    for (int k = 0; k < 4; ++k)
    {
      const double y = j + 0.37, z = k + 0.71;
      const double origin[3] = { -1.0, y, z }, direction[3] = { 1.0, 0.0, 0.0 };
      const Traced traced = Trace(walk, origin, direction, 20.0, generic);
      double expected = 4.0 - (j == 1 && k == 1 ? 1.0 : 0.0) - (j == 2 ? 1.0 : 0.0) +
        (j == 0 && k == 0 ? 2.0 : 0.0);
      EXPECT_NEAR(traced.Length(), expected, 1e-12) << "y " << y << " z " << z;
    }
  }
  EXPECT_EQ(generic.Walks, 16u);
  EXPECT_EQ(generic.Fallbacks, 0u);
}

TEST(TetrahedralWalk, RandomRaysAndRaysFromInsideFindEveryCrossing)
{
  const spt::TetrahedralMesh mesh = BlockWithHoles();
  spt::TetrahedralWalk walk;
  double bounds[6] = { 1e30, -1e30, 1e30, -1e30, 1e30, -1e30 };
  walk.Build(mesh, Identity, { 0, 0, 0 }, bounds);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  spt::TetrahedralWalk::Workspace workspace;
  for (int r = 0; r < 600; ++r)
  {
    // Half start outside the block, half inside it (the camera inside).
    const bool inside = r % 2 == 1;
    double origin[3], direction[3], norm = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      origin[i] = inside ? 4.0 * unit(random) : -3.0 + 10.0 * unit(random);
      direction[i] = unit(random) - 0.5;
      norm += direction[i] * direction[i];
    }
    for (double& d : direction)
    {
      d /= std::sqrt(norm);
    }
    const double tEnd = 2.0 + 10.0 * unit(random); // sometimes ends inside
    ExpectSameCrossings(Trace(walk, origin, direction, tEnd, workspace),
      TraceEveryCell(mesh, origin, direction, tEnd), "ray " + std::to_string(r));
  }
  EXPECT_GT(workspace.Walks, 250u);
}

TEST(TetrahedralWalk, HangingFacesAreLeftAndReentered)
{
  // A cube of side 2 beside eight cubes of side 1: the face x = 2 is one
  // pair of triangles on the left, eight on the right (with the points
  // there shared, the coarse triangles match none of the fine ones).
  spt::TetrahedralMesh mesh;
  AddCubes(mesh, { { 0, 0, 0 } }, 2.0);
  std::vector<std::array<int, 3>> fine;
  for (int x = 2; x < 4; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 2; ++z)
        fine.push_back({ x, y, z });
  AddCubes(mesh, fine);
  spt::TetrahedralWalk walk;
  double bounds[6] = { 1e30, -1e30, 1e30, -1e30, 1e30, -1e30 };
  walk.Build(mesh, Identity, { 0, 0, 0 }, bounds);
  spt::TetrahedralWalk::Workspace workspace;
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int r = 0; r < 200; ++r)
  {
    // Along x (with a slight tilt) through the whole: length 4 / cos.
    const double origin[3] = { -1.0, 0.1 + 1.8 * unit(random), 0.1 + 1.8 * unit(random) };
    double direction[3] = { 1.0, 0.02 * (unit(random) - 0.5), 0.02 * (unit(random) - 0.5) };
    const double norm = std::sqrt(direction[0] * direction[0] + direction[1] * direction[1] +
      direction[2] * direction[2]);
    for (double& d : direction)
    {
      d /= norm;
    }
    const Traced traced = Trace(walk, origin, direction, 20.0, workspace);
    EXPECT_NEAR(traced.Length(), 4.0 / direction[0], 1e-12) << "ray " << r;
    ExpectSameCrossings(traced, TraceEveryCell(mesh, origin, direction, 20.0), "ray " + std::to_string(r));
  }
  EXPECT_EQ(workspace.Fallbacks, 0u) << "the hanging faces are re-entered, not fallen back on";
}

namespace
{
/// Rays from one eye (perspective) or from a plane (parallel) toward +x with
/// a spread of directions: the camera at eye.
struct CameraRays
{
  std::size_t Rays = 0;
};

CameraRays TraceCamera(const spt::TetrahedralMesh& mesh, const spt::TetrahedralWalk& walk,
  const double eye[3], bool parallel, spt::TetrahedralWalk::Workspace& workspace)
{
  CameraRays counts;
  const int side = 24;
  for (int row = 0; row < side; ++row)
  {
    for (int column = 0; column < side; ++column)
    {
      const double u = (column + 0.5) / side - 0.5, v = (row + 0.5) / side - 0.5;
      double origin[3] = { eye[0], eye[1], eye[2] };
      double direction[3] = { 1.0, 0.9 * u + 0.013, 0.7 * v - 0.021 };
      if (parallel)
      {
        // Rays side by side from a near plane through the eye.
        origin[1] += 0.6 * u;
        origin[2] += 0.6 * v;
        direction[1] = 0.113;
        direction[2] = -0.071;
      }
      const double norm = std::sqrt(
        direction[0] * direction[0] + direction[1] * direction[1] + direction[2] * direction[2]);
      for (double& d : direction)
      {
        d /= norm;
      }
      const double tEnd = 3.0 + 6.0 * (row % 3) / 2.0; // some end inside the mesh
      ExpectSameCrossings(Trace(walk, origin, direction, tEnd, workspace),
        TraceEveryCell(mesh, origin, direction, tEnd),
        std::string(parallel ? "parallel" : "perspective") + " ray " + std::to_string(row) + "," +
          std::to_string(column));
      ++counts.Rays;
    }
  }
  return counts;
}
}

TEST(TetrahedralWalk, CameraInsideAConvexMeshWalksEveryRay)
{
  // A 4 x 4 x 4 block (convex), the eye strictly inside a cell.
  spt::TetrahedralMesh mesh;
  std::vector<std::array<int, 3>> corners;
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 4; ++y)
      for (int z = 0; z < 4; ++z)
        corners.push_back({ x, y, z });
  AddCubes(mesh, corners);
  spt::TetrahedralWalk walk;
  double bounds[6] = { 1e30, -1e30, 1e30, -1e30, 1e30, -1e30 };
  walk.Build(mesh, Identity, { 0, 0, 0 }, bounds);
  const double eye[3] = { 1.31, 2.17, 1.73 };
  for (bool parallel : { false, true })
  {
    spt::TetrahedralWalk::Workspace workspace;
    const CameraRays counts = TraceCamera(mesh, walk, eye, parallel, workspace);
    EXPECT_EQ(workspace.Fallbacks, 0u) << (parallel ? "parallel" : "perspective");
    EXPECT_EQ(workspace.Walks, counts.Rays);
    EXPECT_EQ(workspace.InsideStarts, counts.Rays);
  }
}

TEST(TetrahedralWalk, CameraInsideANonConvexMeshReentersAndFallsBackOnFaces)
{
  const spt::TetrahedralMesh mesh = BlockWithHoles();
  spt::TetrahedralWalk walk;
  double bounds[6] = { 1e30, -1e30, 1e30, -1e30, 1e30, -1e30 };
  walk.Build(mesh, Identity, { 0, 0, 0 }, bounds);
  // The eye in a cell before the hole at (1, 1, 1) and the tunnel: the rays
  // leave and re-enter through the boundary hierarchy, and reach the second
  // block; all of them walk.
  {
    const double eye[3] = { 0.41, 1.37, 1.53 };
    spt::TetrahedralWalk::Workspace workspace;
    const CameraRays counts = TraceCamera(mesh, walk, eye, false, workspace);
    EXPECT_EQ(workspace.Fallbacks, 0u);
    EXPECT_EQ(workspace.InsideStarts, counts.Rays);
  }
  // The eye in the hole (outside every cell, inside the mesh's box): the
  // path of rays from outside, no start inside.
  {
    const double eye[3] = { 1.43, 1.61, 1.37 };
    spt::TetrahedralWalk::Workspace workspace;
    TraceCamera(mesh, walk, eye, false, workspace);
    EXPECT_EQ(workspace.Fallbacks, 0u);
    EXPECT_EQ(workspace.InsideStarts, 0u);
  }
  // The eye on a shared face (x = y inside a cube), on an edge (the cube's
  // diagonal) and on vertices of the lattice inside the mesh: the same
  // crossings, through the fallback.
  for (const std::array<double, 3>& eye : { std::array<double, 3>{ 0.5, 0.5, 0.25 },
         std::array<double, 3>{ 0.5, 0.5, 0.5 }, std::array<double, 3>{ 1.0, 3.0, 2.0 },
         std::array<double, 3>{ 3.0, 1.0, 2.0 } })
  {
    spt::TetrahedralWalk::Workspace workspace;
    const CameraRays counts = TraceCamera(mesh, walk, eye.data(), false, workspace);
    EXPECT_EQ(workspace.Fallbacks, counts.Rays) << eye[0] << " " << eye[1] << " " << eye[2];
  }
  // Parallel rays from a plane through an inside eye: origins in several
  // cells, each found from the last one's.
  {
    const double eye[3] = { 0.41, 1.37, 1.53 };
    spt::TetrahedralWalk::Workspace workspace;
    const CameraRays counts = TraceCamera(mesh, walk, eye, true, workspace);
    EXPECT_EQ(workspace.Fallbacks, 0u);
    EXPECT_EQ(workspace.InsideStarts, counts.Rays);
  }
}
