// A transfer function as one linear opacity and colour per interval
// (sptLinearTransferTable.h) against the function it was built from.
#include "sptLinearTransferTable.h"
#include "sptOpticalModel.h"
#include "sptTransferFunction.h"

#include <gtest/gtest.h>

#include <random>

namespace
{
/// Random nodes on [0, 1] with a step (two opacity nodes at one scalar), a
/// zero-opacity gap and an opacity at the clamp.
spt::TransferFunction RandomTransfer(std::mt19937& random, bool clamping)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::array<double, 2>> opacity;
  std::vector<std::array<double, 4>> color;
  for (int n = 0; n <= 6; ++n)
  {
    const double s = n / 6.0;
    opacity.push_back({ s, n == 2 || n == 3 ? 0.0 : (n == 5 ? 1.0 : unit(random)) });
    color.push_back({ s + 0.05 * unit(random), unit(random), unit(random), unit(random) });
  }
  opacity.push_back({ 4.0 / 6.0, 0.02 }); // a step at 4/6
  std::stable_sort(opacity.begin(), opacity.end(),
    [](const std::array<double, 2>& x, const std::array<double, 2>& y) { return x[0] < y[0]; });
  spt::TransferFunction tf;
  std::string error;
  EXPECT_TRUE(tf.Build(opacity, color, 0.3, clamping, error)) << error;
  return tf;
}
}

TEST(LinearTransferTable, IntervalsReproduceTheFunction)
{
  std::mt19937 random(41);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (bool clamping : { true, false })
  {
    const spt::TransferFunction tf = RandomTransfer(random, clamping);
    spt::LinearTransferTable table;
    table.Build(tf);
    EXPECT_DOUBLE_EQ(table.GetInverseUnitDistance(), 1.0 / 0.3);
    for (int i = 0; i < 5000; ++i)
    {
      const double s = -0.5 + 2.0 * unit(random);
      const spt::LinearTransferTable::Interval& interval = table[table.Locate(s)];
      const double a = std::min(
        std::max(interval.Opacity + interval.OpacitySlope * (s - interval.Middle), 0.0),
        spt::MaximumUnitOpacity);
      EXPECT_NEAR(a, tf.Opacity(s), 1e-14) << "s " << s;
      EXPECT_EQ(interval.Transparent, tf.Opacity(s) <= 0.0) << "s " << s;
      const spt::TransferFunction::Color c = tf.ColorAt(s);
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_NEAR(interval.Color[k] + interval.ColorSlope[k] * (s - interval.Middle), c[k], 1e-14);
      }
    }
    // At a breakpoint, the interval on its right (a step's upper value).
    for (double kink : tf.Breakpoints())
    {
      EXPECT_EQ(table[table.Locate(kink)].OpacityAtStart, tf.Opacity(kink));
    }
  }
}

TEST(LinearTransferTable, TransparencyAgreesWithTheTransferFunction)
{
  // Ranges with random ends, ends at breakpoints, and empty ranges.
  std::mt19937 random(43);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int transparent = 0, opaque = 0;
  for (bool clamping : { true, false })
  {
    const spt::TransferFunction tf = RandomTransfer(random, clamping);
    spt::LinearTransferTable table;
    table.Build(tf);
    const std::vector<double>& kinks = tf.Breakpoints();
    auto pick = [&]() {
      const double u = unit(random);
      return u < 0.4 ? kinks[static_cast<std::size_t>(unit(random) * kinks.size())]
                     : -0.2 + 1.4 * unit(random);
    };
    for (int i = 0; i < 20000; ++i)
    {
      const double s0 = pick();
      const double s1 = unit(random) < 0.1 ? s0 : pick();
      const bool expected = tf.IsTransparentOn(s0, s1);
      EXPECT_EQ(table.IsTransparentOn(s0, s1), expected) << s0 << " .. " << s1;
      (expected ? transparent : opaque) += 1;
    }
  }
  EXPECT_GT(transparent, 1000); // both answers are exercised
  EXPECT_GT(opaque, 1000);
}
