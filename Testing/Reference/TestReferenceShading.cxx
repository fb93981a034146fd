// vtkStochasticReferenceRenderer's shading and gradient opacity against
// closed forms (docs/model.md section 8): a slab whose scalar is linear has
// one gradient, so its shaded colour is the constant factor a c + b of the
// unshaded one; gradient opacity on two slabs of different gradient
// magnitudes multiplies each slab's extinction by its own m(|g|).
#include "vtkStochasticReferenceRenderer.h"

#include "sptShading.h"

#include "vtkCamera.h"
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

#include <cmath>
#include <functional>

namespace
{
/// Hexahedra stacked in z over [0,1]^2, with layer boundaries z[k] and the
/// point scalar field(x, y, z).
vtkSmartPointer<vtkUnstructuredGrid> Layers(
  const std::vector<double>& z, const std::function<double(double, double, double)>& field)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  for (double zk : z)
  {
    const double corners[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    for (const auto& c : corners)
    {
      points->InsertNextPoint(c[0], c[1], zk);
      s->InsertNextValue(field(c[0], c[1], zk));
    }
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  for (vtkIdType k = 0; k + 1 < static_cast<vtkIdType>(z.size()); ++k)
  {
    const vtkIdType hexahedron[8] = { 4 * k, 4 * k + 1, 4 * k + 2, 4 * k + 3, 4 * k + 4,
      4 * k + 5, 4 * k + 6, 4 * k + 7 };
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, hexahedron);
  }
  grid->GetPointData()->AddArray(s);
  return grid;
}

/// Constant opacity a per unit distance u and colour rgb over [s0, s1].
vtkSmartPointer<vtkVolumeProperty> Uniform(double a, double u, const double rgb[3], double s0, double s1)
{
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(s0, a);
  opacity->AddPoint(s1, a);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(s0, rgb[0], rgb[1], rgb[2]);
  color->AddRGBPoint(s1, rgb[0], rgb[1], rgb[2]);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetScalarOpacityUnitDistance(u);
  return property;
}

/// Parallel camera down -z over [0,1]^2 (the headlight is +z).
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

const float* Render(vtkStochasticReferenceRenderer* renderer)
{
  renderer->SetCamera(TopCamera());
  renderer->SetSize(8, 8);
  renderer->Update();
  auto* rgba = vtkFloatArray::SafeDownCast(renderer->GetOutput()->GetPointData()->GetArray("RGBA"));
  return rgba ? rgba->GetPointer(0) : nullptr;
}

/// Checks every pixel against rgb (and coverage alpha) to 1e-6.
void ExpectEveryPixel(const float* pixels, const double rgb[3], double alpha)
{
  ASSERT_NE(pixels, nullptr);
  for (int p = 0; p < 64; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(pixels[4 * p + c], rgb[c], 1e-6) << "pixel " << p << " channel " << c;
    }
    EXPECT_NEAR(pixels[4 * p + 3], alpha, 1e-6) << "pixel " << p;
  }
}
}

TEST(ReferenceShading, LinearSlabIsShadedByAConstantFactor)
{
  // s = x + 2 z: one gradient (1, 0, 2), d = |n . z| = 2 / sqrt(5) everywhere.
  const double a = 0.4, u = 0.5, rgb[3] = { 0.2, 0.5, 0.9 };
  for (int tilted = 0; tilted < 2; ++tilted)
  {
    auto field = [tilted](double x, double, double z) { return (tilted ? x : 0.0) + 2.0 * z; };
    auto property = Uniform(a, u, rgb, 0.0, 3.0);
    property->ShadeOn();
    property->SetAmbient(0.15);
    property->SetDiffuse(0.55);
    property->SetSpecular(0.3);
    property->SetSpecularPower(7.0);
    vtkNew<vtkStochasticReferenceRenderer> renderer;
    renderer->AddVolume(Layers({ 0.0, 1.0 }, field), "s", vtkStochasticReferenceRenderer::PointData,
      -1, property, nullptr);
    const double d = tilted ? 2.0 / std::sqrt(5.0) : 1.0;
    const double alpha = 1.0 - std::pow(1.0 - a, 1.0 / u);
    double expected[3];
    for (int c = 0; c < 3; ++c)
    {
      expected[c] = alpha * std::min(1.0, rgb[c] * (0.15 + 0.55 * d) + 0.3 * std::pow(d, 7.0));
    }
    ExpectEveryPixel(Render(renderer), expected, alpha);
  }
}

