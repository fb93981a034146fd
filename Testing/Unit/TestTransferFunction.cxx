// spt::TransferFunction reads piecewise-linear functions as VTK does and
// integrates the extinction exactly.
#include "sptOpticalModel.h"
#include "sptTransferFunction.h"
#include "sptTransferFunctionTable.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>
#include <cmath>
#include <random>
#include <vector>

namespace
{
double SimpsonExtinction(const spt::TransferFunction& tf, double a, double b, int n = 100000)
{
  const double h = (b - a) / n;
  double sum = tf.Extinction(a) + tf.Extinction(b);
  for (int i = 1; i < n; ++i)
  {
    sum += (i % 2 ? 4.0 : 2.0) * tf.Extinction(a + i * h);
  }
  return sum * h / 3.0;
}
}

TEST(TransferFunction, MatchesVTKFunctionsNodeForNode)
{
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(2.0, 0.5);
  opacity->AddPoint(3.0, 0.1);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1.0, 0.0, 0.0);
  color->AddRGBPoint(3.0, 0.0, 0.0, 1.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetScalarOpacityUnitDistance(2.0);
  spt::TransferFunction tf;
  std::string error, warning;
  ASSERT_TRUE(tf.Build(property, error, warning)) << error;
  EXPECT_TRUE(warning.empty()) << warning;
  for (double s : { -1.0, 0.0, 0.7, 2.0, 2.5, 3.0, 4.0 })
  {
    EXPECT_NEAR(tf.Opacity(s), opacity->GetValue(s), 1e-12) << s;
    double rgb[3];
    color->GetColor(s, rgb);
    EXPECT_NEAR(tf.ColorAt(s)[0], rgb[0], 1e-12) << s;
    EXPECT_NEAR(tf.ColorAt(s)[2], rgb[2], 1e-12) << s;
  }
  EXPECT_NEAR(tf.Extinction(2.0), -std::log(0.5) / 2.0, 1e-12);
}

TEST(TransferFunction, CumulativeExtinctionIsTheExactIntegral)
{
  spt::TransferFunction tf;
  std::string error;
  ASSERT_TRUE(tf.Build({ { 0.0, 0.0 }, { 1.0, 0.9 }, { 1.5, 0.3 }, { 3.0, 0.3 } },
    { { 0.0, 1.0, 1.0, 1.0 } }, 0.25, true, error));
  for (double s : { 0.3, 1.0, 1.2, 2.9, 4.0 })
  {
    EXPECT_NEAR(tf.CumulativeExtinction(s) - tf.CumulativeExtinction(0.0),
      SimpsonExtinction(tf, 0.0, s), 1e-8)
      << s;
  }
}

TEST(TransferFunction, BreakpointsIncludeNodesAndClampCrossings)
{
  spt::TransferFunction tf;
  std::string error;
  // Opacity runs from 0.5 to 1.5: it crosses the clamp 1 - 1e-6 inside.
  ASSERT_TRUE(tf.Build({ { 0.0, 0.5 }, { 1.0, 1.5 } }, { { 0.5, 0.0, 0.0, 0.0 } }, 1.0, true, error));
  const auto& kinks = tf.Breakpoints();
  ASSERT_EQ(kinks.size(), 4u);
  EXPECT_DOUBLE_EQ(kinks[0], 0.0);
  EXPECT_NEAR(kinks[1], 0.5 - 1e-6, 1e-12); // 0.5 + s reaches 1 - 1e-6
  EXPECT_DOUBLE_EQ(kinks[2], 0.5);          // the colour node
  EXPECT_DOUBLE_EQ(kinks[3], 1.0);
  EXPECT_TRUE(std::isfinite(tf.Extinction(0.9)));
}

TEST(TransferFunction, StepsSingleNodesAndTransparentRanges)
{
  spt::TransferFunction step, single;
  std::string error;
  ASSERT_TRUE(step.Build({ { 0.0, 0.0 }, { 1.0, 0.0 }, { 1.0, 0.8 }, { 2.0, 0.8 } },
    { { 0.0, 1.0, 1.0, 1.0 } }, 1.0, true, error));
  EXPECT_EQ(step.Opacity(0.999), 0.0);
  EXPECT_NEAR(step.Opacity(1.001), 0.8, 1e-12);
  EXPECT_TRUE(step.IsTransparentOn(0.0, 0.99));
  EXPECT_FALSE(step.IsTransparentOn(0.5, 1.5));
  EXPECT_NEAR(step.CumulativeExtinction(2.0) - step.CumulativeExtinction(1.0),
    -std::log(0.2), 1e-9);

  ASSERT_TRUE(single.Build({ { 5.0, 0.4 } }, { { 5.0, 0.1, 0.2, 0.3 } }, 1.0, true, error));
  EXPECT_NEAR(single.Opacity(-100.0), 0.4, 1e-15);
  EXPECT_NEAR(single.Opacity(100.0), 0.4, 1e-15);
  EXPECT_NEAR(single.CumulativeExtinction(7.0) - single.CumulativeExtinction(5.0),
    -2.0 * std::log(0.6), 1e-12);
}

