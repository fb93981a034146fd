// spt::SamplePiecewiseLinear: the error bound, the number of nodes it takes,
// strictly increasing positions, jumps found to the double.
#include "sptPiecewiseLinearSampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace
{
/// The largest deviation (on the given scale) of the nodes' interpolant from f at n scalars.
double LargestDeviation(const spt::PiecewiseLinearNodes& nodes, const spt::ChannelFunction& f,
  double low, double high, int n = 100000, const spt::DeviationScale& scale = nullptr)
{
  std::vector<double> exact(nodes.Channels), approx(nodes.Channels);
  double largest = 0.0;
  for (int i = 0; i <= n; ++i)
  {
    const double s = low + (high - low) * i / n;
    f(s, exact.data());
    spt::InterpolateNodes(nodes, s, approx.data());
    for (int c = 0; c < nodes.Channels; ++c)
    {
      const double d = scale ? scale(approx[c]) - scale(exact[c]) : approx[c] - exact[c];
      largest = std::max(largest, std::abs(d));
    }
  }
  return largest;
}

bool StrictlyIncreasing(const std::vector<double>& x)
{
  for (std::size_t i = 1; i < x.size(); ++i)
  {
    if (!(x[i] > x[i - 1]))
    {
      return false;
    }
  }
  return true;
}
}

TEST(PiecewiseLinearSampling, QuadraticTakesTheNodesItsCurvatureAsks)
{
  // The chord of s^2 over a piece of width h misses by h^2 / 4 in the middle:
  // accepted at 3/4 of the tolerance, h = 1/32 for 1/1024 and 1/64 for 1/4096
  // (the count grows as 1 / sqrt(tolerance)).
  const spt::ChannelFunction square = [](double s, double* v) { v[0] = s * s; };
  spt::PiecewiseLinearSampling options;
  const spt::PiecewiseLinearNodes nodes =
    spt::SamplePiecewiseLinear(square, 1, { 0.0, 1.0 }, nullptr);
  EXPECT_EQ(nodes.Scalars.size(), 33u);
  EXPECT_TRUE(nodes.WithinTolerance);
  EXPECT_TRUE(StrictlyIncreasing(nodes.Scalars));
  const double deviation = LargestDeviation(nodes, square, 0.0, 1.0);
  EXPECT_LE(deviation, options.Tolerance);
  EXPECT_NEAR(deviation, 1.0 / (4 * 32 * 32), 1e-9); // the parabola's peak, sampled
  options.Tolerance = 1.0 / 4096.0;
  const spt::PiecewiseLinearNodes finer =
    spt::SamplePiecewiseLinear(square, 1, { 0.0, 1.0 }, nullptr, options);
  EXPECT_EQ(finer.Scalars.size(), 65u);
  EXPECT_LE(LargestDeviation(finer, square, 0.0, 1.0), options.Tolerance);
}

TEST(PiecewiseLinearSampling, BoundHoldsOnSmoothCurvesOfEveryChannel)
{
  // Three channels of different curvature, an oscillation included: the bound
  // holds on each, checked at 100,001 scalars, and the nodes are strictly increasing.
  const spt::ChannelFunction f = [](double s, double* v) {
    v[0] = 0.5 + 0.5 * std::sin(12.0 * s);
    v[1] = std::exp(-8.0 * (s - 0.3) * (s - 0.3));
    v[2] = std::sqrt(s + 1e-3);
  };
  const spt::PiecewiseLinearNodes nodes =
    spt::SamplePiecewiseLinear(f, 3, { 0.0, 0.25, 1.0 }, nullptr);
  EXPECT_TRUE(StrictlyIncreasing(nodes.Scalars));
  EXPECT_DOUBLE_EQ(nodes.Scalars.front(), 0.0);
  EXPECT_DOUBLE_EQ(nodes.Scalars.back(), 1.0);
  EXPECT_NE(std::find(nodes.Scalars.begin(), nodes.Scalars.end(), 0.25), nodes.Scalars.end());
  EXPECT_LE(LargestDeviation(nodes, f, 0.0, 1.0), 1.0 / 1024.0);
  EXPECT_LT(nodes.Scalars.size(), 400u);
}

