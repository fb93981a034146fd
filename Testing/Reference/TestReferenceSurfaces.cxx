// Translucent surfaces in the reference renderer against closed
// forms: a plane in the middle of a homogeneous slab, two crossed planes, a
// closed surface around a volume (two crossings per ray), colours through an
// actor's lookup table, and the merging of one surface's crossings.
// Tolerance 1e-6 per channel: the renderer's own (its default Tolerance).
#include "sptReferenceTestGrids.h"
#include "sptSurfaceCrossings.h"
#include "vtkStochasticReferenceRenderer.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCubeSource.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace
{
using spt::test::UnitBox;
const double Tolerance = 1e-6;
const int Size = 40; // pixel centres at -0.475 + 0.05 i over [-0.5, 1.5]

/// Opacity a per unit distance u, constant colour.
vtkSmartPointer<vtkVolumeProperty> Medium(double a, double u, const std::array<double, 3>& c)
{
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, a);
  opacity->AddPoint(1.0, a);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, c[0], c[1], c[2]);
  color->AddRGBPoint(1.0, c[0], c[1], c[2]);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetScalarOpacityUnitDistance(u);
  return property;
}

/// A parallel camera looking down -z at the unit square, covering [-0.5, 1.5]^2.
vtkSmartPointer<vtkCamera> TopCamera()
{
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetPosition(0.5, 0.5, 10.0);
  camera->SetFocalPoint(0.5, 0.5, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(1.0);
  camera->SetClippingRange(1.0, 20.0);
  return camera;
}

/// The plane z = z0 + slope (x - 0.5) over [-1, 2]^2, as two triangles.
vtkSmartPointer<vtkPolyData> Plane(double z0, double slope = 0.0)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-1.0, -1.0, z0 - 1.5 * slope);
  plane->SetPoint1(2.0, -1.0, z0 + 1.5 * slope);
  plane->SetPoint2(-1.0, 2.0, z0 - 1.5 * slope);
  plane->Update();
  return plane->GetOutput();
}

double PixelCentre(int i)
{
  return -0.5 + 2.0 * (i + 0.5) / Size;
}

/// One layer along a ray, front to back: opacity and colour.
struct Layer
{
  double Alpha;
  std::array<double, 3> Color;
};

/// The closed form: C = sum_k T_k alpha_k c_k, T_{k+1} = T_k (1 - alpha_k).
std::array<double, 4> Composite(const std::vector<Layer>& layers)
{
  std::array<double, 4> result = { 0.0, 0.0, 0.0, 0.0 };
  double transmittance = 1.0;
  for (const Layer& layer : layers)
  {
    for (int c = 0; c < 3; ++c)
    {
      result[c] += transmittance * layer.Alpha * layer.Color[c];
    }
    transmittance *= 1.0 - layer.Alpha;
  }
  result[3] = 1.0 - transmittance;
  return result;
}

/// A homogeneous slab of thickness length, as a layer.
Layer Medium(double a, double u, double length, const std::array<double, 3>& c)
{
  return { 1.0 - std::pow(1.0 - a, length / u), c };
}

const float* Render(vtkStochasticReferenceRenderer* renderer)
{
  renderer->SetCamera(TopCamera());
  renderer->SetSize(Size, Size);
  renderer->Update();
  auto* rgba = vtkFloatArray::SafeDownCast(renderer->GetOutput()->GetPointData()->GetArray("RGBA"));
  EXPECT_NE(rgba, nullptr);
  return rgba ? rgba->GetPointer(0) : nullptr;
}

void ExpectPixel(const float* pixels, int i, int j, const std::array<double, 4>& expected)
{
  const float* p = pixels + 4 * (Size * j + i);
  for (int c = 0; c < 4; ++c)
  {
    EXPECT_NEAR(p[c], expected[c], Tolerance) << "pixel " << i << "," << j << " channel " << c;
  }
}

/// Pixels whose ray passes through the unit square's interior, 0.02 from its edges.
template <typename Check>
int ForEachInsidePixel(Check check)
{
  int count = 0;
  for (int j = 0; j < Size; ++j)
  {
    for (int i = 0; i < Size; ++i)
    {
      const double x = PixelCentre(i), y = PixelCentre(j);
      if (x > 0.02 && x < 0.98 && y > 0.02 && y < 0.98)
      {
        check(i, j, x);
        ++count;
      }
    }
  }
  return count;
}

const std::array<double, 3> Red = { 1.0, 0.1, 0.0 }, Blue = { 0.0, 0.3, 1.0 },
                            Green = { 0.1, 0.9, 0.2 };
}