TEST(TransferFunction, RejectsWhatCannotBeRendered)
{
  spt::TransferFunction tf;
  std::string error;
  EXPECT_FALSE(tf.Build({}, { { 0.0, 1.0, 1.0, 1.0 } }, 1.0, true, error));
  EXPECT_NE(error.find("no nodes"), std::string::npos);
  EXPECT_FALSE(tf.Build({ { 0.0, 0.5 } }, { { 0.0, 1.0, 1.0, 1.0 } }, 0.0, true, error));
  EXPECT_NE(error.find("unit distance"), std::string::npos);
  EXPECT_FALSE(tf.Build({ { 0.0, NAN } }, { { 0.0, 1.0, 1.0, 1.0 } }, 1.0, true, error));
  EXPECT_NE(error.find("finite"), std::string::npos);
}

TEST(TransferFunctionTable, SampledDepthIsTheNearestParticle)
{
  // Opacity ramp over s in [0, 1], a segment with s going 0 -> 1 (and back):
  // the sampled fraction w must follow P(w* <= x) = 1 - exp(-tau(0, x)),
  // tested by Kolmogorov-Smirnov over 20000 fragments (fixed seed; 99.9 %
  // critical value 1.95 / sqrt(n)). Particles must exist with probability
  // 1 - exp(-tau_seg) (5 standard errors).
  spt::TransferFunction tf;
  std::string error;
  ASSERT_TRUE(tf.Build({ { 0.0, 0.05 }, { 0.5, 0.0 }, { 0.6, 0.0 }, { 1.0, 0.9 } },
    { { 0.0, 1.0, 1.0, 1.0 } }, 0.5, true, error));
  const spt::TransferFunctionTable table = spt::BuildTransferFunctionTable(tf, 0.0, 1.0, 4096);
  const double length = 0.8;
  for (bool forward : { true, false })
  {
    const double sFront = forward ? 0.0 : 1.0, sBack = forward ? 1.0 : 0.0;
    auto tauTo = [&](double x) { // exact optical depth from the front to fraction x
      const double s = sFront + x * (sBack - sFront);
      return length * (tf.CumulativeExtinction(s) - tf.CumulativeExtinction(sFront)) /
        (sBack - sFront);
    };
    const double tauSegment = tauTo(1.0);
    std::mt19937 random(4242);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::vector<double> fractions;
    const int n = 20000;
    for (int i = 0; i < n; ++i)
    {
      double w;
      if (spt::SampleParticleFraction(table, length, sFront, sBack, uniform(random), w))
      {
        fractions.push_back(w);
      }
    }
    const double expected = 1.0 - std::exp(-tauSegment);
    EXPECT_NEAR(double(fractions.size()) / n, expected, 5.0 * std::sqrt(expected * (1 - expected) / n));
    std::sort(fractions.begin(), fractions.end());
    double ks = 0.0;
    for (std::size_t i = 0; i < fractions.size(); ++i)
    {
      const double cdf = (1.0 - std::exp(-tauTo(fractions[i]))) / expected;
      ks = std::max({ ks, std::abs(cdf - double(i) / fractions.size()),
        std::abs(cdf - double(i + 1) / fractions.size()) });
    }
    EXPECT_LT(ks, 1.95 / std::sqrt(double(fractions.size()))) << (forward ? "forward" : "backward");
    // No particle lies where the opacity is zero (s in (0.5, 0.6)).
    for (double w : fractions)
    {
      const double s = sFront + w * (sBack - sFront);
      EXPECT_FALSE(s > 0.5 + 1e-3 && s < 0.6 - 1e-3) << "particle at s = " << s;
    }
  }
}

