// A strict comparison of a window's 8-bit image with a baseline PNG, for the
// fixed-seed image tests: vtkRegressionTestImage's threshold (0.15 of VTK
// 9.1's fuzzy error) lets twice the extinction pass on most scenes, this
// does not. Two limits, both in 8-bit levels over the RGB channels:
// - the RMSE over all pixels and channels at most MaxRmse;
// - at most MaxStepFraction of the pixels differ by more than MaxStep in any
//   channel.
// The same seed gives the same image on the same GL (llvmpipe through OSMesa or
// EGL: the measured RMSE is 0); other GLs round differently, which moves a pixel
// by at most one particle's 1/LR of its colour where a fragment's random
// number sits within rounding of its threshold. Twice the extinction moves the
// covered pixels by tens of levels (margins in docs/testing-tiers.md).
#ifndef sptStrictImageCompare_h
#define sptStrictImageCompare_h

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkUnsignedCharArray.h"
#include "vtkPointData.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace spt
{
namespace test
{
struct StrictComparison
{
  static constexpr double MaxRmse = 1.0;           ///< levels of 255
  static constexpr int MaxStep = 16;               ///< levels of 255
  static constexpr double MaxStepFraction = 0.005; ///< of the pixels
  bool Valid = false;
  double Rmse = 0.0;
  double StepFraction = 0.0; ///< pixels differing by more than MaxStep
  int MaxDifference = 0;
  bool Passes() const { return this->Rmse <= MaxRmse && this->StepFraction <= MaxStepFraction; }
};

/// Writes the window's image (RGB, as it is now) to a PNG file.
inline void WritePNG(vtkRenderWindow* window, const char* path)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(path);
  writer->Write();
}

/// The window's image (RGB, as it is now: no re-render) against the PNG.
inline StrictComparison CompareStrict(vtkRenderWindow* window, const char* baselinePath)
{
  StrictComparison out;
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(baselinePath))
  {
    std::cerr << "ERROR: cannot read the baseline " << baselinePath << "\n";
    return out;
  }
  reader->SetFileName(baselinePath);
  reader->Update();
  vtkImageData* image = grab->GetOutput();
  vtkImageData* base = reader->GetOutput();
  int dims[3], baseDims[3];
  image->GetDimensions(dims);
  base->GetDimensions(baseDims);
  const int baseComponents = base->GetNumberOfScalarComponents();
  if (dims[0] != baseDims[0] || dims[1] != baseDims[1] || baseComponents < 3 ||
    image->GetScalarType() != VTK_UNSIGNED_CHAR || base->GetScalarType() != VTK_UNSIGNED_CHAR)
  {
    std::cerr << "ERROR: the image (" << dims[0] << " x " << dims[1]
              << ") and the baseline (" << baseDims[0] << " x " << baseDims[1] << ", "
              << baseComponents << " components) cannot be compared\n";
    return out;
  }
  const auto* a = static_cast<const unsigned char*>(image->GetScalarPointer());
  const auto* b = static_cast<const unsigned char*>(base->GetScalarPointer());
  const long pixels = static_cast<long>(dims[0]) * dims[1];
  double sum = 0.0;
  long steps = 0;
  for (long p = 0; p < pixels; ++p)
  {
    int worst = 0;
    for (int c = 0; c < 3; ++c)
    {
      const int d = std::abs(int(a[3 * p + c]) - int(b[baseComponents * p + c]));
      sum += double(d) * d;
      worst = std::max(worst, d);
    }
    steps += worst > StrictComparison::MaxStep ? 1 : 0;
    out.MaxDifference = std::max(out.MaxDifference, worst);
  }
  out.Rmse = std::sqrt(sum / (3.0 * pixels));
  out.StepFraction = double(steps) / pixels;
  out.Valid = true;
  std::printf("strict comparison: RMSE %.4f levels (limit %.2f, ratio %.3f); %.4f %% of the "
              "pixels differ by more than %d levels (limit %.2f %%, ratio %.3f); largest "
              "difference %d levels\n",
    out.Rmse, StrictComparison::MaxRmse, out.Rmse / StrictComparison::MaxRmse,
    100.0 * out.StepFraction, StrictComparison::MaxStep, 100.0 * StrictComparison::MaxStepFraction,
    out.StepFraction / StrictComparison::MaxStepFraction, out.MaxDifference);
  return out;
}
} // namespace test
} // namespace spt

#endif
