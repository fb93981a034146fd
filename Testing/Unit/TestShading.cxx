// The shading model's pure functions (Module/sptShading.h): the factors of
// the lit colour, the gradients of a linear field (per cell, and the
// volume-weighted vertex means), the gradient-opacity multiplier, and how a
// vtkVolumeProperty is read (bad input is an error).
#include "sptShading.h"

#include "sptTetrahedralMesh.h"

#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
const double zLight[3] = { 0.0, 0.0, 1.0 };
}

TEST(Shading, FactorsFollowTheAngleToTheHeadlight)
{
  spt::ShadingCoefficients k;
  k.Ambient = 0.2;
  k.Diffuse = 0.5;
  k.Specular = 0.3;
  k.SpecularPower = 4.0;
  const double facing[3] = { 0.0, 0.0, -3.0 }; // two-sided: the sign does not matter
  spt::ShadingFactors f = spt::ComputeShadingFactors(k, facing, zLight);
  EXPECT_DOUBLE_EQ(f.Scale, 0.7);
  EXPECT_DOUBLE_EQ(f.Offset, 0.3);
  const double edgeOn[3] = { 2.0, -1.0, 0.0 };
  f = spt::ComputeShadingFactors(k, edgeOn, zLight);
  EXPECT_DOUBLE_EQ(f.Scale, 0.2);
  EXPECT_DOUBLE_EQ(f.Offset, 0.0);
  const double tilted[3] = { 1.0, 0.0, 1.0 };
  f = spt::ComputeShadingFactors(k, tilted, zLight);
  const double d = std::sqrt(0.5);
  EXPECT_NEAR(f.Scale, 0.2 + 0.5 * d, 1e-15);
  EXPECT_NEAR(f.Offset, 0.3 * std::pow(d, 4.0), 1e-15);
  EXPECT_NEAR(spt::ShadeChannel(0.5, f), f.Scale * 0.5 + f.Offset, 1e-15);
}

TEST(Shading, ZeroAndNonFiniteGradientsHaveNoNormal)
{
  spt::ShadingCoefficients k; // VTK's defaults: 0.1, 0.7, 0.2, 10
  const double zero[3] = { 0.0, 0.0, 0.0 };
  spt::ShadingFactors f = spt::ComputeShadingFactors(k, zero, zLight);
  EXPECT_DOUBLE_EQ(f.Scale, 0.8);
  EXPECT_DOUBLE_EQ(f.Offset, 0.0);
  const double inf = std::numeric_limits<double>::infinity();
  const double huge[3] = { inf, 0.0, 1.0 };
  f = spt::ComputeShadingFactors(k, huge, zLight);
  EXPECT_DOUBLE_EQ(f.Scale, 0.8);
  // Huge but finite: the normal is still found.
  const double large[3] = { 0.0, 0.0, 1e300 };
  f = spt::ComputeShadingFactors(k, large, zLight);
  EXPECT_NEAR(f.Scale, 0.8, 1e-15);
  EXPECT_NEAR(f.Offset, 0.2, 1e-15);
  // Power 0: d^0 = 1 even edge-on.
  k.SpecularPower = 0.0;
  const double edgeOn[3] = { 1.0, 0.0, 0.0 };
  EXPECT_DOUBLE_EQ(spt::ComputeShadingFactors(k, edgeOn, zLight).Offset, 0.2);
}

TEST(Shading, ClampBindsOnlyAboveOne)
{
  EXPECT_FALSE(spt::ShadingMayClamp({ 0.8, 0.2 }));
  EXPECT_TRUE(spt::ShadingMayClamp({ 0.9, 0.2 }));
  EXPECT_DOUBLE_EQ(spt::ShadeChannel(1.0, { 0.9, 0.2 }), 1.0);
  EXPECT_DOUBLE_EQ(spt::ShadeChannel(0.5, { 0.9, 0.2 }), 0.65);
}

TEST(Shading, LinearGradientIsExactForALinearField)
{
  const double p[4][3] = { { 0.1, 0.2, 0.3 }, { 1.3, 0.1, 0.2 }, { 0.2, 0.9, -0.4 },
    { -0.3, 0.4, 1.1 } };
  double s[4];
  for (int v = 0; v < 4; ++v)
  {
    s[v] = 2.0 * p[v][0] - 3.0 * p[v][1] + 0.5 * p[v][2] + 7.0;
  }
  double g[3];
  ASSERT_TRUE(spt::LinearGradient(p, s, g));
  EXPECT_NEAR(g[0], 2.0, 1e-12);
  EXPECT_NEAR(g[1], -3.0, 1e-12);
  EXPECT_NEAR(g[2], 0.5, 1e-12);
  const double flat[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 } };
  EXPECT_FALSE(spt::LinearGradient(flat, s, g));
  EXPECT_EQ(g[0], 0.0);
}

