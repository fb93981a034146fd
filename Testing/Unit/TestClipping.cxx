// Clipping planes (Module/sptClipping.h): VTK's side (the normal's), the
// exact kept piece of a segment for one, two and six planes, oblique and
// parallel rays, the scalar at the clipped ends, the plane's transforms,
// float against double, and bad planes.
#include "sptClipping.h"

#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace
{
spt::HalfSpace Plane(double ox, double oy, double oz, double nx, double ny, double nz)
{
  const double origin[3] = { ox, oy, oz };
  const double normal[3] = { nx, ny, nz };
  spt::HalfSpace plane;
  std::string error;
  EXPECT_TRUE(spt::MakeHalfSpace(origin, normal, plane, error)) << error;
  return plane;
}

bool Clip(const std::vector<spt::HalfSpace>& planes, const double base[3], const double direction[3],
  double& tIn, double& tOut)
{
  return spt::ClipSegmentToHalfSpaces(
    planes.data(), static_cast<int>(planes.size()), base, direction, tIn, tOut);
}
}

// The kept side is (x - origin) . normal >= 0: the side the normal points to.
TEST(Clipping, KeepsTheSideTheNormalPointsTo)
{
  const spt::HalfSpace plane = Plane(3, 0, 0, 1, 0, 0);
  const double base[3] = { 0, 0, 0 }, along[3] = { 1, 0, 0 };
  double tIn = 0.0, tOut = 10.0;
  ASSERT_TRUE(Clip({ plane }, base, along, tIn, tOut));
  EXPECT_DOUBLE_EQ(tIn, 3.0);
  EXPECT_DOUBLE_EQ(tOut, 10.0);
  // The opposite normal keeps the other part.
  tIn = 0.0;
  tOut = 10.0;
  ASSERT_TRUE(Clip({ Plane(3, 0, 0, -1, 0, 0) }, base, along, tIn, tOut));
  EXPECT_DOUBLE_EQ(tIn, 0.0);
  EXPECT_DOUBLE_EQ(tOut, 3.0);
  // A normal's length does not matter.
  const spt::HalfSpace longer = Plane(3, 0, 0, 2.5, 0, 0);
  EXPECT_DOUBLE_EQ(longer.Normal[0], 1.0);
  EXPECT_DOUBLE_EQ(longer.Offset, plane.Offset);
}

// One and two planes cutting a slab 0 <= x <= 10 crossed obliquely: the kept
// length is the closed form (x1 - x0) / cos(theta), and the scalar s = x at
// the clipped ends is the plane's x.
TEST(Clipping, SlabLengthsAndScalars)
{
  for (double theta : { 0.0, 0.3, 1.2, -0.9 })
  {
    const double base[3] = { 0, 0.5, -0.25 };
    const double direction[3] = { std::cos(theta), std::sin(theta), 0.0 };
    const double tIn = 0.0, tOut = 10.0 / std::cos(theta); // through the slab
    const double sIn = 0.0, sOut = 10.0;                     // s = x
    spt::ClippedSegment piece;
    ASSERT_TRUE(spt::ClipScalarSegment(
      { Plane(3, 7, 1, 1, 0, 0) }, base, direction, tIn, tOut, sIn, sOut, piece));
    EXPECT_NEAR(piece.TOut - piece.TIn, 7.0 / std::cos(theta), 1e-12);
    EXPECT_NEAR(piece.SIn, 3.0, 1e-12);
    EXPECT_EQ(piece.SOut, 10.0); // the unclipped end keeps its scalar bit for bit
    ASSERT_TRUE(spt::ClipScalarSegment({ Plane(3, 0, 0, 1, 0, 0), Plane(7.5, -2, 0, -1, 0, 0) },
      base, direction, tIn, tOut, sIn, sOut, piece));
    EXPECT_NEAR(piece.TOut - piece.TIn, 4.5 / std::cos(theta), 1e-12);
    EXPECT_NEAR(piece.SIn, 3.0, 1e-12);
    EXPECT_NEAR(piece.SOut, 7.5, 1e-12);
    // The planes' order does not matter.
    spt::ClippedSegment swapped;
    ASSERT_TRUE(spt::ClipScalarSegment({ Plane(7.5, -2, 0, -1, 0, 0), Plane(3, 0, 0, 1, 0, 0) },
      base, direction, tIn, tOut, sIn, sOut, swapped));
    EXPECT_EQ(swapped.TIn, piece.TIn);
    EXPECT_EQ(swapped.TOut, piece.TOut);
  }
}