TEST(TransferFunction, GrayColourAndNonLinearNodesAreRead)
{
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.2, 0.3, 0.0); // midpoint 0.3: sampled as VTK evaluates it
  opacity->AddPoint(1.0, 0.6);
  vtkNew<vtkPiecewiseFunction> gray;
  gray->AddPoint(0.0, 0.25);
  gray->AddPoint(1.0, 0.75);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(gray);
  spt::TransferFunction tf;
  std::string error, warning;
  ASSERT_TRUE(tf.Build(property, error, warning)) << error;
  EXPECT_TRUE(warning.empty()) << warning;
  const auto c = tf.ColorAt(0.5);
  EXPECT_NEAR(c[0], 0.5, 1e-12);
  EXPECT_NEAR(c[1], 0.5, 1e-12);
  EXPECT_NEAR(c[2], 0.5, 1e-12);
  // The midpoint's kink is a node: there the opacity is the nodes' mean.
  EXPECT_NEAR(tf.Opacity(0.3), 0.4, 1e-12);
  EXPECT_NEAR(tf.Opacity(0.15), opacity->GetValue(0.15), 1e-12);
}

TEST(TransferFunctionTable, FloatOpticalDepthHasNoJumpThroughTheLimitSwitch)
{
  // The shader's arithmetic: S and sigma read from the float table, the
  // segment's scalars in float, s_b - s_f = 10^-k down to 1e-12 and 0 around
  // s = 0.5. The optical depth must stay within 1e-3 (relative) of the exact
  // one from the transfer function on both sides of LimitSwitchWidth: S's
  // float rounding (~6e-8 S) would cost 2.5 % at ds = 1e-6 if the quotient
  // were used there (it was, with the switch at 1e-3 of an entry).
  spt::TransferFunction tf;
  std::string error;
  ASSERT_TRUE(tf.Build({ { 0.0, 0.0 }, { 1.0, 0.9 } }, { { 0.0, 1.0, 1.0, 1.0 } }, 0.5, true, error));
  const spt::TransferFunctionTable table = spt::BuildTransferFunctionTable(tf, 0.0, 1.0, 4096);
  const float width = static_cast<float>(spt::LimitSwitchWidth(table));
  for (int k = 1; k <= 13; ++k)
  {
    const double step = k == 13 ? 0.0 : std::pow(10.0, -k);
    const float sFront = 0.5f, sBack = static_cast<float>(0.5 + step);
    const float tau = spt::segmentOpticalDepth<float>(1.0f, sFront, sBack, 0.0f,
      static_cast<float>(spt::TableCumulativeDifference(table, sFront, sBack)),
      static_cast<float>(spt::TableLimitExtinction(table, 0.5 * (double(sFront) + double(sBack)))),
      width);
    const double ds = double(sBack) - double(sFront);
    const double exact = ds > 0.0
      ? (tf.CumulativeExtinction(sBack) - tf.CumulativeExtinction(sFront)) / ds
      : tf.Extinction(sFront);
    EXPECT_NEAR(tau / exact, 1.0, 1e-3) << "s_b - s_f = " << step;
  }
}

TEST(TransferFunctionTable, ParticleDepthIsContinuousThroughTheLimitSwitch)
{
  // w* on both sides of the switch (ds just above and just below one entry)
  // for the same u: the two rules (inverse of S, tau* / tau) must agree to
  // within the table's resolution.
  spt::TransferFunction tf;
  std::string error;
  ASSERT_TRUE(tf.Build({ { 0.0, 0.0 }, { 1.0, 0.9 } }, { { 0.0, 1.0, 1.0, 1.0 } }, 0.5, true, error));
  const spt::TransferFunctionTable table = spt::BuildTransferFunctionTable(tf, 0.0, 1.0, 4096);
  const double width = spt::LimitSwitchWidth(table);
  for (double u : { 0.05, 0.3, 0.6 })
  {
    double above = -1.0, below = -1.0;
    ASSERT_TRUE(spt::SampleParticleFraction(table, 1.0, 0.5, 0.5 + 1.001 * width, u, above));
    ASSERT_TRUE(spt::SampleParticleFraction(table, 1.0, 0.5, 0.5 + 0.999 * width, u, below));
    EXPECT_NEAR(above, below, 2e-3) << "u = " << u;
  }
}

