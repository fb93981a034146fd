// Unit tests of the estimators' parts (docs/model.md section 6): the stratified
// random numbers (sptRandom.h) and the analytic-coverage ratio estimator
// (sptEstimator.h), each against what it must guarantee, with fixed seeds and
// stated tolerances.
#include "sptEstimator.h"
#include "sptOpticalModel.h"
#include "sptRandom.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace
{
/// Chi-square of 32 bins of u over 64 x 64 pixels x 16 cells at one repetition.
double ChiSquareOfRepetition(std::uint32_t repetition, std::uint32_t seed)
{
  std::vector<int> bins(32, 0);
  const int n = 64 * 64 * 16;
  for (std::uint32_t cell = 0; cell < 16; ++cell)
  {
    for (std::uint32_t y = 0; y < 64; ++y)
    {
      for (std::uint32_t x = 0; x < 64; ++x)
      {
        const float u = spt::stratifiedUniform(x, y, cell, repetition, seed);
        EXPECT_GE(u, 0.0f);
        EXPECT_LT(u, 1.0f);
        bins[int(u * 32)]++;
      }
    }
  }
  double chiSquare = 0.0;
  for (int count : bins)
  {
    const double expected = n / 32.0;
    chiSquare += (count - expected) * (count - expected) / expected;
  }
  return chiSquare;
}

/// One ray of segments in front-to-back order, colour constant per segment
/// (one channel): what the particle model and the coverage pass see.
struct Ray
{
  std::vector<double> Tau;
  std::vector<double> Colour;

  double Exact() const
  {
    double sum = 0.0, transmittance = 1.0;
    for (std::size_t i = 0; i < this->Tau.size(); ++i)
    {
      const double alpha = 1.0 - std::exp(-this->Tau[i]);
      sum += transmittance * alpha * this->Colour[i];
      transmittance *= 1.0 - alpha;
    }
    return sum;
  }
};

/// A ray of 12 segments with optical depths 0.02 ... 0.5 and colours 0 ... 1.
Ray MakeRay(std::uint32_t which)
{
  Ray ray;
  for (std::uint32_t i = 0; i < 12; ++i)
  {
    const auto h = spt::hashPCG4D({ which, i, 77u, 5u });
    ray.Tau.push_back(0.02 + 0.48 * spt::uniformFromHash(h[0]));
    ray.Colour.push_back(spt::uniformFromHash(h[1]));
  }
  return ray;
}

/// LR repetitions of the particle model on ray (pixel index `pixel`, seed):
/// the plain estimate and the ratio estimate with analytic coverage.
void Estimate(const Ray& ray, std::uint32_t pixel, std::uint32_t seed, int repetitions,
  bool stratified, double& plain, double& ratio)
{
  float particles[4] = { 0, 0, 0, 0 };
  for (int r = 0; r < repetitions; ++r)
  {
    for (std::size_t i = 0; i < ray.Tau.size(); ++i)
    {
      const auto cell = static_cast<std::uint32_t>(i);
      const float u = stratified ? spt::stratifiedUniform(pixel, 0, cell, r, seed)
                                 : spt::fragmentUniform(pixel, 0, cell, r, seed);
      if (spt::exponentialSample(u) < ray.Tau[i]) // the nearest particle: first in order
      {
        particles[0] += float(ray.Colour[i]);
        particles[3] += 1.0f;
        break;
      }
    }
  }
  float coverage[4] = { 0, 0, 0, 0 };
  for (std::size_t i = 0; i < ray.Tau.size(); ++i)
  {
    coverage[0] += float(ray.Tau[i] * ray.Colour[i]);
    coverage[3] += float(ray.Tau[i]);
  }
  float out[4];
  spt::coverageRatioEstimate(particles, coverage, out);
  plain = particles[0] / repetitions;
  ratio = out[0];
}
}

TEST(Random, ReverseBitsAndStratifiedPoints)
{
  EXPECT_EQ(spt::reverseBits(1u), 0x80000000u);
  EXPECT_EQ(spt::reverseBits(0x80000000u), 1u);
  EXPECT_EQ(spt::reverseBits(0x0000F00Du), 0xB00F0000u);
  // The top 12 bits of the first 4096 repetitions' points are a permutation.
  for (std::uint32_t key : { 0u, 1u, 0xDEADBEEFu, 123456789u })
  {
    std::vector<int> seen(4096, 0);
    for (std::uint32_t r = 0; r < 4096; ++r)
    {
      seen[spt::stratifiedPoint(r, key, 0x12345678u) >> 20u]++;
    }
    for (int count : seen)
    {
      ASSERT_EQ(count, 1) << "key " << key;
    }
  }
}

