// Unit tests of sptOpticalModel.h against closed forms (docs/model.md sections 2-5).
#include "sptOpticalModel.h"
#include "sptRandom.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

TEST(OpticalModel, ExtinctionMatchesVTKUnitDistance)
{
  // a is the opacity accumulated over u: 1 - exp(-sigma u) == a.
  for (double a : { 0.0, 1e-9, 0.1, 0.5, 0.9, 0.999 })
  {
    for (double u : { 1e-3, 1.0, 250.0 })
    {
      const double sigma = spt::extinctionFromOpacity(a, u);
      EXPECT_NEAR(1.0 - std::exp(-sigma * u), a, 1e-12) << "a=" << a << " u=" << u;
    }
  }
}

TEST(OpticalModel, ExtinctionIsClampedAndFinite)
{
  EXPECT_EQ(spt::extinctionFromOpacity(-0.5, 1.0), 0.0);
  const double opaque = spt::extinctionFromOpacity(1.0, 1.0);
  EXPECT_TRUE(std::isfinite(opaque));
  EXPECT_NEAR(opaque, -std::log(1e-6), 1e-9); // 13.8155...
  EXPECT_EQ(spt::extinctionFromOpacity(7.0, 1.0), opaque);
  EXPECT_TRUE(std::isfinite(spt::extinctionFromOpacity(1.0f, 1.0f)));
}

TEST(OpticalModel, OpacityOfTinyOpticalDepthKeepsItsDigits)
{
  // 1 - exp(-tau) computed naively is 0 in float for tau = 1e-9.
  EXPECT_NEAR(spt::opacityFromOpticalDepth(1e-9f), 1e-9f, 1e-15f);
  EXPECT_NEAR(spt::opacityFromOpticalDepth(1e-12), 1e-12, 1e-24);
  EXPECT_DOUBLE_EQ(spt::opacityFromOpticalDepth(0.0), 0.0);
  EXPECT_NEAR(spt::opacityFromOpticalDepth(2.0) + spt::transmittance(2.0), 1.0, 1e-15);
}

TEST(OpticalModel, SegmentOpticalDepthOfConstantExtinction)
{
  // sigma = c everywhere: S(s) = c (s - s0), so tau = L c for any scalar change.
  const double c = 3.0, length = 0.25;
  auto cumulative = [c](double s) { return c * (s - 0.2); };
  for (double sFront : { 0.2, 0.5 })
  {
    for (double sBack : { 0.2, 0.5, 0.9, 0.5 + 1e-13 })
    {
      const double tau = spt::segmentOpticalDepth(
        length, sFront, sBack, cumulative(sFront), cumulative(sBack), c, 1e-6 * 0.7);
      EXPECT_NEAR(tau, length * c, 1e-12) << sFront << " -> " << sBack;
    }
  }
}

TEST(OpticalModel, SegmentOpticalDepthOfLinearExtinction)
{
  // sigma(s) = s: S(s) = s^2 / 2, tau = L (sb^2 - sf^2) / (2 (sb - sf)) = L (sf + sb) / 2.
  const double length = 2.0;
  const double sFront = 0.3, sBack = 0.8;
  const double tau = spt::segmentOpticalDepth(
    length, sFront, sBack, 0.5 * sFront * sFront, 0.5 * sBack * sBack, 0.5 * (sFront + sBack), 1e-6);
  EXPECT_NEAR(tau, length * 0.5 * (sFront + sBack), 1e-12);
}

TEST(OpticalModel, SmallScalarChangeSwitchesToTheLimitContinuously)
{
  // sigma(s) = s again; sweep ds through the switch at width 1e-6 and check
  // that tau never jumps by more than the rounding of the quotient.
  const double length = 1.0, sFront = 0.5, switchWidth = 1e-6;
  double previous = -1.0;
  for (double ds = 1e-3; ds > 1e-14; ds *= 0.5)
  {
    const double sBack = sFront + ds;
    const double tau = spt::segmentOpticalDepth(length, sFront, sBack, 0.5 * sFront * sFront,
      0.5 * sBack * sBack, sFront + 0.5 * ds, switchWidth);
    const double exact = length * (sFront + 0.5 * ds);
    EXPECT_NEAR(tau, exact, 1e-9) << "ds=" << ds;
    if (previous >= 0.0)
    {
      EXPECT_LE(std::abs(tau - previous), length * ds + 1e-9) << "jump at ds=" << ds;
    }
    previous = tau;
  }
}

