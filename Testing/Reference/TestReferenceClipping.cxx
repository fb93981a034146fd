// Clipping planes in the reference and in the exact scene (no GL): one and
// two planes cutting a homogeneous slab give alpha = 1 - (1 - a)^(L / u) with
// L the kept length, in closed form; a ray through the exact scene gives the
// same; a bad plane is an error (the render fails), not a crash.
#include "sptReferenceTestGrids.h"
#include "sptExactScene.h"
#include "vtkStochasticReferenceRenderer.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace
{
using spt::test::UnitBox;
const double A = 0.35, U = 0.4; // opacity per unit distance U

vtkSmartPointer<vtkVolumeProperty> Property()
{
  vtkNew<vtkPiecewiseFunction> a;
  a->AddPoint(0.0, A);
  a->AddPoint(1.0, A);
  vtkNew<vtkColorTransferFunction> c;
  c->AddRGBPoint(0.0, 0.2, 0.6, 1.0);
  c->AddRGBPoint(1.0, 0.2, 0.6, 1.0);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetScalarOpacity(a);
  property->SetColor(c);
  property->SetScalarOpacityUnitDistance(U);
  return property;
}

vtkSmartPointer<vtkPlaneCollection> Planes(std::initializer_list<std::array<double, 6>> specs)
{
  auto planes = vtkSmartPointer<vtkPlaneCollection>::New();
  for (const auto& spec : specs)
  {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(spec[0], spec[1], spec[2]);
    plane->SetNormal(spec[3], spec[4], spec[5]);
    planes->AddItem(plane);
  }
  return planes;
}

double Alpha(double length)
{
  return 1.0 - std::pow(1.0 - A, length / U);
}

/// The reference from above (parallel, [-0.5, 1.5]^2 in 40 x 40): alpha at
/// every pixel inside the slab against expected(x, y).
template <typename Expected>
void CheckReference(vtkPlaneCollection* planes, double depth, Expected expected)
{
  vtkNew<vtkStochasticReferenceRenderer> renderer;
  const int index = renderer->AddVolume(
    UnitBox(depth, 0.5), "s", vtkStochasticReferenceRenderer::PointData, -1, Property(), nullptr);
  renderer->SetVolumeClippingPlanes(index, planes);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.5, 0.5, 10.0);
  camera->SetFocalPoint(0.5, 0.5, 0.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(1.0);
  camera->SetClippingRange(1.0, 20.0);
  renderer->SetCamera(camera);
  renderer->SetSize(40, 40);
  renderer->Update();
  auto* rgba = vtkFloatArray::SafeDownCast(renderer->GetOutput()->GetPointData()->GetArray("RGBA"));
  ASSERT_NE(rgba, nullptr);
  int inside = 0;
  for (int j = 0; j < 40; ++j)
  {
    for (int i = 0; i < 40; ++i)
    {
      const double x = -0.5 + 2.0 * (i + 0.5) / 40.0, y = -0.5 + 2.0 * (j + 0.5) / 40.0;
      if (x > 0.02 && x < 0.98 && y > 0.02 && y < 0.98)
      {
        ++inside;
        const float* p = rgba->GetPointer(4 * (40 * j + i));
        const double alpha = expected(x, y);
        EXPECT_NEAR(p[3], alpha, 1e-6) << i << "," << j;
        EXPECT_NEAR(p[2], 1.0 * alpha, 1e-6) << i << "," << j;
      }
    }
  }
  EXPECT_EQ(inside, 400);
}
}

TEST(ReferenceClipping, OneAndTwoPlanesCuttingASlab)
{
  // Keep z <= 0.5 of a slab 0.75 deep: L = 0.5.
  CheckReference(Planes({ { 0, 0, 0.5, 0, 0, -1 } }), 0.75, [](double, double) { return Alpha(0.5); });
  // Keep 0.1 <= z <= 0.5 (the normal's length does not matter): L = 0.4.
  CheckReference(Planes({ { 0, 0, 0.5, 0, 0, -3 }, { 0, 0, 0.1, 0, 0, 1 } }), 0.75,
    [](double, double) { return Alpha(0.4); });
  // An oblique plane z <= 0.2 + 0.4 x: L = 0.2 + 0.4 x.
  CheckReference(Planes({ { 0, 0, 0.2, 0.4, 0, -1 } }), 0.75,
    [](double x, double) { return Alpha(0.2 + 0.4 * x); });
  // A plane along the rays, keeping x >= 0.5: all or nothing.
  CheckReference(Planes({ { 0.5, 0, 0, 1, 0, 0 } }), 0.75,
    [](double x, double) { return x >= 0.5 ? Alpha(0.75) : 0.0; });
}

