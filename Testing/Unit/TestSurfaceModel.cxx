// Translucent surfaces in the model: a surface's optical depth,
// and its random numbers, a stream of their own (fixed seeds, stated bounds).
#include "sptOpticalModel.h"
#include "sptRandom.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

TEST(SurfaceModel, OpticalDepthGivesTheSurfacesTransmittance)
{
  for (double a : { 0.0, 1e-7, 0.1, 0.4, 0.9, 0.999 })
  {
    EXPECT_NEAR(spt::transmittance(spt::surfaceOpticalDepth(a)), 1.0 - a, 1e-12) << a;
  }
  // Opaque: the clamp of the unit conversion, finite.
  EXPECT_NEAR(spt::surfaceOpticalDepth(1.0), -std::log(1e-6), 1e-6);
  EXPECT_EQ(spt::surfaceOpticalDepth(-0.5), 0.0);
  EXPECT_NEAR(spt::surfaceOpticalDepth(0.4f), -std::log(0.6f), 1e-6f);
}

TEST(SurfaceModel, SurfaceStreamsAreApartFromEveryCell)
{
  EXPECT_EQ(spt::surfaceStream(0), spt::SurfaceStreamBit);
  EXPECT_EQ(spt::surfaceStream(7) & ~spt::SurfaceStreamBit, 7u);
  EXPECT_NE(spt::surfaceStream(7), 7u);
}

TEST(SurfaceModel, SurfaceNumbersAreIndependentOfTheCellsAndStratified)
{
  // At one repetition, u of triangle k and of cell k (same pixel, same
  // number without the stream bit) and of cell k + 1 are uncorrelated
  // (|correlation| < 5 / sqrt(n)), plain and stratified. (With the stream
  // bit alone, plain numbers of triangle k and cell k correlated at 0.26.)
  const int n = 128 * 128 * 4;
  double sums[4] = { 0.0, 0.0, 0.0, 0.0 };
  for (std::uint32_t k = 0; k < 4; ++k)
  {
    for (std::uint32_t y = 0; y < 128; ++y)
    {
      for (std::uint32_t x = 0; x < 128; ++x)
      {
        const double us = spt::surfaceStratifiedUniform(x, y, k, 3, 1) - 0.5;
        sums[0] += us * (spt::stratifiedUniform(x, y, k, 3, 1) - 0.5);
        sums[1] += us * (spt::stratifiedUniform(x, y, k + 1, 3, 1) - 0.5);
        const double up = spt::surfaceFragmentUniform(x, y, k, 3, 1) - 0.5;
        sums[2] += up * (spt::fragmentUniform(x, y, k, 3, 1) - 0.5);
        sums[3] += up * (spt::fragmentUniform(x, y, k + 1, 3, 1) - 0.5);
      }
    }
  }
  for (double sum : sums)
  {
    EXPECT_LT(std::abs(sum / n * 12.0), 5.0 / std::sqrt(double(n)));
  }
  // A surface fragment's first 16 repetitions: one u in each sixteenth.
  for (std::uint32_t x = 0; x < 64; ++x)
  {
    std::vector<int> strata(16, 0);
    for (std::uint32_t r = 0; r < 16; ++r)
    {
      ++strata[static_cast<int>(16.0f * spt::surfaceStratifiedUniform(x, 5, x, r, 9))];
    }
    for (int count : strata)
    {
      EXPECT_EQ(count, 1) << "pixel " << x;
    }
  }
}

TEST(SurfaceModel, RanksNumberTheirTrianglesApart)
{
  EXPECT_EQ(spt::firstSurfaceTriangle(0, 1), 0u);
  EXPECT_EQ(spt::firstSurfaceTriangle(0, 2), 0u);
  EXPECT_EQ(spt::firstSurfaceTriangle(1, 2), 0x3fffffffu);
  EXPECT_EQ(spt::firstSurfaceTriangle(3, 2), 0u); // not a rank of 2
  // Disjoint ranges of at least 2^31 / ranks - 1 numbers, all below 2^31.
  for (int ranks : { 2, 3, 7, 64, 1000 })
  {
    for (int rank = 0; rank < ranks; ++rank)
    {
      const std::uint64_t next =
        rank + 1 < ranks ? spt::firstSurfaceTriangle(rank + 1, ranks) : 0x80000000ull;
      EXPECT_GE(next - spt::firstSurfaceTriangle(rank, ranks), 0x80000000ull / ranks - 1)
        << rank << " of " << ranks;
    }
  }
  // Triangle k of rank 0 and of rank 1 (of 2, and of 3) at one pixel:
  // uncorrelated (|correlation| < 5 / sqrt(n)), plain and stratified. (The
  // control, rank 1 starting at 2^30, a top bit only: plain 0.06, fails.)
  const int n = 128 * 128 * 4;
  double control = 0.0;
  for (std::uint32_t k = 0; k < 4; ++k)
  {
    for (std::uint32_t y = 0; y < 128; ++y)
    {
      for (std::uint32_t x = 0; x < 128; ++x)
      {
        control += (spt::surfaceFragmentUniform(x, y, k, 3, 1) - 0.5) *
          (spt::surfaceFragmentUniform(x, y, 0x40000000u + k, 3, 1) - 0.5);
      }
    }
  }
  EXPECT_GT(std::abs(control / n * 12.0), 5.0 / std::sqrt(double(n))) << "the check can fail";
  for (int ranks : { 2, 3 })
  {
    const std::uint32_t first = spt::firstSurfaceTriangle(1, ranks);
    double sums[2] = { 0.0, 0.0 };
    for (std::uint32_t k = 0; k < 4; ++k)
    {
      for (std::uint32_t y = 0; y < 128; ++y)
      {
        for (std::uint32_t x = 0; x < 128; ++x)
        {
          sums[0] += (spt::surfaceStratifiedUniform(x, y, k, 3, 1) - 0.5) *
            (spt::surfaceStratifiedUniform(x, y, first + k, 3, 1) - 0.5);
          sums[1] += (spt::surfaceFragmentUniform(x, y, k, 3, 1) - 0.5) *
            (spt::surfaceFragmentUniform(x, y, first + k, 3, 1) - 0.5);
        }
      }
    }
    for (double sum : sums)
    {
      EXPECT_LT(std::abs(sum / n * 12.0), 5.0 / std::sqrt(double(n))) << ranks << " ranks";
    }
  }
}
