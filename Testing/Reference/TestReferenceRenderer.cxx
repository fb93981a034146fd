// vtkStochasticReferenceRenderer against closed forms (slab, camera inside,
// opaque surface) and exact equivalences (transform, split mesh, coincident
// volumes, tolerance). Tolerances are stated per test.
#include "sptReferenceTestGrids.h"
#include "vtkStochasticReferenceRenderer.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkExtractCells.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtksys/SystemTools.hxx"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
using spt::test::UnitBox;

vtkSmartPointer<vtkVolumeProperty> Property(
  double opacity, double unit, double r, double g, double b, double s0 = 0.0, double s1 = 1.0)
{
  vtkNew<vtkPiecewiseFunction> a;
  a->AddPoint(s0, opacity);
  a->AddPoint(s1, opacity);
  vtkNew<vtkColorTransferFunction> c;
  c->AddRGBPoint(s0, r, g, b);
  c->AddRGBPoint(s1, r, g, b);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetScalarOpacity(a);
  property->SetColor(c);
  property->SetScalarOpacityUnitDistance(unit);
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

float* Pixels(vtkStochasticReferenceRenderer* renderer)
{
  renderer->Update();
  auto* rgba = vtkFloatArray::SafeDownCast(renderer->GetOutput()->GetPointData()->GetArray("RGBA"));
  EXPECT_NE(rgba, nullptr);
  return rgba ? rgba->GetPointer(0) : nullptr;
}

vtkSmartPointer<vtkUnstructuredGrid> ReadDataset(const char* name)
{
  const std::string path = std::string(SPT_TEST_DATA_DIR) + "/" + name;
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    ADD_FAILURE() << "dataset not found: " << path << " (configure with -DSPT_DATA_DIR=...)";
    return nullptr;
  }
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

/// spx as the tests render it: a reset camera, 96 x 96.
struct SpxScene
{
  vtkSmartPointer<vtkUnstructuredGrid> Grid = ReadDataset("spx.vtu");
  vtkSmartPointer<vtkVolumeProperty> Color = Property(0.0, 1.0, 1.0, 1.0, 1.0);
  vtkSmartPointer<vtkCamera> Camera = vtkSmartPointer<vtkCamera>::New();

  SpxScene()
  {
    if (!this->Grid)
    {
      return;
    }
    vtkNew<vtkPiecewiseFunction> a;
    a->AddPoint(0.2, 0.0);
    a->AddPoint(1.0, 0.8);
    vtkNew<vtkColorTransferFunction> c;
    c->AddRGBPoint(0.2, 0.1, 0.2, 1.0);
    c->AddRGBPoint(1.0, 1.0, 0.1, 0.1);
    this->Color->SetScalarOpacity(a);
    this->Color->SetColor(c);
    this->Color->SetScalarOpacityUnitDistance(0.13);
    this->Camera->SetPosition(20.0, -15.0, 10.0);
    this->Camera->SetFocalPoint(7.0, 3.5, -4.0);
    this->Camera->SetViewUp(0.0, 0.0, 1.0);
    this->Camera->SetClippingRange(5.0, 60.0);
  }

  vtkSmartPointer<vtkStochasticReferenceRenderer> Renderer()
  {
    auto renderer = vtkSmartPointer<vtkStochasticReferenceRenderer>::New();
    renderer->SetCamera(this->Camera);
    renderer->SetSize(96, 96);
    return renderer;
  }
};

double MaxDifference(const float* a, const float* b, int pixels)
{
  double largest = 0.0;
  for (int i = 0; i < 4 * pixels; ++i)
  {
    largest = std::max(largest, std::abs(double(a[i]) - double(b[i])));
  }
  return largest;
}
}

TEST(ReferenceRenderer, HomogeneousSlabThroughTetrahedralizedHexahedron)
{
  // Every ray through the box's top crosses depth L: alpha = 1 - (1-a)^(L/u),
  // RGB = c alpha (black background). Rays near the box's edges are skipped.
  const double a = 0.35, u = 0.4, depth = 0.75;
  vtkNew<vtkStochasticReferenceRenderer> renderer;
  renderer->AddVolume(UnitBox(depth, 0.5), "s", vtkStochasticReferenceRenderer::PointData, -1,
    Property(a, u, 0.2, 0.6, 1.0), nullptr);
  renderer->SetCamera(TopCamera());
  renderer->SetSize(40, 40);
  const float* pixels = Pixels(renderer);
  ASSERT_NE(pixels, nullptr);
  const double alpha = 1.0 - std::pow(1.0 - a, depth / u);
  int inside = 0;
  for (int j = 0; j < 40; ++j)
  {
    for (int i = 0; i < 40; ++i)
    {
      const double x = -0.5 + 2.0 * (i + 0.5) / 40.0, y = -0.5 + 2.0 * (j + 0.5) / 40.0;
      const float* p = pixels + 4 * (40 * j + i);
      if (x > 0.02 && x < 0.98 && y > 0.02 && y < 0.98)
      {
        ++inside;
        EXPECT_NEAR(p[3], alpha, 1e-6) << i << "," << j;
        EXPECT_NEAR(p[0], 0.2 * alpha, 1e-6);
        EXPECT_NEAR(p[2], 1.0 * alpha, 1e-6);
      }
      else if (x < -0.02 || x > 1.02 || y < -0.02 || y > 1.02)
      {
        EXPECT_EQ(p[3], 0.0f);
      }
    }
  }
  EXPECT_EQ(inside, 20 * 20); // pixel centres at -0.475 + 0.05 i: i = 10..29
}