TEST(Random, StratifiedUniformsAreUniformAtEveryRepetition)
{
  // Every single repetition must be an exact sample of the model: u uniform
  // over the fragments. Chi-square 99.9 % quantile for 31 degrees: 61.1.
  for (std::uint32_t repetition : { 0u, 1u, 2u, 7u, 100u, 4095u })
  {
    EXPECT_LT(ChiSquareOfRepetition(repetition, 7), 61.1) << "repetition " << repetition;
  }
  EXPECT_LT(ChiSquareOfRepetition(3, 2014), 61.1);
}

TEST(Random, EveryPowerOfTwoPrefixOfRepetitionsIsStratified)
{
  // The first 2^m repetitions of one (pixel, cell) put one u in each of the
  // 2^m intervals, for every m: progressive refinement keeps the property.
  for (std::uint32_t fragment = 0; fragment < 64; ++fragment)
  {
    for (int m = 0; m <= 10; ++m)
    {
      const int count = 1 << m;
      std::vector<int> bins(count, 0);
      for (int r = 0; r < count; ++r)
      {
        const float u = spt::stratifiedUniform(fragment % 8, fragment / 8, 3 * fragment, r, 11);
        bins[int(u * count)]++;
      }
      for (int b = 0; b < count; ++b)
      {
        ASSERT_EQ(bins[b], 1) << "fragment " << fragment << ", m " << m << ", interval " << b;
      }
    }
  }
}

TEST(Random, StratifiedCellsAlongARayAreIndependent)
{
  // Cells of one pixel get their own scramble: at one repetition, u of cell c
  // and cell c + 1 are uncorrelated, as are neighbouring pixels and two seeds
  // (|correlation| < 5 / sqrt(n)).
  const int n = 128 * 128 * 4;
  double sumCell = 0.0, sumPixel = 0.0, sumSeed = 0.0;
  for (std::uint32_t cell = 0; cell < 4; ++cell)
  {
    for (std::uint32_t y = 0; y < 128; ++y)
    {
      for (std::uint32_t x = 0; x < 128; ++x)
      {
        const double u = spt::stratifiedUniform(x, y, cell, 5, 1) - 0.5;
        sumCell += u * (spt::stratifiedUniform(x, y, cell + 1, 5, 1) - 0.5);
        sumPixel += u * (spt::stratifiedUniform(x + 1, y, cell, 5, 1) - 0.5);
        sumSeed += u * (spt::stratifiedUniform(x, y, cell, 5, 2) - 0.5);
      }
    }
  }
  for (double sum : { sumCell, sumPixel, sumSeed })
  {
    EXPECT_LT(std::abs(sum / n * 12.0), 5.0 / std::sqrt(double(n)));
  }
}

TEST(Estimator, CoverageOpacityKeepsItsDigits)
{
  EXPECT_EQ(spt::coverageOpacity(0.0f), 0.0f);
  EXPECT_EQ(spt::coverageOpacity(-1.0f), 0.0f);
  EXPECT_NEAR(spt::coverageOpacity(1e-9f), 1e-9f, 1e-15f);
  for (float tau : { 1e-4f, 9.9e-4f, 1e-3f, 0.5f, 3.0f, 40.0f })
  {
    EXPECT_NEAR(spt::coverageOpacity(tau), spt::opacityFromOpticalDepth(double(tau)), 2e-7)
      << tau;
  }
}

TEST(Estimator, RatioEstimateClosedForms)
{
  float out[4];
  // Constant colour along the ray: exact, whatever the particle count.
  const float coverage[4] = { 0.7f * 1.2f, 0.3f * 1.2f, 0.1f * 1.2f, 1.2f };
  for (float m : { 1.0f, 3.0f, 16.0f })
  {
    const float particles[4] = { 0.7f * m, 0.3f * m, 0.1f * m, m };
    spt::coverageRatioEstimate(particles, coverage, out);
    const float alpha = 1.0f - std::exp(-1.2f);
    EXPECT_NEAR(out[3], alpha, 1e-6f);
    EXPECT_NEAR(out[0], 0.7f * alpha, 1e-6f);
    EXPECT_NEAR(out[1], 0.3f * alpha, 1e-6f);
    EXPECT_NEAR(out[2], 0.1f * alpha, 1e-6f);
  }
  // No particle in any repetition: the coverage pass's mean colour.
  const float none[4] = { 0, 0, 0, 0 };
  const float faint[4] = { 0.5f * 1e-3f, 0.25f * 1e-3f, 0.0f, 1e-3f };
  spt::coverageRatioEstimate(none, faint, out);
  EXPECT_NEAR(out[3], 1.0 - std::exp(-1e-3), 1e-7);
  EXPECT_NEAR(out[0], 0.5f * out[3], 1e-9f);
  EXPECT_NEAR(out[1], 0.25f * out[3], 1e-9f);
  // Nothing on the ray: zero, not NaN.
  spt::coverageRatioEstimate(none, none, out);
  for (float value : out)
  {
    EXPECT_EQ(value, 0.0f);
  }
}

