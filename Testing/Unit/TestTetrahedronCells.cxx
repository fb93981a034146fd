// The cell preparation of the CPU ray casters (sptTetrahedronCells.h) against
// closed forms: inward planes, the linear scalar, the crossing of a ray, the
// bitwise-opposite planes of a shared face and the fill rule in it.
#include "sptTetrahedronCells.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
// The corner tetrahedron and its mirror through the face x + y + z = 1.
const spt::Vec3 Corner[4] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
const vtkIdType CornerIds[4] = { 0, 1, 2, 3 };
const spt::Vec3 Mirror[4] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 1 } };
const vtkIdType MirrorIds[4] = { 1, 2, 3, 4 };

double Linear(const spt::Vec3& p)
{
  return 1.0 + 2.0 * p[0] + 3.0 * p[1] + 4.0 * p[2];
}

spt::PreparedTetrahedron Prepare(const spt::Vec3 p[4], const vtkIdType ids[4])
{
  const double s[4] = { Linear(p[0]), Linear(p[1]), Linear(p[2]), Linear(p[3]) };
  spt::PreparedTetrahedron cell;
  EXPECT_TRUE(spt::PrepareTetrahedron(p, ids, s, cell));
  return cell;
}
}

TEST(TetrahedronCells, PlanesPointInwardAndPassThroughTheirFaces)
{
  const spt::PreparedTetrahedron cell = Prepare(Corner, CornerIds);
  for (int f = 0; f < 4; ++f)
  {
    const double* plane = &cell.Planes[4 * f];
    auto at = [&](const spt::Vec3& p) {
      return plane[0] * p[0] + plane[1] * p[1] + plane[2] * p[2] + plane[3];
    };
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(at(Corner[spt::TetrahedronFaces[f][k]]), 0.0, 1e-15) << "face " << f;
    }
    EXPECT_GT(at(Corner[f]), 0.0) << "the opposite vertex lies inside, face " << f;
  }
}

TEST(TetrahedronCells, ScalarIsTheLinearFieldItInterpolates)
{
  const spt::PreparedTetrahedron cell = Prepare(Corner, CornerIds);
  EXPECT_NEAR(cell.Field[4], 2.0, 1e-14);
  EXPECT_NEAR(cell.Field[5], 3.0, 1e-14);
  EXPECT_NEAR(cell.Field[6], 4.0, 1e-14);
  const double origin[3] = { 0.2, 0.1, -1.0 }, direction[3] = { 0.0, 0.0, 1.0 };
  for (double t : { 1.0, 1.3, 1.7 })
  {
    EXPECT_NEAR(spt::ScalarAlongRay(cell, origin, direction, t),
      Linear({ 0.2, 0.1, -1.0 + t }), 1e-14);
  }
}

TEST(TetrahedronCells, RayCrossesOnTheChordBetweenItsFaces)
{
  const spt::PreparedTetrahedron cell = Prepare(Corner, CornerIds);
  // Along z at (0.2, 0.1): in at z = 0 (face 3), out at z = 0.7 (face 0).
  const double origin[3] = { 0.2, 0.1, -1.0 }, direction[3] = { 0.0, 0.0, 1.0 };
  spt::CellCrossing crossing;
  ASSERT_TRUE(spt::ClipRayToTetrahedron(cell, origin, direction, 0.0, 10.0, crossing));
  EXPECT_NEAR(crossing.TIn, 1.0, 1e-15);
  EXPECT_NEAR(crossing.TOut, 1.7, 1e-15);
  EXPECT_EQ(crossing.EntryFace, 3);
  EXPECT_EQ(crossing.ExitFace, 0);
  // Cut by the ray's own ends: those ends are no face.
  ASSERT_TRUE(spt::ClipRayToTetrahedron(cell, origin, direction, 1.2, 1.5, crossing));
  EXPECT_EQ(crossing.TIn, 1.2);
  EXPECT_EQ(crossing.TOut, 1.5);
  EXPECT_EQ(crossing.EntryFace, -1);
  EXPECT_EQ(crossing.ExitFace, -1);
  // Beside the cell (x + y > 1): no crossing.
  const double beside[3] = { 0.7, 0.6, -1.0 };
  EXPECT_FALSE(spt::ClipRayToTetrahedron(cell, beside, direction, 0.0, 10.0, crossing));
  // A diagonal ray through the centroid: the chord's length by hand. From
  // (0, 0, 0) along (1, 1, 1)/sqrt(3) the cell ends on x + y + z = 1.
  const double diagonal[3] = { 1.0 / std::sqrt(3.0), 1.0 / std::sqrt(3.0), 1.0 / std::sqrt(3.0) };
  const double start[3] = { -diagonal[0], -diagonal[1], -diagonal[2] };
  ASSERT_TRUE(spt::ClipRayToTetrahedron(cell, start, diagonal, 0.0, 10.0, crossing));
  EXPECT_NEAR(crossing.TOut - crossing.TIn, 1.0 / std::sqrt(3.0), 1e-15);
}

TEST(TetrahedronCells, SharedFaceHasBitwiseOppositePlanesAndOneOwnerOfARayInIt)
{
  const spt::PreparedTetrahedron a = Prepare(Corner, CornerIds);
  const spt::PreparedTetrahedron b = Prepare(Mirror, MirrorIds);
  // The shared face {1, 2, 3}: opposite vertex 0 in a (face 0), vertex 3 in b (face 3).
  for (int k = 0; k < 4; ++k)
  {
    EXPECT_EQ(a.Planes[k], -b.Planes[12 + k]) << k;
  }
  EXPECT_NE((a.CanonicalInward & 1u) != 0, (b.CanonicalInward & 8u) != 0);
  // A ray through the face leaves a at exactly the t where it enters b.
  const double origin[3] = { 0.3, 0.3, -1.0 }, up[3] = { 0.0, 0.0, 1.0 };
  spt::CellCrossing inA, inB;
  ASSERT_TRUE(spt::ClipRayToTetrahedron(a, origin, up, 0.0, 10.0, inA));
  ASSERT_TRUE(spt::ClipRayToTetrahedron(b, origin, up, 0.0, 10.0, inB));
  EXPECT_EQ(inA.TOut, inB.TIn);
  EXPECT_EQ(inA.ExitFace, 0);
  EXPECT_EQ(inB.EntryFace, 3);
  EXPECT_NEAR(inB.TOut - inB.TIn, 0.6, 1e-15); // z from 0.4 (x + y + z = 1) to 1
  // A ray lying in the shared face (through (0.5, 0.25, 0.25) along (0, 1, -1)):
  // exactly one of the two cells holds it.
  const double inFace[3] = { 0.5, -0.25, 0.75 };
  const double along[3] = { 0.0, 1.0 / std::sqrt(2.0), -1.0 / std::sqrt(2.0) };
  spt::CellCrossing first, second;
  const bool inFirst = spt::ClipRayToTetrahedron(a, inFace, along, 0.0, 10.0, first);
  const bool inSecond = spt::ClipRayToTetrahedron(b, inFace, along, 0.0, 10.0, second);
  EXPECT_NE(inFirst, inSecond);
}

TEST(TetrahedronCells, FlatCellsHoldNoMedium)
{
  const spt::Vec3 flat[4] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 } };
  const spt::Vec3 repeated[4] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 0, 0 }, { 0, 0, 1 } };
  const double s[4] = { 0, 1, 2, 3 };
  spt::PreparedTetrahedron cell;
  EXPECT_FALSE(spt::PrepareTetrahedron(flat, CornerIds, s, cell));
  EXPECT_FALSE(spt::PrepareTetrahedron(repeated, CornerIds, s, cell));
}