TEST(OpticalModel, ExponentialSampleHasUnitMean)
{
  // E[-ln(1-u)] = 1 and Var = 1; with n = 200000 the mean's standard error is
  // 1/sqrt(n) = 0.0022; the tolerance is 5 standard errors (fixed seed).
  std::mt19937_64 random(20141);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const int n = 200000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
  {
    sum += spt::exponentialSample(uniform(random));
  }
  EXPECT_NEAR(sum / n, 1.0, 5.0 / std::sqrt(double(n)));
  EXPECT_EQ(spt::exponentialSample(0.0), 0.0);
}

TEST(OpticalModel, MeanExtinctionOfLinearOpacityMatchesQuadrature)
{
  // Reference: composite Simpson on -ln(1-a) with 200000 panels.
  auto simpson = [](double a0, double a1) {
    const int n = 200000;
    const double h = (a1 - a0) / n;
    double sum = -std::log1p(-a0) - std::log1p(-a1);
    for (int i = 1; i < n; ++i)
    {
      sum += (i % 2 ? 4.0 : 2.0) * -std::log1p(-(a0 + i * h));
    }
    return sum * h / 3.0 / (a1 - a0);
  };
  const double pairs[][2] = { { 0.0, 0.5 }, { 0.3, 0.30001 }, { 0.9, 0.0 }, { 0.5, 0.999 },
    { 0.999998, 0.999999 }, { 0.2, 0.2 + 1e-9 } };
  for (const auto& pair : pairs)
  {
    const double mean = spt::meanExtinctionOfLinearOpacity(pair[0], pair[1]);
    EXPECT_NEAR(mean, simpson(pair[0], pair[1]), 1e-9 * std::max(1.0, mean))
      << pair[0] << " .. " << pair[1];
  }
  // Equal ends: exactly the extinction there.
  EXPECT_DOUBLE_EQ(spt::meanExtinctionOfLinearOpacity(0.4, 0.4), -std::log1p(-0.4));
}

TEST(OpticalModel, MeanExtinctionIsContinuousAcrossItsSwitch)
{
  // The closed form takes over at width = 1e-3 (1 - middle); both sides agree.
  const double a0 = 0.6, transparency = 0.4;
  const double below = spt::meanExtinctionOfLinearOpacity(a0 - 0.49999e-3 * transparency,
    a0 + 0.49999e-3 * transparency);
  const double above = spt::meanExtinctionOfLinearOpacity(a0 - 0.50001e-3 * transparency,
    a0 + 0.50001e-3 * transparency);
  EXPECT_NEAR(below, above, 1e-11);
}

TEST(Random, FragmentUniformsAreUniformAndIndependent)
{
  // 64 x 64 pixels x 16 cells: chi-square of 32 bins against uniform, and the
  // correlation of neighbouring pixels, neighbouring cells and successive
  // repetitions. Thresholds: chi-square 99.9 % quantile for 31 degrees of
  // freedom (61.1); |correlation| < 5 / sqrt(n).
  std::vector<int> bins(32, 0);
  const int n = 64 * 64 * 16;
  double sumPixel = 0.0, sumCell = 0.0, sumRepetition = 0.0, sum = 0.0, sumSquares = 0.0;
  for (std::uint32_t cell = 0; cell < 16; ++cell)
  {
    for (std::uint32_t y = 0; y < 64; ++y)
    {
      for (std::uint32_t x = 0; x < 64; ++x)
      {
        const double u = spt::fragmentUniform(x, y, cell, 3, 7) - 0.5;
        ASSERT_GE(u, -0.5);
        ASSERT_LT(u, 0.5);
        bins[int((u + 0.5) * 32)]++;
        sum += u;
        sumSquares += u * u;
        sumPixel += u * (spt::fragmentUniform(x + 1, y, cell, 3, 7) - 0.5);
        sumCell += u * (spt::fragmentUniform(x, y, cell + 1, 3, 7) - 0.5);
        sumRepetition += u * (spt::fragmentUniform(x, y, cell, 4, 7) - 0.5);
      }
    }
  }
  double chiSquare = 0.0;
  for (int count : bins)
  {
    const double expected = n / 32.0;
    chiSquare += (count - expected) * (count - expected) / expected;
  }
  EXPECT_LT(chiSquare, 61.1);
  const double variance = sumSquares / n;
  EXPECT_NEAR(variance, 1.0 / 12.0, 0.002);
  for (double correlation : { sumPixel, sumCell, sumRepetition })
  {
    EXPECT_LT(std::abs(correlation / n / variance), 5.0 / std::sqrt(double(n)));
  }
  EXPECT_NE(spt::fragmentUniform(1, 2, 3, 4, 5), spt::fragmentUniform(1, 2, 3, 4, 6));
}