TEST(Estimator, RatioEstimatorIsConsistentAndBeatsPlainOnRaysOfVaryingColour)
{
  // 4000 rays of 12 segments each with its own colour, rendered by the
  // particle model on the CPU (seed 3), for LR 4, 16, 64, with independent
  // and with stratified numbers. Asserted:
  // - plain is unbiased: its mean error over the rays is within 4 standard
  //   errors of 0;
  // - the ratio estimator is consistent: its mean error is within 4
  //   standard errors plus 0.02 / LR (a ratio estimator's bias is O(1/LR));
  // - the ratio estimator's RMSE is below plain's;
  // - from LR 16 on, stratified numbers give a lower RMSE than independent
  //   ones, for both estimators (the simulation of the issue: about 0.7x).
  const int rays = 4000;
  for (int repetitions : { 4, 16, 64 })
  {
    double rmse[2][2]; // [stratified][ratio]
    for (bool stratified : { false, true })
    {
      double plainError = 0.0, plainSquares = 0.0, ratioError = 0.0, ratioSquares = 0.0;
      for (int p = 0; p < rays; ++p)
      {
        const Ray ray = MakeRay(p);
        double plain, ratio;
        Estimate(ray, p, 3, repetitions, stratified, plain, ratio);
        const double exact = ray.Exact();
        plainError += plain - exact;
        plainSquares += (plain - exact) * (plain - exact);
        ratioError += ratio - exact;
        ratioSquares += (ratio - exact) * (ratio - exact);
      }
      const double plainBias = plainError / rays, ratioBias = ratioError / rays;
      const double plainRMSE = std::sqrt(plainSquares / rays);
      const double ratioRMSE = std::sqrt(ratioSquares / rays);
      std::printf("LR %2d %s: plain bias %+.5f RMSE %.5f; ratio bias %+.5f RMSE %.5f\n",
        repetitions, stratified ? "stratified " : "independent", plainBias, plainRMSE, ratioBias,
        ratioRMSE);
      EXPECT_LT(std::abs(plainBias), 4.0 * plainRMSE / std::sqrt(double(rays)));
      EXPECT_LT(
        std::abs(ratioBias), 4.0 * ratioRMSE / std::sqrt(double(rays)) + 0.02 / repetitions);
      EXPECT_LT(ratioRMSE, plainRMSE);
      rmse[stratified][0] = plainRMSE;
      rmse[stratified][1] = ratioRMSE;
    }
    if (repetitions >= 16)
    {
      EXPECT_LT(rmse[1][0], rmse[0][0]) << "plain, LR " << repetitions;
      EXPECT_LT(rmse[1][1], rmse[0][1]) << "ratio, LR " << repetitions;
    }
  }
}

TEST(Estimator, StratifiedNumbersLowerTheVarianceOfTheParticleCount)
{
  // A single cell of opacity a over LR = 16 stratified repetitions has a
  // particle in floor(16 a) or ceil(16 a) of them (one u per interval of
  // 1/16); with independent numbers the count is binomial.
  for (double alpha : { 0.1, 0.37, 0.5, 0.93 })
  {
    const double tau = -std::log(1.0 - alpha);
    for (std::uint32_t pixel = 0; pixel < 256; ++pixel)
    {
      int count = 0;
      for (int r = 0; r < 16; ++r)
      {
        count += spt::exponentialSample(spt::stratifiedUniform(pixel, 0, 0, r, 9)) < tau ? 1 : 0;
      }
      ASSERT_LE(std::abs(count - 16.0 * alpha), 1.0) << "alpha " << alpha << " pixel " << pixel;
    }
  }
}