TEST(Shading, VertexGradientsAreVolumeWeightedMeans)
{
  // Two tetrahedra sharing the face (1, 2, 3): the shared vertices get the
  // volume-weighted mean, the others their one cell's gradient.
  spt::TetrahedralMesh mesh;
  mesh.Points = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 2, 2, 2 };
  mesh.Tetrahedra = { 0, 1, 2, 3, 4, 1, 2, 3 };
  mesh.Scalars = { 0.0, 1.0, 2.0, 3.0, -5.0 };
  std::vector<double> gradients;
  spt::ComputeVertexGradients(mesh, gradients);
  ASSERT_EQ(gradients.size(), 15u);
  double p[2][4][3], s[2][4], g[2][3], volume[2];
  for (int t = 0; t < 2; ++t)
  {
    for (int v = 0; v < 4; ++v)
    {
      const vtkIdType id = mesh.Tetrahedra[4 * t + v];
      std::copy_n(&mesh.Points[3 * id], 3, p[t][v]);
      s[t][v] = mesh.Scalars[id];
    }
    ASSERT_TRUE(spt::LinearGradient(p[t], s[t], g[t]));
    volume[t] = spt::TetrahedronVolume(p[t]);
  }
  EXPECT_NEAR(volume[0], 1.0 / 6.0, 1e-15);
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_NEAR(gradients[i], g[0][i], 1e-12);         // vertex 0: cell 0 only
    EXPECT_NEAR(gradients[12 + i], g[1][i], 1e-12);    // vertex 4: cell 1 only
    const double mean = (volume[0] * g[0][i] + volume[1] * g[1][i]) / (volume[0] + volume[1]);
    EXPECT_NEAR(gradients[3 + i], mean, 1e-12);        // shared vertex 1
    EXPECT_NE(g[0][i], g[1][i]);
  }
  mesh.CellScalars = true;
  mesh.Scalars = { 1.0, 2.0 };
  spt::ComputeVertexGradients(mesh, gradients);
  for (double x : gradients)
  {
    EXPECT_EQ(x, 0.0);
  }
}