TEST(PiecewiseLinearSampling, LinearPiecesKeepOnlyTheirBreakpoints)
{
  const spt::ChannelFunction tent = [](double s, double* v) {
    v[0] = s < 0.4 ? 2.0 * s : 0.8 - (s - 0.4);
  };
  const spt::PiecewiseLinearNodes nodes =
    spt::SamplePiecewiseLinear(tent, 1, { -1.0, 0.4, 2.0 }, nullptr);
  ASSERT_EQ(nodes.Scalars.size(), 3u);
  EXPECT_EQ(nodes.Scalars[1], 0.4);
  EXPECT_LT(nodes.LargestDeviation, 1e-15); // rounding only
}

TEST(PiecewiseLinearSampling, JumpsAreFoundToTheDouble)
{
  // A step at a scalar no bisection hits, and one just after a breakpoint
  // (VTK's Step colour space: the node keeps its own value, the next double
  // takes the next node's).
  const double at = 0.3137;
  const spt::ChannelFunction step = [at](double s, double* v) {
    v[0] = s < at ? 0.1 : (s <= 0.5 ? 0.9 : 0.4);
  };
  const double jump = spt::LocateJump(step, 1, 0.0, 0.45);
  EXPECT_EQ(jump, at);
  const spt::PiecewiseLinearNodes nodes =
    spt::SamplePiecewiseLinear(step, 1, { 0.0, jump, 0.5, 1.0 }, nullptr);
  EXPECT_TRUE(StrictlyIncreasing(nodes.Scalars));
  EXPECT_EQ(nodes.Scalars.size(), 6u); // 0, at-, at, 0.5, 0.5+, 1
  EXPECT_EQ(LargestDeviation(nodes, step, 0.0, 1.0), 0.0);
  const double inf = std::numeric_limits<double>::infinity();
  for (double s : { std::nextafter(at, -inf), at, 0.5, std::nextafter(0.5, inf) })
  {
    double exact, approx;
    step(s, &exact);
    spt::InterpolateNodes(nodes, s, &approx);
    EXPECT_EQ(approx, exact) << s;
  }
}

TEST(PiecewiseLinearSampling, DeviationIsMeasuredOnTheGivenScale)
{
  // Opacity approaching 1: within 1/1024 in a is far from it in extinction
  // -ln(1 - a); measured in extinction the sampler refines where a nears 1.
  const spt::ChannelFunction a = [](double s, double* v) { v[0] = 1.0 - 0.5 * std::exp(-8.0 * s); };
  const spt::DeviationScale extinction = [](double value) {
    return -std::log1p(-std::min(std::max(value, 0.0), 1.0 - 1e-6));
  };
  const spt::PiecewiseLinearNodes plain = spt::SamplePiecewiseLinear(a, 1, { 0.0, 1.0 }, nullptr);
  const spt::PiecewiseLinearNodes measured =
    spt::SamplePiecewiseLinear(a, 1, { 0.0, 1.0 }, extinction);
  EXPECT_GT(LargestDeviation(plain, a, 0.0, 1.0, 100000, extinction), 1.0 / 1024.0);
  EXPECT_LE(LargestDeviation(measured, a, 0.0, 1.0, 100000, extinction), 1.0 / 1024.0);
  EXPECT_LE(LargestDeviation(measured, a, 0.0, 1.0), 1.0 / 1024.0);
  EXPECT_GT(measured.Scalars.size(), plain.Scalars.size());
}

TEST(PiecewiseLinearSampling, NodeLimitIsReportedNotExceeded)
{
  const spt::ChannelFunction wild = [](double s, double* v) { v[0] = std::sin(1.0 / (s + 1e-4)); };
  spt::PiecewiseLinearSampling options;
  options.MaximumNodes = 64;
  const spt::PiecewiseLinearNodes nodes =
    spt::SamplePiecewiseLinear(wild, 1, { 0.0, 1.0 }, nullptr, options);
  EXPECT_FALSE(nodes.WithinTolerance);
  // The pieces still open when the limit is reached end with one node each,
  // at most one per level of bisection (fewer than 64 levels in double).
  EXPECT_GE(nodes.Scalars.size(), 64u);
  EXPECT_LE(nodes.Scalars.size(), 64u + 64u);
  EXPECT_TRUE(StrictlyIncreasing(nodes.Scalars));
}
