// The exact ray integral of the reference renderer against closed forms and
// brute-force quadrature (docs/model.md section 1).
#include "sptRayIntegral.h"
#include "sptTransferFunction.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
spt::TransferFunction Constant(double opacity, double r, double g, double b, double unit)
{
  spt::TransferFunction tf;
  std::string error;
  EXPECT_TRUE(tf.Build({ { 0.0, opacity }, { 1.0, opacity } }, { { 0.0, r, g, b }, { 1.0, r, g, b } },
    unit, true, error))
    << error;
  return tf;
}

// Composite Simpson with n panels: the independent check of the quadrature.
template <typename F>
double Simpson(const F& f, double a, double b, int n = 200000)
{
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i)
  {
    sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  }
  return sum * h / 3.0;
}
}

TEST(RayIntegral, GaussKronrodIsExactForPolynomialsAndConverges)
{
  auto x20 = [](double x) { return std::pow(x, 20); };
  EXPECT_NEAR(spt::IntegrateAdaptively(x20, 0.0, 1.0, 1e-14), 1.0 / 21.0, 1e-15);
  auto e = [](double x) { return std::exp(-50.0 * x); };
  EXPECT_NEAR(spt::IntegrateAdaptively(e, 0.0, 1.0, 1e-12), (1.0 - std::exp(-50.0)) / 50.0, 1e-12);
}

TEST(RayIntegral, HomogeneousSlabMatchesVTKUnitDistance)
{
  // alpha = 1 - (1 - a)^(L / u), colour c * alpha.
  const double a = 0.3, u = 0.7, length = 2.5;
  spt::TransferFunction tf = Constant(a, 0.2, 0.5, 1.0, u);
  std::vector<const spt::TransferFunction*> tfs = { &tf };
  std::vector<spt::RaySegment> segments = { { 1.0, 1.0 + length, 0.5, 0.5, 0 } };
  const spt::RayIntegral ray = spt::IntegrateRay(segments, tfs, 0.0, 10.0, 1e-9);
  const double alpha = 1.0 - std::pow(1.0 - a, length / u);
  EXPECT_NEAR(1.0 - ray.Transmittance, alpha, 1e-13);
  EXPECT_NEAR(ray.Color[0], 0.2 * alpha, 1e-13);
  EXPECT_NEAR(ray.Color[2], 1.0 * alpha, 1e-13);
}

TEST(RayIntegral, LinearRampOfOpacityAndColour)
{
  // One cell, scalar 0 -> 1 along the ray; opacity a(s) = 0.9 s, colour red s,
  // blue 1 - s; against brute-force Simpson on the definition.
  spt::TransferFunction tf;
  std::string error;
  ASSERT_TRUE(tf.Build({ { 0.0, 0.0 }, { 1.0, 0.9 } }, { { 0.0, 0.0, 0.0, 1.0 }, { 1.0, 1.0, 0.0, 0.0 } },
    0.5, true, error));
  std::vector<const spt::TransferFunction*> tfs = { &tf };
  const double length = 1.5;
  std::vector<spt::RaySegment> segments = { { 0.0, length, 0.0, 1.0, 0 } };
  const spt::RayIntegral ray = spt::IntegrateRay(segments, tfs, 0.0, 10.0, 1e-9);

  auto sigma = [&](double t) { return -std::log(1.0 - 0.9 * t / length) / 0.5; };
  auto tau = [&](double t) { return Simpson(sigma, 0.0, t, 2000); };
  auto red = [&](double t) { return (t / length) * sigma(t) * std::exp(-tau(t)); };
  auto blue = [&](double t) { return (1.0 - t / length) * sigma(t) * std::exp(-tau(t)); };
  EXPECT_NEAR(ray.Transmittance, std::exp(-Simpson(sigma, 0.0, length)), 1e-10);
  EXPECT_NEAR(ray.Color[0], Simpson(red, 0.0, length, 4000), 1e-8);
  EXPECT_NEAR(ray.Color[2], Simpson(blue, 0.0, length, 4000), 1e-8);
}