// An oblique plane: the kept length from the plane's distance along the ray.
TEST(Clipping, ObliquePlane)
{
  // Keeps x + y >= 2 (normal (1, 1, 0) / sqrt 2 through (1, 1, 0)); the ray
  // runs along x at y = 0.5, so it enters at x = 1.5.
  const double base[3] = { 0, 0.5, 0 }, along[3] = { 1, 0, 0 };
  double tIn = 0.0, tOut = 4.0;
  ASSERT_TRUE(Clip({ Plane(1, 1, 0, 1, 1, 0) }, base, along, tIn, tOut));
  EXPECT_NEAR(tIn, 1.5, 1e-15);
  EXPECT_EQ(tOut, 4.0);
}

// Six planes of a box [1, 2]^3 and a diagonal ray: what is kept is the box.
TEST(Clipping, SixPlanesBox)
{
  std::vector<spt::HalfSpace> box = { Plane(1, 0, 0, 1, 0, 0), Plane(2, 0, 0, -1, 0, 0),
    Plane(0, 1, 0, 0, 1, 0), Plane(0, 2, 0, 0, -1, 0), Plane(0, 0, 1, 0, 0, 1),
    Plane(0, 0, 2, 0, 0, -1) };
  const double r = 1.0 / std::sqrt(3.0);
  const double base[3] = { 0, 0, 0 }, along[3] = { r, r, r };
  double tIn = -100.0, tOut = 100.0;
  ASSERT_TRUE(Clip(box, base, along, tIn, tOut));
  EXPECT_NEAR(tIn, std::sqrt(3.0), 1e-14);
  EXPECT_NEAR(tOut, 2.0 * std::sqrt(3.0), 1e-14);
  // A ray that misses the box keeps nothing.
  const double off[3] = { 0, 5, 0 };
  tIn = -100.0;
  tOut = 100.0;
  EXPECT_FALSE(Clip(box, off, along, tIn, tOut));
}

// Rays parallel to a plane keep all or nothing; a plane through a segment's
// end keeps a point, i.e. nothing; disjoint half-spaces keep nothing.
TEST(Clipping, ParallelTouchingAndEmpty)
{
  const double along[3] = { 1, 0, 0 };
  const spt::HalfSpace above = Plane(0, 1, 0, 0, 1, 0); // keeps y >= 1
  const double inside[3] = { 0, 2, 0 }, outside[3] = { 0, 0.5, 0 }, onIt[3] = { 0, 1, 0 };
  double tIn = 0.0, tOut = 1.0;
  EXPECT_TRUE(Clip({ above }, inside, along, tIn, tOut));
  EXPECT_EQ(tIn, 0.0);
  EXPECT_EQ(tOut, 1.0);
  EXPECT_TRUE(Clip({ above }, onIt, along, tIn, tOut)); // the plane itself is kept
  EXPECT_FALSE(Clip({ above }, outside, along, tIn, tOut));

  const double base[3] = { 0, 0, 0 };
  tIn = 0.0;
  tOut = 10.0;
  EXPECT_FALSE(Clip({ Plane(10, 0, 0, 1, 0, 0) }, base, along, tIn, tOut));
  tIn = 0.0;
  tOut = 10.0;
  EXPECT_FALSE(Clip({ Plane(6, 0, 0, 1, 0, 0), Plane(4, 0, 0, -1, 0, 0) }, base, along, tIn, tOut));
  spt::ClippedSegment piece;
  EXPECT_FALSE(spt::ClipScalarSegment(
    { Plane(20, 0, 0, 1, 0, 0) }, base, along, 0.0, 10.0, 0.0, 1.0, piece));
  // No planes: the segment as it was.
  ASSERT_TRUE(spt::ClipScalarSegment({}, base, along, 1.0, 2.0, 3.0, 4.0, piece));
  EXPECT_EQ(piece.TIn, 1.0);
  EXPECT_EQ(piece.SOut, 4.0);
}