TEST(Shading, PointFactorsInterpolateTheVertexGradients)
{
  const spt::ShadingCoefficients k{ 0.1, 0.6, 0.3, 5.0 };
  const double light[3] = { 0.0, 0.0, 1.0 };
  // Facing the light, across it, tilted, and none: each vertex's own factors there.
  const double vertex[4][3] = { { 0, 0, 2 }, { 3, 0, 0 }, { 0, 1, 1 }, { 0, 0, 0 } };
  for (int v = 0; v < 4; ++v)
  {
    double at[4] = { 0, 0, 0, 0 };
    at[v] = 1.0;
    const spt::ShadingFactors point = spt::ComputePointShadingFactors(k, vertex, at, light);
    const spt::ShadingFactors own = spt::ComputeShadingFactors(k, vertex[v], light);
    EXPECT_NEAR(point.Scale, own.Scale, 1e-15) << v;
    EXPECT_NEAR(point.Offset, own.Offset, 1e-15) << v;
  }
  // Halfway between (0, 0, 2) and (3, 0, 0): g = (1.5, 0, 1), d = 1 / sqrt(3.25),
  // not the mean of the two ends' factors.
  const double half[4] = { 0.5, 0.5, 0.0, 0.0 };
  const spt::ShadingFactors middle = spt::ComputePointShadingFactors(k, vertex, half, light);
  const double d = 1.0 / std::sqrt(3.25);
  EXPECT_NEAR(middle.Scale, 0.1 + 0.6 * d, 1e-15);
  EXPECT_NEAR(middle.Offset, 0.3 * std::pow(d, 5.0), 1e-15);
  // A linear field: every vertex gradient is the cell's, and so is every point's.
  const double same[4][3] = { { 1, 2, 2 }, { 1, 2, 2 }, { 1, 2, 2 }, { 1, 2, 2 } };
  const double inside[4] = { 0.1, 0.2, 0.3, 0.4 };
  const spt::ShadingFactors linear = spt::ComputePointShadingFactors(k, same, inside, light);
  EXPECT_NEAR(linear.Scale, 0.1 + 0.6 * 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(linear.Offset, 0.3 * std::pow(2.0 / 3.0, 5.0), 1e-15);
}

TEST(Shading, GradientOpacityIsPiecewiseLinearAndClamped)
{
  spt::GradientOpacityFunction m;
  std::string error;
  EXPECT_DOUBLE_EQ(m.Evaluate(3.0), 1.0); // empty: 1
  ASSERT_TRUE(m.Build({ { 1.0, 0.2 }, { 3.0, 1.0 }, { 3.0, 0.5 } }, error)) << error;
  EXPECT_DOUBLE_EQ(m.Evaluate(0.0), 0.2);
  EXPECT_DOUBLE_EQ(m.Evaluate(2.0), 0.6);
  EXPECT_DOUBLE_EQ(m.Evaluate(3.5), 0.5);
  EXPECT_DOUBLE_EQ(m.Evaluate(std::numeric_limits<double>::infinity()), 0.5);
  EXPECT_FALSE(m.Build({ { 1.0, 0.2 }, { 0.5, 1.0 } }, error));
  EXPECT_NE(error.find("decrease"), std::string::npos);
  EXPECT_FALSE(m.Build({ { 1.0, -0.2 } }, error));
}

TEST(Shading, ReadsTheVolumePropertyAndRejectsBadInput)
{
  vtkNew<vtkVolumeProperty> property;
  spt::VolumeShading shading;
  std::string error, warning;
  ASSERT_TRUE(spt::ReadShading(property, shading, error, warning));
  EXPECT_FALSE(shading.Shade);
  EXPECT_FALSE(shading.GradientOpacity);
  property->ShadeOn();
  property->SetAmbient(0.3);
  property->SetSpecularPower(25.0);
  ASSERT_TRUE(spt::ReadShading(property, shading, error, warning));
  EXPECT_TRUE(shading.Shade);
  EXPECT_DOUBLE_EQ(shading.Coefficients.Ambient, 0.3);
  EXPECT_DOUBLE_EQ(shading.Coefficients.SpecularPower, 25.0);
  EXPECT_TRUE(warning.empty());

  vtkNew<vtkPiecewiseFunction> gradientOpacity;
  gradientOpacity->AddPoint(0.0, 0.0);
  gradientOpacity->AddPoint(2.0, 1.0);
  property->SetGradientOpacity(gradientOpacity);
  ASSERT_TRUE(spt::ReadShading(property, shading, error, warning));
  EXPECT_TRUE(shading.GradientOpacity);
  EXPECT_DOUBLE_EQ(shading.GradientOpacityMultiplier.Evaluate(1.0), 0.5);
  property->DisableGradientOpacityOn();
  ASSERT_TRUE(spt::ReadShading(property, shading, error, warning));
  EXPECT_FALSE(shading.GradientOpacity);
  // VTK's default function (1 everywhere) is no gradient opacity.
  vtkNew<vtkVolumeProperty> defaulted;
  defaulted->GetGradientOpacity(0);
  ASSERT_TRUE(defaulted->HasGradientOpacity(0));
  ASSERT_TRUE(spt::ReadShading(defaulted, shading, error, warning));
  EXPECT_FALSE(shading.GradientOpacity);

  property->IndependentComponentsOff();
  ASSERT_TRUE(spt::ReadShading(property, shading, error, warning));
  EXPECT_NE(warning.find("IndependentComponents"), std::string::npos);
  property->IndependentComponentsOn();

  property->SetDiffuse(-0.5);
  EXPECT_FALSE(spt::ReadShading(property, shading, error, warning));
  EXPECT_NE(error.find("diffuse"), std::string::npos);
  property->SetDiffuse(0.5);
  property->SetSpecularPower(-2.0);
  if (property->GetSpecularPower() < 0.0) // VTK may clamp it
  {
    EXPECT_FALSE(spt::ReadShading(property, shading, error, warning));
    EXPECT_NE(error.find("specular power"), std::string::npos);
  }
}

TEST(Shading, HeadlightPointsFromTheFocalPointToTheCamera)
{
  const double position[3] = { 1.0, 2.0, 5.0 }, focal[3] = { 1.0, 2.0, 1.0 };
  double light[3];
  ASSERT_TRUE(spt::HeadlightDirection(position, focal, light));
  EXPECT_DOUBLE_EQ(light[2], 1.0);
  EXPECT_FALSE(spt::HeadlightDirection(position, position, light));
}