TEST(RayIntegral, CoincidentVolumesAddExtinctionAndMixColours)
{
  // Two coincident volumes of extinction s1, s2 and colours c1, c2 equal one
  // of extinction s1 + s2 and colour (s1 c1 + s2 c2) / (s1 + s2).
  const double a1 = 0.4, a2 = 0.2, u = 1.0, length = 0.8;
  spt::TransferFunction red = Constant(a1, 1.0, 0.0, 0.0, u);
  spt::TransferFunction green = Constant(a2, 0.0, 1.0, 0.0, u);
  std::vector<const spt::TransferFunction*> tfs = { &red, &green };
  std::vector<spt::RaySegment> segments = { { 0.0, length, 0.5, 0.5, 0 }, { 0.0, length, 0.5, 0.5, 1 } };
  const spt::RayIntegral ray = spt::IntegrateRay(segments, tfs, 0.0, 10.0, 1e-10);
  const double s1 = -std::log(1.0 - a1) / u, s2 = -std::log(1.0 - a2) / u;
  const double alpha = 1.0 - std::exp(-(s1 + s2) * length);
  EXPECT_NEAR(1.0 - ray.Transmittance, alpha, 1e-13);
  EXPECT_NEAR(ray.Color[0], s1 / (s1 + s2) * alpha, 1e-10);
  EXPECT_NEAR(ray.Color[1], s2 / (s1 + s2) * alpha, 1e-10);

  // Two copies of one varying volume equal the volume at half the unit
  // distance (twice the extinction).
  spt::TransferFunction ramp, rampDoubled;
  std::string error;
  ASSERT_TRUE(ramp.Build({ { 0.0, 0.1 }, { 1.0, 0.7 } }, { { 0.0, 0.2, 0.4, 0.9 } }, 1.0, true, error));
  ASSERT_TRUE(rampDoubled.Build({ { 0.0, 0.1 }, { 1.0, 0.7 } }, { { 0.0, 0.2, 0.4, 0.9 } }, 0.5, true, error));
  std::vector<const spt::TransferFunction*> pair = { &ramp, &ramp };
  std::vector<const spt::TransferFunction*> single = { &rampDoubled };
  std::vector<spt::RaySegment> twice = { { 0.0, 2.0, 0.0, 1.0, 0 }, { 0.0, 2.0, 0.0, 1.0, 1 } };
  std::vector<spt::RaySegment> once = { { 0.0, 2.0, 0.0, 1.0, 0 } };
  const spt::RayIntegral a = spt::IntegrateRay(twice, pair, 0.0, 10.0, 1e-10);
  const spt::RayIntegral b = spt::IntegrateRay(once, single, 0.0, 10.0, 1e-10);
  EXPECT_NEAR(a.Transmittance, b.Transmittance, 1e-12);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(a.Color[c], b.Color[c], 1e-9);
  }
}

TEST(RayIntegral, SplitSegmentsEqualTheWhole)
{
  spt::TransferFunction tf;
  std::string error;
  ASSERT_TRUE(tf.Build({ { 0.0, 0.0 }, { 0.5, 0.6 }, { 1.0, 0.1 } },
    { { 0.0, 0.0, 0.0, 1.0 }, { 1.0, 1.0, 1.0, 0.0 } }, 0.3, true, error));
  std::vector<const spt::TransferFunction*> tfs = { &tf };
  std::vector<spt::RaySegment> whole = { { 0.0, 1.0, 0.0, 1.0, 0 } };
  // The same cell cut in three at arbitrary points, listed out of order.
  std::vector<spt::RaySegment> parts = { { 0.7, 1.0, 0.7, 1.0, 0 }, { 0.0, 0.25, 0.0, 0.25, 0 },
    { 0.25, 0.7, 0.25, 0.7, 0 } };
  const spt::RayIntegral a = spt::IntegrateRay(whole, tfs, 0.0, 10.0, 1e-10);
  const spt::RayIntegral b = spt::IntegrateRay(parts, tfs, 0.0, 10.0, 1e-10);
  EXPECT_NEAR(a.Transmittance, b.Transmittance, 1e-12);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(a.Color[c], b.Color[c], 1e-9);
  }
}

TEST(RayIntegral, ClippingAtTheNearPlaneStartsTheRayInsideTheCell)
{
  // Camera inside a slab: only the part beyond tStart counts.
  const double a = 0.5, u = 1.0;
  spt::TransferFunction tf = Constant(a, 1.0, 1.0, 1.0, u);
  std::vector<const spt::TransferFunction*> tfs = { &tf };
  std::vector<spt::RaySegment> segments = { { -3.0, 2.0, 0.5, 0.5, 0 } };
  const spt::RayIntegral ray = spt::IntegrateRay(segments, tfs, 0.5, 10.0, 1e-10);
  EXPECT_NEAR(1.0 - ray.Transmittance, 1.0 - std::pow(1.0 - a, 1.5 / u), 1e-13);
}

TEST(RayIntegral, StiffMediumIsNotMissedByTheQuadrature)
{
  // Opacity 0.999999 per 1e-6 length over a cell of length 1: tau ~ 1.4e7.
  // The colour varies, so the quadrature runs; the answer is the colour at
  // the entry (the particle sits at the front).
  spt::TransferFunction tf;
  std::string error;
  ASSERT_TRUE(tf.Build({ { 0.0, 0.999999 }, { 1.0, 0.999999 } },
    { { 0.0, 1.0, 0.0, 0.0 }, { 1.0, 0.0, 0.0, 1.0 } }, 1e-6, true, error));
  std::vector<const spt::TransferFunction*> tfs = { &tf };
  std::vector<spt::RaySegment> segments = { { 0.0, 1.0, 0.0, 1.0, 0 } };
  const spt::RayIntegral ray = spt::IntegrateRay(segments, tfs, 0.0, 10.0, 1e-6);
  EXPECT_NEAR(ray.Color[0], 1.0, 1e-6);
  EXPECT_NEAR(ray.Color[2], 0.0, 1e-6);
  EXPECT_LT(ray.Transmittance, 1e-8);
}