TEST(ReferenceClipping, ExactSceneRays)
{
  spt::ExactScene scene;
  spt::ExactVolumeSource source;
  vtkSmartPointer<vtkUnstructuredGrid> slab = UnitBox(0.75, 0.5);
  vtkSmartPointer<vtkVolumeProperty> property = Property();
  source.Data = slab;
  source.Selection.ArrayName = "s";
  source.Property = property;
  std::string error, warning;
  ASSERT_TRUE(scene.Prepare(0, source, error, warning)) << error;
  scene.TakeChanged();
  std::vector<spt::HalfSpace> planes(2);
  const double top[3] = { 0, 0, 0.5 }, down[3] = { 0, 0, -1 }, bottom[3] = { 0, 0, 0.1 },
               up[3] = { 0, 0, 1 };
  ASSERT_TRUE(spt::MakeHalfSpace(top, down, planes[0], error));
  ASSERT_TRUE(spt::MakeHalfSpace(bottom, up, planes[1], error));
  scene.SetClipping(planes);
  EXPECT_TRUE(scene.TakeChanged()) << "new planes change the scene";
  scene.SetClipping(planes);
  EXPECT_FALSE(scene.TakeChanged()) << "the same planes do not";
  spt::ExactScene::Workspace workspace;
  const spt::ExactRay down1 = { { 0.3, 0.6, 5.0 }, { 0.0, 0.0, -1.0 }, 10.0 };
  const spt::ExactRayResult result = scene.Integrate(down1, workspace);
  EXPECT_NEAR(1.0 - result.Integral.Transmittance, Alpha(0.4), 1e-9);
  EXPECT_NEAR(result.Integral.Color[2], Alpha(0.4), 1e-6);
  EXPECT_NEAR(result.TFirst, 4.5, 1e-12) << "the medium starts at the plane";
  // A slanted ray (45 degrees in x z) keeps 0.4 sqrt 2.
  const double r = 1.0 / std::sqrt(2.0);
  const spt::ExactRay slanted = { { 0.0, 0.5, 0.6 }, { r, 0.0, -r }, 10.0 };
  EXPECT_NEAR(1.0 - scene.Integrate(slanted, workspace).Integral.Transmittance,
    Alpha(0.4 * std::sqrt(2.0)), 1e-9);
  // Planes that keep nothing of the ray.
  std::vector<spt::HalfSpace> none(1);
  const double high[3] = { 0, 0, 2 };
  ASSERT_TRUE(spt::MakeHalfSpace(high, up, none[0], error));
  scene.SetClipping(none);
  EXPECT_EQ(scene.Integrate(down1, workspace).Integral.Transmittance, 1.0);
}

TEST(ReferenceClipping, BadPlaneIsAnError)
{
  vtkNew<vtkStochasticReferenceRenderer> renderer;
  const int index = renderer->AddVolume(
    UnitBox(0.75, 0.5), "s", vtkStochasticReferenceRenderer::PointData, -1, Property(), nullptr);
  renderer->SetVolumeClippingPlanes(index, Planes({ { 0, 0, 0, 0, 0, 0 } }));
  vtkNew<vtkCamera> camera;
  renderer->SetCamera(camera);
  renderer->SetSize(8, 8);
  std::string message;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&message);
  observer->SetCallback([](vtkObject*, unsigned long, void* client, void* data) {
    *static_cast<std::string*>(client) += static_cast<const char*>(data);
  });
  renderer->AddObserver(vtkCommand::ErrorEvent, observer);
  renderer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  renderer->Update();
  EXPECT_NE(message.find("clipping plane 0"), std::string::npos) << message;
  EXPECT_EQ(renderer->GetOutput()->GetPointData()->GetArray("RGBA"), nullptr);
}