TEST(ReferenceRenderer, CameraInsideStartsAtTheNearPlane)
{
  // Camera inside a deep box looking down its axis: the centre ray crosses
  // from the near plane (4.9 above the bottom) to the bottom.
  const double a = 0.2, u = 1.0;
  vtkNew<vtkStochasticReferenceRenderer> renderer;
  renderer->AddVolume(UnitBox(10.0, 0.5), "s", vtkStochasticReferenceRenderer::PointData, -1,
    Property(a, u, 1.0, 1.0, 1.0), nullptr);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.5, 0.5, 5.0);
  camera->SetFocalPoint(0.5, 0.5, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(30.0);
  camera->SetClippingRange(0.1, 100.0);
  renderer->SetCamera(camera);
  renderer->SetSize(31, 31); // odd: the centre pixel's ray is the axis
  const float* pixels = Pixels(renderer);
  ASSERT_NE(pixels, nullptr);
  const float* centre = pixels + 4 * (31 * 15 + 15);
  EXPECT_NEAR(centre[3], 1.0 - std::pow(1.0 - a, 4.9 / u), 1e-6);
}

TEST(ReferenceRenderer, OpaqueSurfaceEndsTheRayAndShowsThroughTheMedium)
{
  // A plane at z = depth/2 facing the camera: half the slab lies in front.
  const double a = 0.5, u = 0.5, depth = 1.0;
  vtkNew<vtkStochasticReferenceRenderer> renderer;
  renderer->AddVolume(UnitBox(depth, 0.5), "s", vtkStochasticReferenceRenderer::PointData, -1,
    Property(a, u, 1.0, 0.0, 0.0), nullptr);
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-1.0, -1.0, 0.5 * depth);
  plane->SetPoint1(2.0, -1.0, 0.5 * depth);
  plane->SetPoint2(-1.0, 2.0, 0.5 * depth);
  plane->Update();
  renderer->AddSurface(plane->GetOutput(), 0.0, 0.0, 1.0);
  renderer->SetCamera(TopCamera());
  renderer->SetSize(20, 20);
  const float* pixels = Pixels(renderer);
  ASSERT_NE(pixels, nullptr);
  const double alpha = 1.0 - std::pow(1.0 - a, 0.5 * depth / u);
  const float* p = pixels + 4 * (20 * 10 + 10); // centre of the box
  EXPECT_NEAR(p[3], alpha, 1e-6);
  EXPECT_NEAR(p[0], alpha, 1e-6);
  EXPECT_NEAR(p[2], 1.0 - alpha, 1e-6);
  const float* corner = pixels; // outside the box: the surface alone
  EXPECT_NEAR(corner[2], 1.0, 1e-7);
  EXPECT_EQ(corner[3], 0.0f);
}

TEST(ReferenceRenderer, VolumeMatrixEqualsTransformedMesh)
{
  SpxScene scene;
  ASSERT_TRUE(scene.Grid);
  vtkNew<vtkTransform> transform;
  transform->Translate(1.5, -2.0, 0.5);
  transform->RotateWXYZ(25.0, 0.3, 1.0, 0.2);
  transform->Scale(1.1, 0.9, 1.2);
  vtkNew<vtkTransformFilter> moved;
  moved->SetTransform(transform);
  moved->SetInputData(scene.Grid);
  moved->Update();

  auto byMatrix = scene.Renderer();
  byMatrix->AddVolume(scene.Grid, "density", 0, -1, scene.Color, transform->GetMatrix());
  auto byMesh = scene.Renderer();
  byMesh->AddVolume(moved->GetOutput(), "density", 0, -1, scene.Color, nullptr);
  const float* a = Pixels(byMatrix);
  const float* b = Pixels(byMesh);
  ASSERT_TRUE(a && b);
  // Both are within 1e-6 of the truth; float point coordinates of the
  // filtered mesh add ~1e-7 relative.
  EXPECT_LT(MaxDifference(a, b, 96 * 96), 2e-5);
}

