// Point normals (docs/model.md section 8) in the reference renderer and in
// spt::ExactScene (the exact mapper's rays): a radial field s = |x - c| on
// a cube cut into six tetrahedra, whose vertex gradients (volume-weighted
// means of the cells' gradients) point in different directions, so the
// normal turns along every ray. The expected colour is the emission integral
// with the normal interpolated from the vertex gradients, computed here on
// its own: each depth's cell found by its barycentric coordinates, and a
// composite Simpson rule with 20000 intervals (its error is below 1e-8 here).
#include "vtkStochasticReferenceRenderer.h"

#include "sptExactScene.h"
#include "sptShading.h"
#include "sptTetrahedralMesh.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace
{
const double Centre[3] = { 0.3, 0.6, -0.4 };
const double Rgb[3] = { 0.3, 0.6, 0.9 };
const double Opacity = 0.5; // per unit distance 1: sigma = ln 2

double Field(const double x[3])
{
  double s = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    s += (x[i] - Centre[i]) * (x[i] - Centre[i]);
  }
  return std::sqrt(s);
}

/// The unit cube's corners (index x + 2 y + 4 z) and its six tetrahedra
/// around the diagonal from corner 0 to corner 7.
struct Cube
{
  double Points[8][3];
  vtkIdType Tetrahedra[6][4];
  Cube()
  {
    for (int i = 0; i < 8; ++i)
    {
      this->Points[i][0] = i & 1;
      this->Points[i][1] = (i >> 1) & 1;
      this->Points[i][2] = (i >> 2) & 1;
    }
    const int axes[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
      { 2, 1, 0 } };
    for (int t = 0; t < 6; ++t)
    {
      const int a = 1 << axes[t][0], b = 1 << axes[t][1];
      const vtkIdType ids[4] = { 0, a, a | b, 7 };
      std::copy(ids, ids + 4, this->Tetrahedra[t]);
    }
  }
};

vtkSmartPointer<vtkUnstructuredGrid> CubeGrid(const Cube& cube)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  for (const auto& p : cube.Points)
  {
    points->InsertNextPoint(p);
    s->InsertNextValue(Field(p));
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  for (const auto& tetrahedron : cube.Tetrahedra)
  {
    grid->InsertNextCell(VTK_TETRA, 4, tetrahedron);
  }
  grid->GetPointData()->AddArray(s);
  return grid;
}

vtkSmartPointer<vtkVolumeProperty> ShadedProperty()
{
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, Opacity);
  opacity->AddPoint(5.0, Opacity);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, Rgb[0], Rgb[1], Rgb[2]);
  color->AddRGBPoint(5.0, Rgb[0], Rgb[1], Rgb[2]);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetScalarOpacityUnitDistance(1.0);
  property->ShadeOn();
  property->SetAmbient(0.1);
  property->SetDiffuse(0.6);
  property->SetSpecular(0.3);
  property->SetSpecularPower(8.0);
  return property;
}

/// The colour of the ray straight down (-z, headlight +z) through (x, y, .)
/// with point normals, integrated on its own (see the file comment).
std::array<double, 3> ExpectedColor(const Cube& cube, double x, double y)
{
  spt::TetrahedralMesh mesh;
  for (const auto& p : cube.Points)
  {
    mesh.Points.insert(mesh.Points.end(), p, p + 3);
    mesh.Scalars.push_back(Field(p));
  }
  for (const auto& t : cube.Tetrahedra)
  {
    mesh.Tetrahedra.insert(mesh.Tetrahedra.end(), t, t + 4);
  }
  std::vector<double> vertexGradients;
  spt::ComputeVertexGradients(mesh, vertexGradients);
  spt::ShadingCoefficients k;
  k.Ambient = 0.1;
  k.Diffuse = 0.6;
  k.Specular = 0.3;
  k.SpecularPower = 8.0;
  const double light[3] = { 0.0, 0.0, 1.0 };
  const double sigma = -std::log(1.0 - Opacity);
  // The integrand at depth zeta below the top face.
  auto integrand = [&](double zeta, int channel) {
    const double point[3] = { x, y, 1.0 - zeta };
    for (const auto& t : cube.Tetrahedra)
    {
      double p[4][3];
      for (int v = 0; v < 4; ++v)
      {
        std::copy(cube.Points[t[v]], cube.Points[t[v]] + 3, p[v]);
      }
      double lambda[4], sum = 0.0;
      for (int v = 0; v < 4; ++v)
      {
        double values[4] = { 0, 0, 0, 0 }, g[3];
        values[v] = 1.0;
        spt::LinearGradient(p, values, g);
        lambda[v] = values[0];
        for (int i = 0; i < 3; ++i)
        {
          lambda[v] += g[i] * (point[i] - p[0][i]);
        }
        sum += lambda[v];
      }
      if (*std::min_element(lambda, lambda + 4) < -1e-12)
      {
        continue;
      }
      double gradient[3] = { 0, 0, 0 };
      for (int v = 0; v < 4; ++v)
      {
        for (int i = 0; i < 3; ++i)
        {
          gradient[i] += lambda[v] / sum * vertexGradients[3 * t[v] + i];
        }
      }
      const spt::ShadingFactors factors = spt::ComputeShadingFactors(k, gradient, light);
      return sigma * std::exp(-sigma * zeta) * spt::ShadeChannel(Rgb[channel], factors);
    }
    ADD_FAILURE() << "no cell holds (" << x << ", " << y << ", " << 1.0 - zeta << ")";
    return 0.0;
  };
  std::array<double, 3> color;
  const int n = 20000;
  for (int c = 0; c < 3; ++c)
  {
    double sum = integrand(0.0, c) + integrand(1.0, c);
    for (int i = 1; i < n; ++i)
    {
      sum += (i % 2 ? 4.0 : 2.0) * integrand(static_cast<double>(i) / n, c);
    }
    color[c] = sum / (3.0 * n);
  }
  return color;
}

