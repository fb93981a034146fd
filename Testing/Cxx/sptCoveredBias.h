/**
 * @file sptCoveredBias.h
 * @brief The bias of an estimator where the volume is: over the pixels the
 *        reference covers (its alpha > 0), as a whole and in the worst of a
 *        grid of regions, from two independent runs A and B.
 *
 * An RMS over the whole image (background included) dilutes a bias by the
 * share of uncovered pixels; a signed mean over covered pixels does not, and a
 * physical error (an extinction off by a few per cent) moves every covered
 * pixel of a region the same way. Per region R and channel:
 *   mean  = (1/N) sum over R of ((A + B) / 2 - reference)
 *   SE    = sqrt(sum over R of ((A - B) / 2)^2) / N   (E[((A - B)/2)^2] is the
 *           variance of (A + B) / 2 at each pixel: the runs are independent)
 *   limit = Systematic + Sigmas * SE
 * and |mean| <= limit must hold. Systematic is the floor the estimators share
 * with the reference where nothing is wrong (the transfer function's table,
 * float arithmetic, rasterization at edges): measured on every convergence
 * scene and estimator (docs/testing-tiers.md), at most about 0.4 of it.
 */
#ifndef sptCoveredBias_h
#define sptCoveredBias_h

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <vector>

namespace spt
{
namespace test
{
/// What is not a defect: the measured floor of an unbiased estimator's
/// signed mean bias (0.5/255), and how many standard errors of noise are allowed.
constexpr double CoveredBiasSystematic = 0.5 / 255.0;
constexpr double CoveredBiasSigmas = 4.0;
/// Regions: a grid of RegionsPerSide x RegionsPerSide tiles; a tile counts
/// when it holds at least MinimumRegionPixels covered pixels.
constexpr int RegionsPerSide = 4;
constexpr int MinimumRegionPixels = 32;

struct RegionBias
{
  double Mean[3] = { 0, 0, 0 };
  double StandardError[3] = { 0, 0, 0 };
  std::size_t Pixels = 0;
  int Column = -1, Row = -1; // the tile; -1: all covered pixels

  double Limit(int c) const
  {
    return CoveredBiasSystematic + CoveredBiasSigmas * this->StandardError[c];
  }
  /// max over channels of |mean| / limit: above 1 fails. NaN stays NaN.
  double Ratio() const
  {
    double worst = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const double r = std::abs(this->Mean[c]) / this->Limit(c);
      worst = (r > worst || std::isnan(r)) ? r : worst;
    }
    return worst;
  }
};

struct CoveredBias
{
  std::size_t Covered = 0;
  RegionBias Whole;
  RegionBias Worst;
  int Regions = 0;
};

/// The covered pixels: the reference's alpha above zero, and mask set.
inline std::vector<unsigned char> CoveredPixels(
  const float* exact, const std::vector<unsigned char>& mask)
{
  std::vector<unsigned char> covered(mask.size(), 0);
  for (std::size_t p = 0; p < mask.size(); ++p)
  {
    covered[p] = (mask[p] && exact[4 * p + 3] > 0.0f) ? 1 : 0;
  }
  return covered;
}

inline RegionBias MeasureRegion(const std::vector<float>& a, const std::vector<float>& b,
  const float* exact, const std::vector<unsigned char>& covered, int size, int x0, int x1,
  int y0, int y1)
{
  RegionBias region;
  double sum[3] = { 0, 0, 0 }, spread[3] = { 0, 0, 0 };
  for (int y = y0; y < y1; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      const std::size_t p = std::size_t(y) * size + x;
      if (!covered[p])
      {
        continue;
      }
      ++region.Pixels;
      for (int c = 0; c < 3; ++c)
      {
        const double half = 0.5 * (a[4 * p + c] - b[4 * p + c]);
        sum[c] += 0.5 * (a[4 * p + c] + b[4 * p + c]) - exact[4 * p + c];
        spread[c] += half * half;
      }
    }
  }
  const double n = std::max<double>(double(region.Pixels), 1.0);
  for (int c = 0; c < 3; ++c)
  {
    region.Mean[c] = sum[c] / n;
    region.StandardError[c] = std::sqrt(spread[c]) / n;
  }
  return region;
}

/// The signed bias over all covered pixels, and in the worst tile.
inline CoveredBias MeasureCoveredBias(const std::vector<float>& a, const std::vector<float>& b,
  const float* exact, const std::vector<unsigned char>& covered, int size)
{
  CoveredBias result;
  result.Covered = std::size_t(std::count(covered.begin(), covered.end(), 1));
  result.Whole = MeasureRegion(a, b, exact, covered, size, 0, size, 0, size);
  result.Worst = result.Whole;
  double worst = -1.0;
  for (int row = 0; row < RegionsPerSide; ++row)
  {
    for (int column = 0; column < RegionsPerSide; ++column)
    {
      RegionBias region = MeasureRegion(a, b, exact, covered, size,
        column * size / RegionsPerSide, (column + 1) * size / RegionsPerSide,
        row * size / RegionsPerSide, (row + 1) * size / RegionsPerSide);
      if (region.Pixels < std::size_t(MinimumRegionPixels))
      {
        continue;
      }
      ++result.Regions;
      region.Column = column;
      region.Row = row;
      const double ratio = region.Ratio();
      if (ratio > worst || std::isnan(ratio))
      {
        worst = std::isnan(ratio) ? HUGE_VAL : ratio;
        result.Worst = region;
      }
    }
  }
  return result;
}

/// Prints one region's line: signed mean, its limit and the ratio per channel.
inline void PrintRegion(const char* what, const RegionBias& region)
{
  std::printf("%s (%zu px", what, region.Pixels);
  if (region.Column >= 0)
  {
    std::printf(", tile %d,%d", region.Column, region.Row);
  }
  std::printf("): signed bias R/G/B %+.5f %+.5f %+.5f, limit %.5f %.5f %.5f "
              "(%.5f + %.0f SE); worst |bias|/limit %.3f\n",
    region.Mean[0], region.Mean[1], region.Mean[2], region.Limit(0), region.Limit(1),
    region.Limit(2), CoveredBiasSystematic, CoveredBiasSigmas, region.Ratio());
}
}
}

#endif
