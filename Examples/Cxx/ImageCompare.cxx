// spt-compare: error of one float RGBA image (--raw .vti) against another, per
// channel, over all pixels and over a mask region. Either image may be an
// 8-bit PNG instead (RGB / 255; alpha 1 where it has none).
//
//   spt-compare TEST.(vti|png) REFERENCE.(vti|png) [--mask MASK.(vti|png)]
//
// Prints RMSE, PSNR (peak 1), maximum absolute error and mean bias
// (test - reference) for R, G, B, A, then the same over the mask.
#include "sptImageFiles.h"
#include "sptImageMetrics.h"

#include <cstdio>
#include <string>

namespace
{
void PrintTable(const char* title, const std::array<spt::ChannelError, 4>& channels, std::size_t pixels)
{
  std::printf("%s (%zu pixels)\n", title, pixels);
  std::printf("  %-7s %12s %10s %12s %13s\n", "channel", "RMSE", "PSNR(dB)", "max|error|", "mean bias");
  const char* names[4] = { "R", "G", "B", "A" };
  for (int c = 0; c < 4; ++c)
  {
    std::printf("  %-7s %12.6g %10.3f %12.6g %13.6g\n", names[c], channels[c].RMSE,
      channels[c].PSNR, channels[c].MaxAbsError, channels[c].MeanBias);
  }
}
}

int main(int argc, char* argv[])
{
  std::string testPath, referencePath, maskPath;
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument == "--mask" && i + 1 < argc)
    {
      maskPath = argv[++i];
    }
    else if (testPath.empty() && argument[0] != '-')
    {
      testPath = argument;
    }
    else if (referencePath.empty() && argument[0] != '-')
    {
      referencePath = argument;
    }
    else
    {
      std::fprintf(stderr, "usage: spt-compare TEST.(vti|png) REFERENCE.(vti|png) [--mask MASK.(vti|png)]\n");
      return 2;
    }
  }
  if (referencePath.empty())
  {
    std::fprintf(stderr, "usage: spt-compare TEST.(vti|png) REFERENCE.(vti|png) [--mask MASK.(vti|png)]\n");
    return 2;
  }
  int width[2], height[2];
  std::vector<float> test, reference;
  std::string error;
  if (!spt::ReadImage(testPath, width[0], height[0], test, error) ||
    !spt::ReadImage(referencePath, width[1], height[1], reference, error))
  {
    std::fprintf(stderr, "spt-compare: %s\n", error.c_str());
    return 1;
  }
  if (width[0] != width[1] || height[0] != height[1])
  {
    std::fprintf(stderr, "spt-compare: the images differ in size (%dx%d and %dx%d)\n", width[0],
      height[0], width[1], height[1]);
    return 1;
  }
  std::vector<unsigned char> mask;
  if (!maskPath.empty() && !spt::ReadMask(maskPath, width[0], height[0], mask, error))
  {
    std::fprintf(stderr, "spt-compare: %s\n", error.c_str());
    return 1;
  }
  const spt::ImageError result =
    spt::CompareImages(test.data(), reference.data(), std::size_t(width[0]) * height[0], mask);
  PrintTable("all pixels", result.All, result.Pixels);
  if (!mask.empty())
  {
    PrintTable("mask", result.Masked, result.MaskedPixels);
  }
  std::printf("colour RMSE (R, G, B together): %.6g\n", result.ColorRMSE(false));
  return 0;
}