TEST(ReferenceSurfaces, TranslucentPlaneInTheMiddleOfAHomogeneousSlab)
{
  // Half the slab, the plane, the other half: three layers in order. Opacity
  // 0 must leave the slab alone, opacity 1 must end the ray at the plane.
  const double a = 0.45, u = 0.5, depth = 1.0;
  for (double b : { 0.0, 0.4, 1.0 })
  {
    vtkNew<vtkStochasticReferenceRenderer> renderer;
    renderer->AddVolume(UnitBox(depth, 0.5), "s", vtkStochasticReferenceRenderer::PointData, -1,
      Medium(a, u, Red), nullptr);
    renderer->AddSurface(Plane(0.5 * depth), Blue[0], Blue[1], Blue[2], b, nullptr);
    const float* pixels = Render(renderer);
    ASSERT_NE(pixels, nullptr);
    const Layer half = Medium(a, u, 0.5 * depth, Red);
    auto expected = Composite({ half, { b, Blue }, half });
    if (b == 1.0)
    {
      expected[3] = half.Alpha; // alpha stops at an opaque surface, as it always did
    }
    EXPECT_EQ(ForEachInsidePixel([&](int i, int j, double) { ExpectPixel(pixels, i, j, expected); }),
      400);
    // Outside the slab the plane alone (alpha b, or the opaque surface's
    // colour with alpha 0 for b = 1, as opaque surfaces always had).
    const float* corner = pixels;
    EXPECT_NEAR(corner[2], b * Blue[2], Tolerance);
    EXPECT_NEAR(corner[3], b < 1.0 ? b : 0.0, Tolerance);
  }
}

TEST(ReferenceSurfaces, TwoCrossedTranslucentPlanes)
{
  // z = 0.5 +- 0.3 (x - 0.5) inside the slab: for x > 0.5 the first plane is
  // in front, for x < 0.5 the second; the order must follow along every ray.
  const double a = 0.3, u = 0.6, slope = 0.3;
  const double b1 = 0.35, b2 = 0.6;
  vtkNew<vtkStochasticReferenceRenderer> renderer;
  renderer->AddVolume(UnitBox(1.0, 0.5), "s", vtkStochasticReferenceRenderer::PointData, -1,
    Medium(a, u, Red), nullptr);
  renderer->AddSurface(Plane(0.5, slope), Blue[0], Blue[1], Blue[2], b1, nullptr);
  renderer->AddSurface(Plane(0.5, -slope), Green[0], Green[1], Green[2], b2, nullptr);
  const float* pixels = Render(renderer);
  ASSERT_NE(pixels, nullptr);
  int sides[2] = { 0, 0 };
  ForEachInsidePixel([&](int i, int j, double x) {
    const double z1 = 0.5 + slope * (x - 0.5), z2 = 0.5 - slope * (x - 0.5);
    const Layer first = { b1, Blue }, second = { b2, Green };
    const bool firstInFront = z1 > z2; // the camera looks down from z = 10
    const double zFront = std::max(z1, z2), zBack = std::min(z1, z2);
    const auto expected = Composite({ Medium(a, u, 1.0 - zFront, Red), firstInFront ? first : second,
      Medium(a, u, zFront - zBack, Red), firstInFront ? second : first, Medium(a, u, zBack, Red) });
    ExpectPixel(pixels, i, j, expected);
    ++sides[firstInFront ? 0 : 1];
  });
  EXPECT_EQ(sides[0], 200); // both orders are tested
  EXPECT_EQ(sides[1], 200);
}

TEST(ReferenceSurfaces, ClosedTranslucentSurfaceAroundAVolume)
{
  // A cube's six faces (two triangles each) around the slab: every ray
  // crosses the top, the medium, the bottom. Rays through the faces'
  // diagonals (pixels i = j and i + j = 39) cross each face once, not twice.
  const double a = 0.5, u = 0.8, b = 0.3;
  vtkNew<vtkCubeSource> cube;
  cube->SetCenter(0.5, 0.5, 0.5);
  cube->SetXLength(1.5);
  cube->SetYLength(1.5);
  cube->SetZLength(1.5);
  cube->Update();
  vtkNew<vtkStochasticReferenceRenderer> renderer;
  renderer->AddVolume(UnitBox(1.0, 0.5), "s", vtkStochasticReferenceRenderer::PointData, -1,
    Medium(a, u, Red), nullptr);
  renderer->AddSurface(cube->GetOutput(), Green[0], Green[1], Green[2], b, nullptr);
  const float* pixels = Render(renderer);
  ASSERT_NE(pixels, nullptr);
  const Layer wall = { b, Green };
  const auto expected = Composite({ wall, Medium(a, u, 1.0, Red), wall });
  int diagonal = 0;
  ForEachInsidePixel([&](int i, int j, double) {
    ExpectPixel(pixels, i, j, expected);
    diagonal += (i == j || i + j == Size - 1) ? 1 : 0;
  });
  EXPECT_EQ(diagonal, 40);
  // Between the cube's wall and the slab (|x - 0.5| in (0.5, 0.75)): the wall twice.
  ExpectPixel(pixels, 5, 20, Composite({ wall, wall })); // x = -0.225
}