// Moving the plane into other coordinates keeps every point's signed
// distance (rigid), or its side (scaled).
TEST(Clipping, Transforms)
{
  const spt::HalfSpace plane = Plane(1, 2, 3, 0.3, -0.5, 0.8);
  // A rigid map y = R x + b (rotation about z by 0.7), row-major, and its inverse.
  const double c = std::cos(0.7), s = std::sin(0.7);
  const double forward[16] = { c, -s, 0, 4, s, c, 0, -1, 0, 0, 1, 2.5, 0, 0, 0, 1 };
  const double inverse[16] = { c, s, 0, -(c * 4 + s * -1), -s, c, 0, -(-s * 4 + c * -1), 0, 0, 1,
    -2.5, 0, 0, 0, 1 };
  const spt::HalfSpace moved = spt::TransformHalfSpace(plane, inverse);
  for (const auto& x : { std::vector<double>{ 0, 0, 0 }, { 5, -3, 2 }, { 1, 2, 3 } })
  {
    double y[3];
    for (int r = 0; r < 3; ++r)
    {
      y[r] = forward[4 * r] * x[0] + forward[4 * r + 1] * x[1] + forward[4 * r + 2] * x[2] +
        forward[4 * r + 3];
    }
    const double before = plane.Normal[0] * x[0] + plane.Normal[1] * x[1] +
      plane.Normal[2] * x[2] + plane.Offset;
    const double after = moved.Normal[0] * y[0] + moved.Normal[1] * y[1] +
      moved.Normal[2] * y[2] + moved.Offset;
    EXPECT_NEAR(before, after, 1e-12);
  }
  const double shift[3] = { 10, -20, 30 };
  const spt::HalfSpace translated = spt::TranslateHalfSpace(plane, shift);
  const double x[3] = { 11, -18, 33 }, relative[3] = { 1, 2, 3 };
  EXPECT_NEAR(plane.Normal[0] * x[0] + plane.Normal[1] * x[1] + plane.Normal[2] * x[2] + plane.Offset,
    translated.Normal[0] * relative[0] + translated.Normal[1] * relative[1] +
      translated.Normal[2] * relative[2] + translated.Offset,
    1e-12);
}

// The shader's float arithmetic against double, at camera-like distances.
TEST(Clipping, FloatAgreesWithDouble)
{
  const std::vector<spt::HalfSpace> planes = { Plane(0.2, 0, -40, 1, 0.1, 0),
    Plane(0, 0, -45, 0, 0, 1) };
  const double base[3] = { 0.0, 0.0, 0.0 };
  const double direction[3] = { 0.05, 0.01, -1.0 / std::sqrt(1.0 + 0.0026) };
  double tIn = 30.0, tOut = 60.0;
  ASSERT_TRUE(Clip(planes, base, direction, tIn, tOut));
  const float baseF[3] = { 0.f, 0.f, 0.f };
  const float directionF[3] = { float(direction[0]), float(direction[1]), float(direction[2]) };
  float tInF = 30.f, tOutF = 60.f;
  ASSERT_TRUE(spt::ClipSegmentToHalfSpaces(planes.data(), 2, baseF, directionF, tInF, tOutF));
  EXPECT_NEAR(tInF, tIn, 1e-5 * 60.0);
  EXPECT_NEAR(tOutF, tOut, 1e-5 * 60.0);
}

// Bad planes are errors that name the plane; more than 6 is an error.
TEST(Clipping, BadPlanes)
{
  const double origin[3] = { 0, 0, 0 }, zero[3] = { 0, 0, 0 };
  const double nan[3] = { std::numeric_limits<double>::quiet_NaN(), 0, 1 };
  spt::HalfSpace plane;
  std::string error;
  EXPECT_FALSE(spt::MakeHalfSpace(origin, zero, plane, error));
  EXPECT_NE(error.find("non-zero"), std::string::npos) << error;
  EXPECT_FALSE(spt::MakeHalfSpace(origin, nan, plane, error));
  const double up[3] = { 0, 0, 1 };
  EXPECT_FALSE(spt::MakeHalfSpace(nan, up, plane, error));

  std::vector<spt::HalfSpace> planes;
  EXPECT_TRUE(spt::HalfSpacesFromPlanes(nullptr, planes, error));
  EXPECT_TRUE(planes.empty());
  vtkNew<vtkPlaneCollection> collection;
  for (int i = 0; i < 6; ++i)
  {
    vtkNew<vtkPlane> p;
    p->SetNormal(1, 0, i);
    collection->AddItem(p);
  }
  EXPECT_TRUE(spt::HalfSpacesFromPlanes(collection, planes, error)) << error;
  EXPECT_EQ(planes.size(), 6u);
  vtkNew<vtkPlane> seventh;
  collection->AddItem(seventh);
  EXPECT_FALSE(spt::HalfSpacesFromPlanes(collection, planes, error));
  EXPECT_NE(error.find("at most 6"), std::string::npos) << error;
  EXPECT_TRUE(planes.empty());
  collection->RemoveAllItems();
  vtkNew<vtkPlane> flat;
  flat->SetNormal(0, 0, 0);
  collection->AddItem(seventh);
  collection->AddItem(flat);
  EXPECT_FALSE(spt::HalfSpacesFromPlanes(collection, planes, error));
  EXPECT_NE(error.find("clipping plane 1"), std::string::npos) << error;
}

