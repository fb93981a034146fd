// The track-length estimator's parts (docs/model.md section 7, sptTrackLength.h):
// the cumulative colour G_c against quadrature, the segment's track from the
// tables, the clip at the nearest particle, the image where sum X_1 = 0, and
// a simulation on rays of two overlapping volumes: consistency, and the
// variance against plain and against the analytic-coverage ratio estimator.
#include "sptEstimator.h"
#include "sptOpticalModel.h"
#include "sptRandom.h"
#include "sptTrackLength.h"
#include "sptTransferFunction.h"
#include "sptTransferFunctionTable.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace
{
/// Integral of c sigma over [a, b] by composite Simpson (n even).
std::array<double, 3> SimpsonColor(const spt::TransferFunction& tf, double a, double b, int n = 200000)
{
  const double h = (b - a) / n;
  std::array<double, 3> sum{ 0.0, 0.0, 0.0 };
  for (int i = 0; i <= n; ++i)
  {
    const double s = a + i * h;
    const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    const spt::TransferFunction::Color c = tf.ColorAt(s);
    const double sigma = tf.Extinction(s);
    for (int k = 0; k < 3; ++k)
    {
      sum[k] += weight * c[k] * sigma;
    }
  }
  for (double& v : sum)
  {
    v *= h / 3.0;
  }
  return sum;
}

spt::TransferFunction MakeTransferFunction(int which)
{
  spt::TransferFunction tf;
  std::string error;
  if (which == 0)
  {
    EXPECT_TRUE(tf.Build({ { 0.0, 0.0 }, { 0.4, 0.6 }, { 0.7, 0.1 }, { 1.0, 0.8 } },
      { { 0.0, 1.0, 0.1, 0.0 }, { 0.5, 0.9, 0.9, 0.2 }, { 1.0, 0.1, 1.0, 0.3 } }, 0.5, true,
      error));
  }
  else
  {
    EXPECT_TRUE(tf.Build({ { 0.0, 0.3 }, { 0.5, 0.0 }, { 0.6, 0.0 }, { 1.0, 0.5 } },
      { { 0.0, 0.1, 0.2, 1.0 }, { 1.0, 0.8, 0.0, 0.6 } }, 0.4, true, error));
  }
  return tf;
}
}

TEST(TrackLength, FractionWeightedExtinctionIsTheIntegral)
{
  // Against Simpson in a (the integrand w * -ln(1 - a(w)) is smooth away from
  // a = 1), through the series' switch and near the clamp.
  for (auto ends : std::vector<std::array<double, 2>>{ { 0.0, 0.5 }, { 0.5, 0.0 }, { 0.2, 0.2 },
         { 0.3, 0.3 + 1e-9 }, { 0.3, 0.3 + 5e-3 }, { 0.3, 0.3 + 8e-3 }, { 0.3, 0.3 + 1.2e-2 }, { 0.3, 0.3 + 0.034 }, { 0.3, 0.36 },
         { 0.9, 0.99 }, { 0.999, 0.9 }, { 0.0, 1e-4 }, { 0.0, 0.0 } })
  {
    const double a0 = ends[0], a1 = ends[1];
    const int n = 20000;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i)
    {
      const double w = double(i) / n;
      const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      sum += weight * w * -std::log1p(-(a0 + (a1 - a0) * w));
    }
    sum /= 3.0 * n;
    const double value = spt::fractionWeightedExtinctionOfLinearOpacity(a0, a1);
    EXPECT_NEAR(value, sum, 1e-12 + 1e-10 * std::abs(sum)) << a0 << " -> " << a1;
  }
  // Continuous through the series' switch: da = 0.05 (1 - a0 - da / 2).
  const double width = 0.05 * 0.7 / (1.0 + 0.025);
  const double below = spt::fractionWeightedExtinctionOfLinearOpacity(0.3, 0.3 + width * (1 - 1e-14));
  const double above = spt::fractionWeightedExtinctionOfLinearOpacity(0.3, 0.3 + width * (1 + 1e-14));
  EXPECT_NEAR(below, above, 1e-13);
}