TEST(TransferFunctionTable, LimitJoinsTheQuotientAtTheSwitchForANarrowPeak)
{
  // A peak 2e-5 wide (narrower than an entry, 1/4095), 0.3 of an entry past
  // entry 2048: on both sides of the switch the optical depth of a segment
  // around it must agree (the limit's sigma is S's own slope over one
  // switch width; sigma sampled at the entries missed half the peak: 2x).
  const double h = 1.0 / 4095.0, centre = 2048.3 * h, w = 1e-5;
  spt::TransferFunction tf;
  std::string error;
  ASSERT_TRUE(tf.Build({ { 0.0, 0.0 }, { centre - w, 0.0 }, { centre, 0.9 }, { centre + w, 0.0 },
                         { 1.0, 0.0 } },
    { { 0.0, 1.0, 1.0, 1.0 } }, 1e-3, true, error));
  const spt::TransferFunctionTable table = spt::BuildTransferFunctionTable(tf, 0.0, 1.0, 4096);
  const double width = spt::LimitSwitchWidth(table);
  auto tau = [&](double ds) {
    const double sFront = centre - 0.5 * ds, sBack = centre + 0.5 * ds;
    return spt::segmentOpticalDepth(1.0, sFront, sBack, 0.0,
      spt::TableCumulativeDifference(table, sFront, sBack),
      spt::TableLimitExtinction(table, 0.5 * (sFront + sBack)), width);
  };
  const double below = tau(0.999 * width), above = tau(1.001 * width);
  EXPECT_GT(above, 0.0);
  EXPECT_NEAR(below / above, 1.0, 0.01);
}

TEST(TransferFunctionTable, FaintRangeAfterAnOpaqueOneKeepsItsOpticalDepth)
{
  // Opacity 1 on [0, 0.1], then 1e-3: past 0.1, S is large and its steps
  // tiny, below a float's resolution of S. Differences formed from S's high
  // floats alone were off by 2.4 % at s = 0.6 (and the limit by 100 % at the
  // table's end); formed from the parts, they must hold to 1e-4 for segments
  // of 0.5 to 10 entries, and the limit too.
  spt::TransferFunction tf;
  std::string error;
  ASSERT_TRUE(tf.Build({ { 0.0, 1.0 }, { 0.1, 1.0 }, { 0.1001, 1e-3 }, { 1.0, 1e-3 } },
    { { 0.0, 1.0, 1.0, 1.0 } }, 1.0, true, error));
  const spt::TransferFunctionTable table = spt::BuildTransferFunctionTable(tf, 0.0, 1.0, 4096);
  const double h = spt::LimitSwitchWidth(table);
  for (double s : { 0.6, 0.999 })
  {
    for (double entries : { 0.5, 1.5, 10.0 })
    {
      const double a = s - entries * h, b = s;
      const double exact = tf.CumulativeExtinction(b) - tf.CumulativeExtinction(a);
      const float difference = static_cast<float>(spt::TableCumulativeDifference(table, a, b));
      EXPECT_NEAR(difference / exact, 1.0, 1e-4) << "s = " << s << ", " << entries << " entries";
    }
    EXPECT_NEAR(spt::TableLimitExtinction(table, s) / tf.Extinction(s), 1.0, 1e-4) << "s = " << s;
  }
}

