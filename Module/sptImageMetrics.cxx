#include "sptImageMetrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spt
{
namespace
{
struct Accumulator
{
  double SquaredSum = 0.0, Sum = 0.0, Max = 0.0;

  void Add(double difference)
  {
    this->SquaredSum += difference * difference;
    this->Sum += difference;
    this->Max = std::max(this->Max, std::abs(difference));
  }

  ChannelError Finish(std::size_t count) const
  {
    ChannelError error;
    if (count == 0)
    {
      return error;
    }
    const double mse = this->SquaredSum / count;
    error.RMSE = std::sqrt(mse);
    error.PSNR = mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
    error.MaxAbsError = this->Max;
    error.MeanBias = this->Sum / count;
    return error;
  }
};
}

//------------------------------------------------------------------------------
double ImageError::ColorRMSE(bool masked) const
{
  const auto& channels = masked ? this->Masked : this->All;
  double mse = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    mse += channels[c].RMSE * channels[c].RMSE;
  }
  return std::sqrt(mse / 3.0);
}

//------------------------------------------------------------------------------
ImageError CompareImages(const float* test, const float* reference, std::size_t pixels,
  const std::vector<unsigned char>& mask)
{
  std::array<Accumulator, ImageError::Channels> all, masked;
  ImageError result;
  result.Pixels = pixels;
  for (std::size_t p = 0; p < pixels; ++p)
  {
    const bool inMask = !mask.empty() && mask[p] != 0;
    result.MaskedPixels += inMask ? 1 : 0;
    for (int c = 0; c < ImageError::Channels; ++c)
    {
      const double difference =
        double(test[ImageError::Channels * p + c]) - double(reference[ImageError::Channels * p + c]);
      all[c].Add(difference);
      if (inMask)
      {
        masked[c].Add(difference);
      }
    }
  }
  for (int c = 0; c < ImageError::Channels; ++c)
  {
    result.All[c] = all[c].Finish(pixels);
    result.Masked[c] = masked[c].Finish(result.MaskedPixels);
  }
  return result;
}
}