TEST(TrackLength, CumulativeColorIsTheExactIntegral)
{
  for (int which : { 0, 1 })
  {
    const spt::TransferFunction tf = MakeTransferFunction(which);
    const spt::TransferFunction::Color origin = tf.CumulativeColor(0.0);
    for (double s : { 0.1, 0.4, 0.55, 0.65, 0.93, 1.0 })
    {
      const std::array<double, 3> simpson = SimpsonColor(tf, 0.0, s);
      const spt::TransferFunction::Color g = tf.CumulativeColor(s);
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_NEAR(g[c] - origin[c], simpson[c], 1e-8) << "tf " << which << ", s " << s;
      }
    }
    // Outside the nodes: c and sigma constant (clamping), as for S.
    const spt::TransferFunction::Color top = tf.CumulativeColor(1.0);
    const spt::TransferFunction::Color beyond = tf.CumulativeColor(1.5);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(beyond[c] - top[c], 0.5 * tf.Extinction(1.0) * tf.ColorAt(1.0)[c], 1e-12);
    }
    // A white colour map gives S back.
    spt::TransferFunction white;
    std::string error;
    ASSERT_TRUE(white.Build({ { 0.0, 0.0 }, { 0.4, 0.6 }, { 0.7, 0.1 }, { 1.0, 0.8 } },
      { { 0.0, 1.0, 1.0, 1.0 } }, 0.5, true, error));
    EXPECT_NEAR(white.CumulativeColor(0.8)[1] - white.CumulativeColor(0.2)[1],
      white.CumulativeExtinction(0.8) - white.CumulativeExtinction(0.2), 1e-13);
  }
}

TEST(TrackLength, SegmentTrackFromTheTablesIsExact)
{
  const spt::TransferFunction tf = MakeTransferFunction(0);
  spt::TransferFunctionTable table = spt::BuildTransferFunctionTable(tf, 0.0, 1.0, 4096);
  spt::BuildColorCumulativeTable(tf, table);
  const double length = 0.3;
  for (auto ends : std::vector<std::array<double, 2>>{
         { 0.1, 0.9 }, { 0.9, 0.1 }, { 0.45, 0.5 }, { 0.2, 0.21 }, { 0.0, 1.0 } })
  {
    const double sf = ends[0], sb = ends[1];
    double track[4];
    spt::TableSegmentTrack(table, length, sf, sb, track);
    const spt::TransferFunction::Color gf = tf.CumulativeColor(sf), gb = tf.CumulativeColor(sb);
    for (int c = 0; c < 3; ++c)
    {
      const double exact = length * (gb[c] - gf[c]) / (sb - sf);
      EXPECT_NEAR(track[c], exact, 1e-6 * (1.0 + exact)) << sf << " -> " << sb << ", channel " << c;
    }
    double front;
    EXPECT_EQ(track[3], spt::TableSegmentOpticalDepth(table, length, sf, sb, front));
  }
  // Through the small-ds limit's switch: no jump, and the limit's value is
  // L sigma(s) c(s) at a constant scalar.
  const double s = 0.37, h = spt::LimitSwitchWidth(table);
  double inside[4], outside[4], constant[4];
  spt::TableSegmentTrack(table, length, s, s + h * (1 - 1e-6), inside);
  spt::TableSegmentTrack(table, length, s, s + h * (1 + 1e-6), outside);
  spt::TableSegmentTrack(table, length, s, s, constant);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(inside[c], outside[c], 1e-6 * outside[c]) << c;
    const double expected = length * tf.Extinction(s) * tf.ColorAt(s)[c];
    EXPECT_NEAR(constant[c], expected, 1e-4 * expected) << c;
  }
}

TEST(TrackLength, ClipAtTheNearestParticle)
{
  double length, sEnd;
  spt::trackClip(1.0, 3.0, 2.5, 0.2, 0.6, length, sEnd);
  EXPECT_DOUBLE_EQ(length, 1.5);
  EXPECT_DOUBLE_EQ(sEnd, 0.5);
  spt::trackClip(1.0, 3.0, 0.5, 0.2, 0.6, length, sEnd); // particle in front: nothing
  EXPECT_EQ(length, 0.0);
  EXPECT_DOUBLE_EQ(sEnd, 0.2);
  spt::trackClip(1.0, 3.0, 1e30, 0.2, 0.6, length, sEnd); // no particle: the whole segment
  EXPECT_DOUBLE_EQ(length, 2.0);
  EXPECT_DOUBLE_EQ(sEnd, 0.6);
}