TEST(ReferenceShading, ClampAtOneAndZeroGradient)
{
  const double a = 0.4, u = 0.5, rgb[3] = { 0.2, 0.5, 0.9 };
  const double alpha = 1.0 - std::pow(1.0 - a, 1.0 / u);
  // Coefficients summing above 1: the bright channel clamps at 1.
  {
    auto property = Uniform(a, u, rgb, 0.0, 3.0);
    property->ShadeOn();
    property->SetAmbient(0.5);
    property->SetDiffuse(0.6);
    property->SetSpecular(0.4);
    vtkNew<vtkStochasticReferenceRenderer> renderer;
    renderer->AddVolume(Layers({ 0.0, 1.0 }, [](double, double, double z) { return 2.0 * z; }),
      "s", vtkStochasticReferenceRenderer::PointData, -1, property, nullptr);
    double expected[3];
    for (int c = 0; c < 3; ++c)
    {
      expected[c] = alpha * std::min(1.0, rgb[c] * 1.1 + 0.4);
    }
    EXPECT_EQ(expected[2], alpha); // the test covers the clamp
    ExpectEveryPixel(Render(renderer), expected, alpha);
  }
  // A constant scalar has no gradient: c (ambient + diffuse).
  {
    auto property = Uniform(a, u, rgb, 0.0, 3.0);
    property->ShadeOn();
    property->SetAmbient(0.2);
    property->SetDiffuse(0.5);
    property->SetSpecular(0.3);
    vtkNew<vtkStochasticReferenceRenderer> renderer;
    renderer->AddVolume(Layers({ 0.0, 1.0 }, [](double, double, double) { return 1.0; }), "s",
      vtkStochasticReferenceRenderer::PointData, -1, property, nullptr);
    double expected[3];
    for (int c = 0; c < 3; ++c)
    {
      expected[c] = alpha * rgb[c] * 0.7;
    }
    ExpectEveryPixel(Render(renderer), expected, alpha);
  }
}

TEST(ReferenceShading, GradientOpacityScalesEachSlabsExtinction)
{
  // s = 2 z on [0, 0.5] (|g| = 2), then slope 6 on [0.5, 1] (|g| = 6).
  auto field = [](double, double, double z) { return z <= 0.5 ? 2.0 * z : 1.0 + 6.0 * (z - 0.5); };
  const double a = 0.5, u = 0.25, rgb[3] = { 0.9, 0.6, 0.3 };
  auto property = Uniform(a, u, rgb, 0.0, 4.0);
  vtkNew<vtkPiecewiseFunction> gradientOpacity;
  gradientOpacity->AddPoint(0.0, 1.0);
  gradientOpacity->AddPoint(4.0, 0.6); // m(2) = 0.8
  gradientOpacity->AddPoint(8.0, 0.0); // m(6) = 0.3
  property->SetGradientOpacity(gradientOpacity);
  vtkNew<vtkStochasticReferenceRenderer> renderer;
  renderer->AddVolume(Layers({ 0.0, 0.5, 1.0 }, field), "s",
    vtkStochasticReferenceRenderer::PointData, -1, property, nullptr);
  const double sigma = -std::log(1.0 - a) / u;
  const double alpha = 1.0 - std::exp(-sigma * (0.8 * 0.5 + 0.3 * 0.5));
  const double expected[3] = { rgb[0] * alpha, rgb[1] * alpha, rgb[2] * alpha };
  ExpectEveryPixel(Render(renderer), expected, alpha);

  // DisableGradientOpacity: the plain slab again.
  property->DisableGradientOpacityOn();
  const double plain = 1.0 - std::exp(-sigma);
  const double unscaled[3] = { rgb[0] * plain, rgb[1] * plain, rgb[2] * plain };
  renderer->Modified();
  ExpectEveryPixel(Render(renderer), unscaled, plain);
}
