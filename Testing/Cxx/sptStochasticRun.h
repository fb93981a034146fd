/**
 * @file sptStochasticRun.h
 * @brief What the statistical tests share: a scene rendered exactly by the
 *        reference, and by the mapper in its own window with progressive
 *        refinement (nested snapshots at LR = 4, 8, ... from one run).
 */
#ifndef sptStochasticRun_h
#define sptStochasticRun_h

#include "sptTestSupport.h"

#include "vtkExtractCells.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkStochasticReferenceRenderer.h"
#include "vtkStochasticScene.h"
#include "vtkStochasticTetrahedraMapper.h"
#include "vtkVolume.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace spt
{
namespace test
{
/// The float image docs/scene-format.md's --raw describes: the mean over what
/// lies behind (background and surfaces, rendered without the volume).
inline std::vector<float> Compose(vtkImageData* mean, const std::vector<float>& behind)
{
  auto* rgba = vtkFloatArray::SafeDownCast(mean->GetPointData()->GetScalars());
  std::vector<float> out(rgba->GetNumberOfValues());
  for (vtkIdType p = 0; p < rgba->GetNumberOfTuples(); ++p)
  {
    const float* in = rgba->GetPointer(4 * p);
    for (int c = 0; c < 3; ++c)
    {
      out[4 * p + c] = static_cast<float>(in[c] + (1.0 - in[3]) * behind[4 * p + c]);
    }
    out[4 * p + 3] = in[3];
  }
  return out;
}

/// grid split into n interleaved partitions (cell id modulo n): sub-domains
/// that follow no visibility order.
inline vtkSmartPointer<vtkPartitionedDataSet> SplitInterleaved(vtkUnstructuredGrid* grid, int n)
{
  auto split = vtkSmartPointer<vtkPartitionedDataSet>::New();
  split->SetNumberOfPartitions(n);
  for (int part = 0; part < n; ++part)
  {
    vtkNew<vtkIdList> cells;
    for (vtkIdType c = part; c < grid->GetNumberOfCells(); c += n)
    {
      cells->InsertNextId(c);
    }
    vtkNew<vtkExtractCells> extract;
    extract->SetInputData(grid);
    extract->SetCellList(cells);
    extract->Update();
    auto piece = vtkSmartPointer<vtkUnstructuredGrid>::New();
    piece->ShallowCopy(extract->GetOutput());
    split->SetPartition(part, piece);
  }
  return split;
}

/// For RenderReference: no volume and no translucent surface, the opaque surfaces alone
/// (what the mapper's image is composited over).
const std::vector<int> SurfacesOnly = { -1 };

/**
 * The reference image (float RGBA) of the scene's volumes listed in only
 * (all when empty; none with SurfacesOnly) and its surfaces (the opaque
 * ones only with SurfacesOnly), at size x size.
 */
inline std::vector<float> RenderReference(vtkStochasticScene* scene, vtkCamera* camera, int size,
  const std::vector<int>& only = std::vector<int>())
{
  vtkNew<vtkStochasticReferenceRenderer> reference;
  for (int v = 0; v < scene->GetNumberOfVolumes(); ++v)
  {
    if (only.empty() || std::find(only.begin(), only.end(), v) != only.end())
    {
      const int index = reference->AddVolume(scene->GetVolumeGrid(v),
        scene->GetVolumeArrayName(v), scene->GetVolumeAssociation(v),
        scene->GetVolumeComponent(v), scene->GetVolumeProperty(v), scene->GetVolumeMatrix(v));
      reference->SetVolumeClippingPlanes(index, scene->GetClippingPlanes());
      reference->SetVolumePointNormals(index, scene->GetVolumePointNormals(v));
    }
  }
  const bool opaqueOnly = only == SurfacesOnly;
  for (int i = 0; i < scene->GetNumberOfSurfaces(); ++i)
  {
    if (opaqueOnly && scene->GetSurfaceOpacity(i) < 1.0)
    {
      continue;
    }
    double color[3];
    scene->GetSurfaceColor(i, color);
    reference->AddSurface(scene->GetSurface(i), color[0], color[1], color[2],
      scene->GetSurfaceOpacity(i), nullptr);
  }
  double background[3];
  scene->GetBackground(background);
  reference->SetCamera(camera);
  reference->SetSize(size, size);
  reference->SetBackground(background);
  reference->Update();
  auto* rgba =
    vtkFloatArray::SafeDownCast(reference->GetOutput()->GetPointData()->GetArray("RGBA"));
  if (!rgba)
  {
    std::cerr << "ERROR: the reference failed\n";
    return std::vector<float>();
  }
  return std::vector<float>(rgba->GetPointer(0), rgba->GetPointer(0) + 4 * size * size);
}

/**
 * Bias and noise of an estimator from two independent runs A, B at the same
 * LR, per channel over the masked pixels: the noise variance per pixel is
 * sigma^2 / LR = MSE(A - B) / 2, and the bias
 * b^2 = MSE((A + B) / 2 - reference) - sigma^2 / (2 LR), an unbiased
 * estimate; Upper adds two standard errors of it (from its per-pixel terms
 * (mean - reference)^2 - (A - B)^2 / 4), to say how well it resolves a limit.
 */
struct BiasEstimate
{
  double Noise[3];
  double Floor[3];
  double Upper[3];
};

inline BiasEstimate EstimateBias(const std::vector<float>& a, const std::vector<float>& b,
  const float* exact, const std::vector<unsigned char>& mask)
{
  BiasEstimate estimate;
  const std::size_t pixels = a.size() / 4;
  for (int c = 0; c < 3; ++c)
  {
    double spread = 0.0, pooled = 0.0, sum = 0.0, sumSquares = 0.0, included = 0.0;
    for (std::size_t p = 0; p < pixels; ++p)
    {
      if (!mask[p])
      {
        continue;
      }
      const double n = a[4 * p + c] - b[4 * p + c];
      const double d = 0.5 * (a[4 * p + c] + b[4 * p + c]) - exact[4 * p + c];
      spread += n * n;
      pooled += d * d;
      const double term = d * d - 0.25 * n * n;
      sum += term;
      sumSquares += term * term;
      included += 1.0;
    }
    included = std::max(included, 1.0);
    const double noise = 0.5 * spread / included; // sigma^2 / LR
    const double bias2 = pooled / included - 0.5 * noise;
    const double variance = sumSquares / included - (sum / included) * (sum / included);
    estimate.Noise[c] = std::sqrt(noise);
    estimate.Floor[c] = std::sqrt(std::max(bias2, 0.0));
    estimate.Upper[c] = std::sqrt(std::max(bias2 + 2.0 * std::sqrt(variance / included), 0.0));
  }
  return estimate;
}

/// One mapper in its own window; Render(target) accumulates up to target.
struct StochasticRun
{
  vtkSmartPointer<vtkRenderWindow> Window = NewRenderWindow();
  vtkSmartPointer<vtkStochasticTetrahedraMapper> Mapper =
    vtkSmartPointer<vtkStochasticTetrahedraMapper>::Take(vtkStochasticTetrahedraMapper::New());
  std::vector<float> Image;
  std::vector<float> Behind;

  /// partitions > 1: the scene's one grid goes to the mapper split (SplitInterleaved).
  StochasticRun(vtkStochasticScene* scene, vtkCamera* camera, int size,
    const double background[3], int mode, unsigned int seed, int maximum, int partitions = 1)
  {
    this->Window->SetSize(size, size);
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(background[0], background[1], background[2]);
    renderer->SetActiveCamera(camera);
    this->Window->AddRenderer(renderer);
    // Opaque surfaces, flat and unlit as the reference draws them; what
    // lies behind the volume is captured before the volume is added. The
    // translucent ones go into the mapper's buffer (AddTranslucentActor).
    scene->AddSurfaceActors(renderer, vtkStochasticScene::OpaqueSurfaces);
    this->Window->Render();
    vtkNew<vtkFloatArray> behind;
    this->Window->GetRGBAPixelData(0, 0, size - 1, size - 1, 0, behind);
    this->Behind.assign(behind->GetPointer(0), behind->GetPointer(0) + 4 * size * size);
    this->Mapper->SetDepthMode(mode);
    this->Mapper->SetSeed(seed);
    this->Mapper->SetMaximumRepetitionCount(maximum);
    // Named, never the mapper's default (a test names another one explicitly).
    this->Mapper->SetEstimatorToStratifiedCoverage();
    scene->AddTranslucentSurfaceActors(this->Mapper);
    // Several volumes: one mapper, one shared buffer (vtkStochasticMultiVolume).
    auto volume = vtkSmartPointer<vtkVolume>::Take(scene->GetNumberOfVolumes() > 1
        ? scene->NewMultiVolume(this->Mapper)
        : scene->NewVolume(0, this->Mapper));
    if (partitions > 1)
    {
      this->Mapper->SetInputDataObject(SplitInterleaved(scene->GetVolumeGrid(0), partitions));
    }
    renderer->AddVolume(volume);
  }

  bool Render(int target)
  {
    this->Mapper->SetRepetitionCount(target - this->Mapper->GetAccumulatedRepetitionCount());
    this->Window->Render();
    vtkNew<vtkImageData> mean;
    if (this->Mapper->GetAccumulatedRepetitionCount() != target ||
      !this->Mapper->GetLastImage(mean))
    {
      std::cerr << "ERROR: expected " << target << " accumulated repetitions, got "
                << this->Mapper->GetAccumulatedRepetitionCount() << "\n";
      return false;
    }
    this->Image = Compose(mean, this->Behind);
    return true;
  }
};
}
}

#endif