TEST(TrackLength, ImageWhereNoTrackOrNoCoverage)
{
  const float coverage[4] = { 0.2f, 0.1f, 0.05f, 0.4f }; // tau 0.4, mean colour (0.5, 0.25, 0.125)
  const float track[4] = { 0.6f, 0.3f, 0.0f, 1.2f };
  float out[4];
  spt::trackLengthEstimate(track, coverage, out);
  const float alpha = 1.0f - std::exp(-0.4f);
  EXPECT_NEAR(out[3], alpha, 1e-6f);
  EXPECT_NEAR(out[0], alpha * 0.5f, 1e-6f);
  EXPECT_NEAR(out[1], alpha * 0.25f, 1e-6f);
  // sum X_1 = 0 but 1 - T > 0: the coverage pass's mean colour.
  const float none[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
  spt::trackLengthEstimate(none, coverage, out);
  EXPECT_NEAR(out[0], alpha * 0.5f, 1e-6f);
  EXPECT_NEAR(out[2], alpha * 0.125f, 1e-6f);
  // 1 - T = 0: nothing.
  spt::trackLengthEstimate(track, none, out);
  for (float v : out)
  {
    EXPECT_EQ(v, 0.0f);
  }
}

namespace
{
/// One segment of one volume along a ray.
struct Segment
{
  int Volume;
  double TIn, TOut, SFront, SBack;
};

/// A ray through two overlapping volumes: volume 0 over t in [0, 1] in 6
/// cells, volume 1 over [0.35, 1.4] in 5, linear scalars continuous across
/// cells (a conforming mesh), random per pixel.
std::vector<Segment> MakeRay(std::uint32_t pixel)
{
  std::vector<Segment> ray;
  const double starts[2] = { 0.0, 0.35 }, ends[2] = { 1.0, 1.4 };
  const int cells[2] = { 6, 5 };
  for (int v = 0; v < 2; ++v)
  {
    double s = spt::uniformFromHash(spt::hashPCG4D({ pixel, 99u, std::uint32_t(v), 1u })[0]);
    for (int i = 0; i < cells[v]; ++i)
    {
      const auto h = spt::hashPCG4D({ pixel, std::uint32_t(i), std::uint32_t(v), 2u });
      const double next = spt::uniformFromHash(h[0]);
      const double t0 = starts[v] + (ends[v] - starts[v]) * i / cells[v];
      const double t1 = starts[v] + (ends[v] - starts[v]) * (i + 1) / cells[v];
      ray.push_back({ v, t0, t1, s, next });
      s = next;
    }
  }
  return ray;
}

/// The exact pixel, channel by channel, by quadrature along t (fine steps).
std::array<double, 3> ExactPixel(const std::vector<Segment>& ray, const spt::TransferFunction tf[2])
{
  std::array<double, 3> pixel{ 0.0, 0.0, 0.0 };
  double tau = 0.0;
  const int steps = 20000;
  const double dt = 1.4 / steps;
  for (int k = 0; k < steps; ++k)
  {
    const double t = (k + 0.5) * dt;
    double sigma = 0.0;
    std::array<double, 3> emission{ 0.0, 0.0, 0.0 };
    for (const Segment& seg : ray)
    {
      if (t >= seg.TIn && t < seg.TOut)
      {
        const double s = seg.SFront + (t - seg.TIn) / (seg.TOut - seg.TIn) * (seg.SBack - seg.SFront);
        const double sg = tf[seg.Volume].Extinction(s);
        sigma += sg;
        for (int c = 0; c < 3; ++c)
        {
          emission[c] += sg * tf[seg.Volume].ColorAt(s)[c];
        }
      }
    }
    // Exact within the step for piecewise-constant sigma.
    const double attenuation = std::exp(-tau) * (sigma > 0 ? -std::expm1(-sigma * dt) / sigma : dt);
    for (int c = 0; c < 3; ++c)
    {
      pixel[c] += emission[c] * attenuation;
    }
    tau += sigma * dt;
  }
  return pixel;
}

struct Estimates
{
  std::array<double, 3> Plain, Ratio, Track;
};

/// LR repetitions on one ray: plain (independent numbers, mean particle
/// colour), today's default (stratified, particle colour over count times
/// analytic coverage), track length (stratified, sum X_c over sum X_1 times
/// analytic coverage).
Estimates Estimate(const std::vector<Segment>& ray, const spt::TransferFunction tf[2],
  const spt::TransferFunctionTable table[2], std::uint32_t pixel, int repetitions,
  std::uint32_t seed)
{
  float coverage[4] = { 0, 0, 0, 0 };
  for (const Segment& seg : ray)
  {
    double front;
    const double tau = spt::TableSegmentOpticalDepth(
      table[seg.Volume], seg.TOut - seg.TIn, seg.SFront, seg.SBack, front);
    const spt::TransferFunction::Color c = tf[seg.Volume].ColorAt(0.5 * (seg.SFront + seg.SBack));
    for (int k = 0; k < 3; ++k)
    {
      coverage[k] += float(tau * c[k]);
    }
    coverage[3] += float(tau);
  }
  float particles[4] = { 0, 0, 0, 0 }, independent[4] = { 0, 0, 0, 0 }, track[4] = { 0, 0, 0, 0 };
  for (int r = 0; r < repetitions; ++r)
  {
    for (bool stratified : { false, true })
    {
      double tStar = 1e30, sStar = 0.0;
      int volume = -1;
      for (std::size_t i = 0; i < ray.size(); ++i)
      {
        const Segment& seg = ray[i];
        const auto cell = static_cast<std::uint32_t>(i);
        const float u = stratified ? spt::stratifiedUniform(pixel, 0, cell, r, seed)
                                   : spt::fragmentUniform(pixel, 0, cell, r, seed);
        double w;
        if (spt::SampleParticleFraction(
              table[seg.Volume], seg.TOut - seg.TIn, seg.SFront, seg.SBack, u, w))
        {
          const double t = seg.TIn + w * (seg.TOut - seg.TIn);
          if (t < tStar)
          {
            tStar = t;
            sStar = seg.SFront + w * (seg.SBack - seg.SFront);
            volume = seg.Volume;
          }
        }
      }
      float* sum = stratified ? particles : independent;
      if (volume >= 0)
      {
        const spt::TransferFunction::Color c = tf[volume].ColorAt(sStar);
        for (int k = 0; k < 3; ++k)
        {
          sum[k] += float(c[k]);
        }
        sum[3] += 1.0f;
      }
      if (stratified)
      {
        for (const Segment& seg : ray)
        {
          double length, sEnd, x[4];
          spt::trackClip(seg.TIn, seg.TOut, tStar, seg.SFront, seg.SBack, length, sEnd);
          if (length > 0.0)
          {
            spt::TableSegmentTrack(table[seg.Volume], length, seg.SFront, sEnd, x);
            for (int k = 0; k < 4; ++k)
            {
              track[k] += float(x[k]);
            }
          }
        }
      }
    }
  }
  Estimates e;
  float ratio[4], tracked[4];
  spt::coverageRatioEstimate(particles, coverage, ratio);
  spt::trackLengthEstimate(track, coverage, tracked);
  for (int k = 0; k < 3; ++k)
  {
    e.Plain[k] = independent[k] / repetitions;
    e.Ratio[k] = ratio[k];
    e.Track[k] = tracked[k];
  }
  return e;
}
}

TEST(TrackLength, SimulationOnRaysIsConsistentAndHasLessVariance)
{
  // 200 rays through two overlapping volumes with their own colour maps (the
  // paper's case), 4 seeds. Consistency: at LR 256 the track-length image's
  // mean error over the rays (its bias, O(1/LR)) is below 2e-3 and its RMSE
  // below 1/255; variance: at LR 16 its RMSE is at most 0.15x plain's and
  // 0.35x the analytic-coverage ratio estimator's (measured 0.107x and 0.223x;
  // see the printed table).
  spt::TransferFunction tf[2] = { MakeTransferFunction(0), MakeTransferFunction(1) };
  spt::TransferFunctionTable table[2];
  for (int v = 0; v < 2; ++v)
  {
    table[v] = spt::BuildTransferFunctionTable(tf[v], 0.0, 1.0, 4096);
    spt::BuildColorCumulativeTable(tf[v], table[v]);
  }
  const int rays = 200;
  std::vector<std::vector<Segment>> geometry;
  std::vector<std::array<double, 3>> exact;
  for (int p = 0; p < rays; ++p)
  {
    geometry.push_back(MakeRay(std::uint32_t(p)));
    exact.push_back(ExactPixel(geometry.back(), tf));
  }
  for (int repetitions : { 4, 16, 256 })
  {
    double plain = 0.0, ratio = 0.0, track = 0.0, trackBias = 0.0;
    int n = 0;
    for (std::uint32_t seed : { 1u, 2u, 3u, 4u })
    {
      for (int p = 0; p < rays; ++p)
      {
        const Estimates e = Estimate(geometry[p], tf, table, std::uint32_t(p), repetitions, seed);
        for (int c = 0; c < 3; ++c)
        {
          plain += std::pow(e.Plain[c] - exact[p][c], 2);
          ratio += std::pow(e.Ratio[c] - exact[p][c], 2);
          track += std::pow(e.Track[c] - exact[p][c], 2);
          trackBias += e.Track[c] - exact[p][c];
          ++n;
        }
      }
    }
    plain = std::sqrt(plain / n);
    ratio = std::sqrt(ratio / n);
    track = std::sqrt(track / n);
    trackBias /= n;
    std::printf("LR %3d: RMSE plain %.5f, ratio %.5f (%.3fx), track %.5f (%.3fx plain, %.3fx ratio), "
                "track mean error %.2e\n",
      repetitions, plain, ratio, ratio / plain, track, track / plain, track / ratio, trackBias);
    if (repetitions == 16)
    {
      EXPECT_LT(track, 0.15 * plain);
      EXPECT_LT(track, 0.35 * ratio);
    }
    if (repetitions == 256)
    {
      EXPECT_LT(std::abs(trackBias), 2e-3);
      EXPECT_LT(track, 1.0 / 255.0);
    }
  }
}