TEST(TransferFunctionTable, GuidedInverseIsTheBinarySearchsResult)
{
  // The shader inverts S through a guide table (a few entries searched, not
  // all 4096); for every float target it must end on the same entry as the
  // full binary search, hence give the same scalar to the bit: at every
  // entry's S and its float neighbours, at the guide's cell boundaries, in
  // zero-opacity plateaus (S flat: the near end in both directions), below
  // 0 and above the table's end, and at random.
  struct Case
  {
    std::vector<std::array<double, 2>> Opacity;
    double Unit;
  };
  const std::vector<Case> cases = {
    { { { 0.0, 0.0 }, { 1.0, 0.8 } }, 0.13 },                                     // a ramp (spx's)
    { { { 0.0, 0.7 }, { 0.3, 0.7 }, { 0.3, 0.0 }, { 0.6, 0.0 }, { 0.6, 0.9 }, { 1.0, 0.2 } },
      0.3 },                                                                       // a gap, steps
    { { { 0.0, 0.0 }, { 0.9, 0.0 }, { 0.95, 1.0 }, { 1.0, 0.0 } }, 1e-6 },       // stiff, mostly empty
    { { { 0.0, 1.0 }, { 0.1, 1.0 }, { 0.1001, 1e-3 }, { 1.0, 1e-3 } }, 1.0 },    // faint after opaque
    { { { 0.0, 0.0 }, { 1.0, 0.0 } }, 1.0 },                                     // all transparent
  };
  std::mt19937 random(14);
  for (std::size_t c = 0; c < cases.size(); ++c)
  {
    spt::TransferFunction tf;
    std::string error;
    ASSERT_TRUE(tf.Build(cases[c].Opacity, { { 0.0, 1.0, 1.0, 1.0 } }, cases[c].Unit, true, error))
      << error;
    const spt::TransferFunctionTable table = spt::BuildTransferFunctionTable(tf, 0.0, 1.0, 4096);
    ASSERT_EQ(table.Guide.size(), 2u * table.Size);
    std::vector<float> targets = { 0.0f, -1.0f, -1e-30f, 1e30f,
      std::numeric_limits<float>::infinity() };
    const float top = table.Extinction[4 * (table.Size - 1)];
    for (int i = 0; i < table.Size; ++i)
    {
      const float s = table.Extinction[4 * i];
      targets.push_back(s);
      targets.push_back(std::nextafter(s, -1e30f));
      targets.push_back(std::nextafter(s, 1e30f));
    }
    if (table.GuideScale > 0.0f)
    {
      for (int j = 0; j <= table.Size; ++j)
      {
        const float b = static_cast<float>(j / double(table.GuideScale));
        targets.push_back(b);
        targets.push_back(std::nextafter(b, -1e30f));
        targets.push_back(std::nextafter(b, 1e30f));
      }
    }
    std::uniform_real_distribution<float> uniform(-0.01f * top, 1.01f * top);
    for (int k = 0; k < 20000; ++k)
    {
      targets.push_back(uniform(random));
    }
    int longest = 0;
    for (float target : targets)
    {
      for (bool increasing : { true, false })
      {
        const double full = spt::TableInverseCumulative(table, target, increasing);
        const double guided = spt::TableGuidedInverseCumulative(table, target, increasing);
        ASSERT_EQ(full, guided) << "case " << c << ", target " << target
                                << (increasing ? " upwards" : " downwards");
      }
      const int cell = spt::TableGuideCell(table, target);
      longest = std::max(longest,
        static_cast<int>(table.Guide[2 * cell + 1] - table.Guide[2 * cell]));
    }
    std::printf("case %zu: longest guide range %d entries\n", c, longest);
  }
}

TEST(TransferFunctionTable, SegmentOpticalDepthReadsOnePairAndGivesTheSameValue)
{
  // The shader reads the table at one pair of scalars for tau_seg, whichever
  // branch applies; the value must be segmentOpticalDepth's with
  // TableCumulativeDifference and TableLimitExtinction to the bit, and S at
  // the front TableCumulative's where the quotient applies: across the
  // switch, for ds of either sign, at the table's ends and outside them.
  spt::TransferFunction tf;
  std::string error;
  ASSERT_TRUE(tf.Build({ { 0.0, 0.7 }, { 0.3, 0.7 }, { 0.3, 0.0 }, { 0.6, 0.0 }, { 0.6, 0.9 },
                         { 1.0, 0.2 } },
    { { 0.0, 1.0, 1.0, 1.0 } }, 0.3, true, error));
  const spt::TransferFunctionTable table = spt::BuildTransferFunctionTable(tf, 0.0, 1.0, 4096);
  const double width = spt::LimitSwitchWidth(table);
  std::mt19937 random(14);
  std::uniform_real_distribution<double> scalar(-0.01, 1.01);
  std::uniform_real_distribution<double> exponent(-14.0, 0.0);
  int limits = 0, quotients = 0;
  for (int k = 0; k < 200000; ++k)
  {
    const double sFront = k % 97 == 0 ? -0.5 : k % 89 == 0 ? 1.5 : scalar(random);
    const double step = (k % 2 ? 1.0 : -1.0) * (k % 3 == 0 ? width * (1.0 + 1e-3 * (k % 5 - 2))
                                                            : std::pow(10.0, exponent(random)));
    const double sBack = sFront + step;
    const double length = 0.7;
    double cumulativeFront;
    const double tau =
      spt::TableSegmentOpticalDepth(table, length, sFront, sBack, cumulativeFront);
    const double expected = spt::segmentOpticalDepth(length, sFront, sBack, 0.0,
      spt::TableCumulativeDifference(table, sFront, sBack),
      spt::TableLimitExtinction(table, 0.5 * (sFront + sBack)), width);
    ASSERT_EQ(tau, expected) << sFront << " -> " << sBack;
    if (std::abs(sBack - sFront) > width)
    {
      ASSERT_EQ(cumulativeFront, spt::TableCumulative(table, sFront)) << sFront;
      ++quotients;
    }
    else
    {
      ++limits;
    }
  }
  EXPECT_GT(limits, 1000);
  EXPECT_GT(quotients, 1000);
}