vtkSmartPointer<vtkCamera> TopCamera()
{
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetPosition(0.5, 0.5, 10.0);
  camera->SetFocalPoint(0.5, 0.5, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(0.5);
  camera->SetClippingRange(1.0, 20.0);
  return camera;
}

/// The reference's 4x4 image of the cube from the top.
std::vector<float> RenderReference(bool pointNormals)
{
  const Cube cube;
  vtkNew<vtkStochasticReferenceRenderer> renderer;
  const int index = renderer->AddVolume(CubeGrid(cube), "s",
    vtkStochasticReferenceRenderer::PointData, -1, ShadedProperty(), nullptr);
  renderer->SetVolumePointNormals(index, pointNormals);
  renderer->SetCamera(TopCamera());
  renderer->SetSize(4, 4);
  renderer->Update();
  auto* rgba = vtkFloatArray::SafeDownCast(renderer->GetOutput()->GetPointData()->GetArray("RGBA"));
  if (!rgba)
  {
    return {};
  }
  return std::vector<float>(rgba->GetPointer(0), rgba->GetPointer(0) + 4 * 16);
}
}

TEST(ReferencePointNormals, RadialFieldMatchesTheInterpolatedNormalsIntegral)
{
  const Cube cube;
  const std::vector<float> pointImage = RenderReference(true);
  const std::vector<float> cellImage = RenderReference(false);
  ASSERT_EQ(pointImage.size(), 64u);
  ASSERT_EQ(cellImage.size(), 64u);
  double largestChange = 0.0;
  for (int row = 0; row < 4; ++row)
  {
    for (int column = 0; column < 4; ++column)
    {
      const int p = 4 * row + column;
      const std::array<double, 3> expected =
        ExpectedColor(cube, (column + 0.5) / 4.0, (row + 0.5) / 4.0);
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_NEAR(pointImage[4 * p + c], expected[c], 1e-5) << "pixel " << p << " channel " << c;
        largestChange = std::max(largestChange,
          std::abs(static_cast<double>(pointImage[4 * p + c]) - cellImage[4 * p + c]));
      }
      EXPECT_NEAR(pointImage[4 * p + 3], Opacity, 1e-6) << "one unit of depth: alpha = a";
    }
  }
  // Point normals must change the image (else this test could not fail).
  EXPECT_GT(largestChange, 1e-2);
}

TEST(ReferencePointNormals, ExactSceneRaysMatchTheIntegral)
{
  const Cube cube;
  vtkSmartPointer<vtkUnstructuredGrid> grid = CubeGrid(cube);
  vtkSmartPointer<vtkVolumeProperty> property = ShadedProperty();
  spt::ExactScene scene;
  spt::ExactVolumeSource source;
  source.Data = grid;
  source.Selection.ArrayName = "s";
  source.Property = property;
  source.PointNormals = true;
  std::string error, warning;
  ASSERT_TRUE(scene.Prepare(0, source, error, warning)) << error;
  EXPECT_TRUE(scene.TakeChanged());
  spt::ExactScene::Workspace workspace;
  const double light[3] = { 0.0, 0.0, 1.0 };
  const double at[3][2] = { { 0.2, 0.3 }, { 0.55, 0.8 }, { 0.9, 0.15 } };
  for (const auto& xy : at)
  {
    const spt::ExactRay ray = { { xy[0], xy[1], 5.0 }, { 0.0, 0.0, -1.0 }, 10.0 };
    const spt::ExactRayResult result = scene.Integrate(ray, light, workspace);
    const std::array<double, 3> expected = ExpectedColor(cube, xy[0], xy[1]);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(result.Integral.Color[c], expected[c], 1e-5) << xy[0] << " " << xy[1];
    }
  }
  // Switching to cell normals rebuilds the volume and changes the colour.
  source.PointNormals = false;
  ASSERT_TRUE(scene.Prepare(0, source, error, warning)) << error;
  EXPECT_TRUE(scene.TakeChanged());
  const spt::ExactRay ray = { { 0.2, 0.3, 5.0 }, { 0.0, 0.0, -1.0 }, 10.0 };
  const std::array<double, 3> expected = ExpectedColor(cube, 0.2, 0.3);
  EXPECT_GT(std::abs(scene.Integrate(ray, light, workspace).Integral.Color[0] - expected[0]), 1e-3);
}