// ---- The scene format's "clip" and the OpenGL mapper's frame plan ---------
#include "sptFramePlan.h"
#include "sptSceneDescription.h"

namespace
{
std::string SceneWithClip(const std::string& clip)
{
  return R"({ "volumes": [ { "file": "a.vtu", "array": "x", "opacity": [[0, 0], [1, 0.5]] } ],
    "clip": )" +
    clip + " }";
}

std::string ClipError(const std::string& clip)
{
  spt::SceneDescription scene;
  std::string error;
  EXPECT_FALSE(spt::ParseSceneDescription(SceneWithClip(clip), scene, error)) << clip;
  return error;
}
}

TEST(Clipping, SceneFormat)
{
  spt::SceneDescription scene;
  std::string error;
  ASSERT_TRUE(spt::ParseSceneDescription(
    SceneWithClip(R"([{"origin": [3, 4, 2], "normal": [1, 0, 0]}, {"origin": [0, 0, 0], "normal": [0, 0.5, -2]}])"),
    scene, error))
    << error;
  ASSERT_EQ(scene.Clip.size(), 2u);
  EXPECT_EQ(scene.Clip[0].Origin[1], 4.0);
  EXPECT_EQ(scene.Clip[1].Normal[2], -2.0);
  ASSERT_TRUE(spt::ParseSceneDescription(SceneWithClip("[]"), scene, error)) << error;
  EXPECT_TRUE(scene.Clip.empty());

  EXPECT_NE(ClipError(R"([{"origin": [0, 0, 0], "normal": [1, 0, 0], "side": 1}])")
              .find("clip[0].side: unknown key"),
    std::string::npos);
  EXPECT_NE(ClipError(R"([{"origin": [0, 0, 0]}])").find("clip[0].normal: missing"), std::string::npos);
  EXPECT_NE(ClipError(R"([{"origin": [0, 0, 0], "normal": [0, 0, 0]}])").find("clip[0].normal"),
    std::string::npos);
  EXPECT_NE(ClipError(R"([{"origin": [0, 0], "normal": [1, 0, 0]}])").find("clip[0].origin"),
    std::string::npos);
  EXPECT_NE(ClipError(R"({"origin": [0, 0, 0], "normal": [1, 0, 0]})").find("clip"), std::string::npos);
  std::string seven = "[";
  for (int i = 0; i < 7; ++i)
  {
    seven += std::string(i ? ", " : "") + R"({"origin": [0, 0, 0], "normal": [1, 0, 0]})";
  }
  EXPECT_NE(ClipError(seven + "]").find("at most 6"), std::string::npos);
}

// No clipping code without planes; their number in the defines; the ensemble
// restarts when a plane moves; the raster limit clips nothing.
TEST(Clipping, FramePlanVariantAndKey)
{
  spt::FrameSettings settings;
  settings.RepetitionCount = 4;
  settings.MaximumRepetitionCount = 8;
  spt::FrameScene scene;
  spt::PlannedInput input;
  scene.Inputs.push_back(input);
  scene.DrawnCells = 10;
  scene.CellBatches = 1;
  const spt::FramePlan plain = spt::PlanFrame(settings, scene, spt::EnsembleKey());
  EXPECT_EQ(plain.Variant.ClipPlanes, 0);
  EXPECT_EQ(plain.Variant.Defines().find("SPT_CLIP"), std::string::npos);

  scene.Clip = { Plane(0, 0, 1, 0, 0, 1), Plane(0, 0, 0, 1, 0, 0) };
  const spt::FramePlan clipped = spt::PlanFrame(settings, scene, spt::EnsembleKey());
  EXPECT_EQ(clipped.Variant.ClipPlanes, 2);
  EXPECT_NE(clipped.Variant.Defines().find("#define SPT_CLIP_PLANES 2\n"), std::string::npos);
  EXPECT_FALSE(clipped.Key == plain.Key);

  spt::FrameSettings refining = settings;
  refining.ProgressiveRefinement = true;
  refining.AccumulatedRepetitionCount = 4;
  EXPECT_TRUE(spt::PlanFrame(refining, scene, clipped.Key).Keep);
  scene.Clip[1] = Plane(0.001, 0, 0, 1, 0, 0);
  EXPECT_FALSE(spt::PlanFrame(refining, scene, clipped.Key).Keep) << "a moved plane restarts";

  settings.RasterLimit = true;
  EXPECT_EQ(spt::PlanFrame(settings, scene, spt::EnsembleKey()).Variant.Defines().find("SPT_CLIP"),
    std::string::npos);
}
