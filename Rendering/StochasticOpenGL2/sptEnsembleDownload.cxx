// The estimator's image of spt::EnsembleBuffers computed on the CPU
// (DownloadMean): the same image Composite() blends, as a float image.
#include "sptEnsembleBuffers.h"

#include "sptEstimator.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPixelBufferObject.h"
#include "vtkPointData.h"
#include "vtkTextureObject.h"

#include <vector>

namespace spt
{
namespace
{
/// texture's RGBA floats into values (size[0] x size[1] x 4).
bool DownloadRGBA(vtkTextureObject* texture, const int size[2], float* values)
{
  vtkPixelBufferObject* pixels = texture->Download();
  if (!pixels)
  {
    return false;
  }
  unsigned int dims[2] = { static_cast<unsigned int>(size[0]), static_cast<unsigned int>(size[1]) };
  vtkIdType increments[2] = { 0, 0 };
  pixels->Download2D(VTK_FLOAT, values, dims, 4, increments);
  pixels->Delete();
  return true;
}

}

//------------------------------------------------------------------------------
bool EnsembleBuffers::DownloadMean(vtkImageData* image, float inverseCount)
{
  if (!this->Window || this->Size[0] == 0)
  {
    return false;
  }
  const vtkIdType count = vtkIdType(this->Size[0]) * this->Size[1];
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(count);
  float* values = rgba->GetPointer(0);
  if (!DownloadRGBA(this->Mean(), this->Size, values))
  {
    return false;
  }
  std::vector<float> coverage;
  if (this->ExactCoverage)
  {
    coverage.resize(4 * count);
    if (!DownloadRGBA(this->CoverageSum, this->Size, coverage.data()))
    {
      return false;
    }
  }
  // Outside the region the passes never ran: the ensemble is zero there.
  const int* r = this->Region;
  for (int y = 0; y < this->Size[1]; ++y)
  {
    for (int x = 0; x < this->Size[0]; ++x)
    {
      const bool inside = x >= r[0] && x < r[2] && y >= r[1] && y < r[3];
      const vtkIdType index = 4 * (vtkIdType(y) * this->Size[0] + x);
      float* pixel = values + index;
      if (inside && this->ExactCoverage)
      {
        const float sum[4] = { pixel[0], pixel[1], pixel[2], pixel[3] };
        coverageRatioEstimate(sum, coverage.data() + index, pixel);
        continue;
      }
      for (int c = 0; c < 4; ++c)
      {
        pixel[c] = inside ? pixel[c] * inverseCount : 0.0f;
      }
    }
  }
  image->SetExtent(0, this->Size[0] - 1, 0, this->Size[1] - 1, 0, 0);
  image->GetPointData()->SetScalars(rgba);
  return true;
}

}