TEST(ReferenceSurfaces, ActorColoursThroughItsLookupTableTimesItsOpacity)
{
  // Point scalars 0 at x = -1 and 1 at x = 2 through a red-to-blue colour
  // function: the colour is interpolated across the plane, the alpha is the
  // property's opacity, as vtkMapper colours it.
  vtkSmartPointer<vtkPolyData> plane = Plane(0.5);
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("t");
  for (vtkIdType p = 0; p < plane->GetNumberOfPoints(); ++p)
  {
    scalars->InsertNextValue((plane->GetPoint(p)[0] + 1.0) / 3.0);
  }
  plane->GetPointData()->SetScalars(scalars);
  vtkNew<vtkColorTransferFunction> lookup;
  lookup->AddRGBPoint(0.0, 1.0, 0.0, 0.0);
  lookup->AddRGBPoint(1.0, 0.0, 0.0, 1.0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(plane);
  mapper->SetLookupTable(lookup);
  mapper->SetScalarRange(0.0, 1.0);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetOpacity(0.4);
  vtkNew<vtkStochasticReferenceRenderer> renderer;
  renderer->AddSurface(actor);
  ASSERT_EQ(renderer->GetNumberOfSurfaces(), 1);
  const float* pixels = Render(renderer);
  ASSERT_NE(pixels, nullptr);
  for (int i : { 0, 13, 27, 39 })
  {
    const double t = (PixelCentre(i) + 1.0) / 3.0;
    ExpectPixel(pixels, i, 20, { 0.4 * (1.0 - t), 0.0, 0.4 * t, 0.4 });
  }
}

TEST(ReferenceSurfaces, OpacityOutsideTheUnitIntervalIsRefused)
{
  vtkNew<vtkStochasticReferenceRenderer> renderer;
  vtkSmartPointer<vtkPolyData> plane = Plane(0.5);
  renderer->AddSurface(plane, 1.0, 1.0, 1.0, 1.5, nullptr); // vtkErrorMacro
  renderer->AddSurface(plane, 1.0, 1.0, 1.0, -0.1, nullptr);
  EXPECT_EQ(renderer->GetNumberOfSurfaces(), 0);
  renderer->AddSurface(plane, 1.0, 1.0, 1.0, 0.0, nullptr);
  EXPECT_EQ(renderer->GetNumberOfSurfaces(), 1);
}

TEST(ReferenceSurfaces, CrossingsOfOneSurfaceMergeDistinctSurfacesDoNot)
{
  std::vector<spt::SurfaceCrossing> crossings = { { 2.0, 0.5, { 1, 0, 0 }, 0 },
    { 1.0, 0.5, { 0, 1, 0 }, 1 }, { 1.0 + 1e-12, 0.5, { 0, 1, 0 }, 1 }, { 1.0, 0.5, { 0, 0, 1 }, 2 } };
  spt::MergeSurfaceCrossings(crossings, 1e-9);
  ASSERT_EQ(crossings.size(), 3u);
  EXPECT_EQ(crossings[0].T, 1.0);
  EXPECT_EQ(crossings[2].T, 2.0);
  // Composited in order over no volume: 0.5 g + 0.25 b + 0.125 r.
  const spt::RayIntegral ray = spt::IntegrateRayWithSurfaces({}, crossings, {}, 0.0, 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(ray.Color[0], 0.125);
  EXPECT_DOUBLE_EQ(ray.Color[1] + ray.Color[2], 0.75);
  EXPECT_DOUBLE_EQ(ray.Transmittance, 0.125);
  // A crossing at or past tEnd (an opaque surface there) is not composited.
  const spt::RayIntegral cut = spt::IntegrateRayWithSurfaces({}, crossings, {}, 0.0, 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(cut.Transmittance, 0.25);
}

// The ray/triangle hit the reference composites surfaces with, against closed
// forms: the distance and barycentric coordinates of an interior hit, both
// faces, a miss just outside an edge, a ray parallel to the plane, and a hit
// behind the origin (negative t: the caller drops it).
TEST(ReferenceSurfaces, RayTriangleHitsAtTheirClosedForms)
{
  const spt::TriangleVertices triangle = { { { 0.0, 0.0, 2.0 }, { 1.0, 0.0, 2.0 },
    { 0.0, 1.0, 2.0 } } };
  double u = -1.0, v = -1.0;
  EXPECT_NEAR(spt::IntersectTriangle(triangle, { 0.25, 0.5, 0.0 }, { 0.0, 0.0, 1.0 }, &u, &v),
    2.0, 1e-15);
  EXPECT_NEAR(u, 0.25, 1e-15);
  EXPECT_NEAR(v, 0.5, 1e-15);
  // The back face too (two-sided), and a direction of length 2 halves t.
  EXPECT_NEAR(spt::IntersectTriangle(triangle, { 0.25, 0.25, 4.0 }, { 0.0, 0.0, -2.0 }), 1.0,
    1e-15);
  // Just outside the hypotenuse u + v = 1.
  EXPECT_LT(spt::IntersectTriangle(triangle, { 0.5 + 1e-9, 0.5, 0.0 }, { 0.0, 0.0, 1.0 }), 0.0);
  // Parallel to the triangle's plane.
  EXPECT_LT(spt::IntersectTriangle(triangle, { 0.25, 0.25, 0.0 }, { 1.0, 0.0, 0.0 }), 0.0);
  // Behind the origin: t < 0.
  EXPECT_NEAR(spt::IntersectTriangle(triangle, { 0.25, 0.25, 3.5 }, { 0.0, 0.0, 1.0 }), -1.5,
    1e-15);
}