TEST(ReferenceRenderer, MeshSplitInTwoEqualsTheWhole)
{
  SpxScene scene;
  ASSERT_TRUE(scene.Grid);
  vtkNew<vtkIdList> even, odd;
  for (vtkIdType c = 0; c < scene.Grid->GetNumberOfCells(); ++c)
  {
    (c % 2 ? odd : even)->InsertNextId(c);
  }
  auto whole = scene.Renderer();
  whole->AddVolume(scene.Grid, "density", 0, -1, scene.Color, nullptr);
  auto split = scene.Renderer();
  for (vtkIdList* part : { even.GetPointer(), odd.GetPointer() })
  {
    vtkNew<vtkExtractCells> extract;
    extract->SetInputData(scene.Grid);
    extract->SetCellList(part);
    extract->Update();
    auto piece = vtkSmartPointer<vtkUnstructuredGrid>::New();
    piece->ShallowCopy(extract->GetOutput());
    split->AddVolume(piece, "density", 0, -1, scene.Color, nullptr);
  }
  const float* a = Pixels(whole);
  const float* b = Pixels(split);
  ASSERT_TRUE(a && b);
  EXPECT_LT(MaxDifference(a, b, 96 * 96), 2e-6);
}

TEST(ReferenceRenderer, CoincidentVolumesEqualOneWithTwiceTheExtinction)
{
  // Red and green copies of spx with the same opacity equal one copy at half
  // the unit distance in their mean colour (equal extinctions mix evenly).
  SpxScene scene;
  ASSERT_TRUE(scene.Grid);
  auto make = [](double r, double g, double unit) {
    vtkNew<vtkPiecewiseFunction> a;
    a->AddPoint(0.2, 0.0);
    a->AddPoint(1.0, 0.6);
    vtkNew<vtkColorTransferFunction> c;
    c->AddRGBPoint(0.2, r, g, 0.0);
    auto property = vtkSmartPointer<vtkVolumeProperty>::New();
    property->SetScalarOpacity(a);
    property->SetColor(c);
    property->SetScalarOpacityUnitDistance(unit);
    return property;
  };
  auto pair = scene.Renderer();
  pair->AddVolume(scene.Grid, "density", 0, -1, make(1.0, 0.0, 0.2), nullptr);
  pair->AddVolume(scene.Grid, "density", 0, -1, make(0.0, 1.0, 0.2), nullptr);
  auto single = scene.Renderer();
  single->AddVolume(scene.Grid, "density", 0, -1, make(0.5, 0.5, 0.1), nullptr);
  const float* a = Pixels(pair);
  const float* b = Pixels(single);
  ASSERT_TRUE(a && b);
  EXPECT_LT(MaxDifference(a, b, 96 * 96), 2e-6);
}

TEST(ReferenceRenderer, MeetsItsStatedTolerance)
{
  // Against a 1e-10 rendering, the default 1e-6 holds on every pixel.
  SpxScene scene;
  ASSERT_TRUE(scene.Grid);
  auto loose = scene.Renderer();
  loose->AddVolume(scene.Grid, "density", 0, -1, scene.Color, nullptr);
  auto tight = scene.Renderer();
  tight->AddVolume(scene.Grid, "density", 0, -1, scene.Color, nullptr);
  tight->SetTolerance(1e-10);
  const float* a = Pixels(loose);
  const float* b = Pixels(tight);
  ASSERT_TRUE(a && b);
  EXPECT_LT(MaxDifference(a, b, 96 * 96), 1e-6);
}

TEST(ReferenceRenderer, BadInputIsAnErrorNotACrash)
{
  SpxScene scene;
  ASSERT_TRUE(scene.Grid);
  auto missing = scene.Renderer();
  missing->AddVolume(scene.Grid, "no-such-array", 0, -1, scene.Color, nullptr);
  missing->Update(); // reports through vtkErrorMacro
  EXPECT_EQ(missing->GetOutput()->GetPointData()->GetArray("RGBA"), nullptr);

  vtkNew<vtkUnstructuredGrid> empty;
  auto none = scene.Renderer();
  none->AddVolume(empty, "density", 0, -1, scene.Color, nullptr);
  none->Update();
  EXPECT_EQ(none->GetOutput()->GetPointData()->GetArray("RGBA"), nullptr);
}

TEST(ReferenceRenderer, ReportsProgressUpToCompletion)
{
  SpxScene scene;
  ASSERT_TRUE(scene.Grid);
  auto renderer = scene.Renderer();
  renderer->AddVolume(scene.Grid, "density", 0, -1, scene.Color, nullptr);
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&progress);
  observer->SetCallback([](vtkObject*, unsigned long, void* data, void* call) {
    static_cast<std::vector<double>*>(data)->push_back(*static_cast<double*>(call));
  });
  renderer->AddObserver(vtkCommand::ProgressEvent, observer);
  renderer->Update();
  ASSERT_GE(progress.size(), 10u);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
