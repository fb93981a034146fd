/**
 * @file sptImageMetrics.h
 * @brief Error of one linear float RGBA image against another: RMSE, PSNR,
 *        maximum absolute error and mean bias per channel, over all pixels and
 *        over a mask. Used by spt-compare, the tests and the benchmark.
 */
#ifndef sptImageMetrics_h
#define sptImageMetrics_h

#include "sptStochasticModelModule.h" // For export macro

#include <array>
#include <cstddef>
#include <vector>

namespace spt
{
struct ChannelError
{
  double RMSE = 0.0;
  double PSNR = 0.0;        ///< 10 log10(1 / MSE), peak 1; +inf for identical channels
  double MaxAbsError = 0.0;
  double MeanBias = 0.0;    ///< mean of (test - reference)
};

struct ImageError
{
  static constexpr int Channels = 4; ///< R, G, B, A
  std::array<ChannelError, Channels> All;
  std::array<ChannelError, Channels> Masked; ///< zeros when no pixel is in the mask
  std::size_t Pixels = 0;
  std::size_t MaskedPixels = 0;

  /// RMSE over the colour channels R, G, B together.
  double ColorRMSE(bool masked = false) const;
};

/**
 * Compares test with reference, both pixels x 4 floats. mask, if not empty,
 * holds one value per pixel; nonzero selects the pixel for the Masked part.
 */
SPTSTOCHASTICMODEL_EXPORT ImageError CompareImages(const float* test, const float* reference,
  std::size_t pixels, const std::vector<unsigned char>& mask = {});
}

#endif
