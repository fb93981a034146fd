#include "sptFramePlan.h"

#include "vtkStochasticTetrahedraMapper.h"

#include <algorithm>
#include <cstring>

namespace spt
{
namespace
{
/// Only what the scene uses (sptShaderVariant.h).
ShaderVariant PlanVariant(const FrameSettings& settings, const FrameScene& scene)
{
  ShaderVariant variant;
  variant.DepthMode = settings.DepthMode;
  variant.ParallelProjection = scene.ParallelProjection;
  variant.OpaqueDepth = scene.OpaqueGeometry;
  // One program draws every volume: the cell variant only when all are.
  variant.CellScalars = std::all_of(scene.Inputs.begin(), scene.Inputs.end(),
    [](const PlannedInput& input) { return input.CellScalars; });
  // Cells numbered from an offset: several volumes, or one in several batches.
  // In parallel every rank numbers its cells after the lower ranks' (the
  // agreement's offset), so that no two ranks share random numbers.
  variant.MultiVolume = scene.Inputs.size() > 1 || scene.CellBatches > 1 || scene.Parallel;
  variant.RasterLimit = settings.RasterLimit;
  variant.RandomNumbers = settings.RandomNumbers;
  // Shading and gradient opacity only when some volume uses them (a volume
  // without them gets uniforms that leave it as it is).
  variant.Shade = std::any_of(scene.Inputs.begin(), scene.Inputs.end(),
    [](const PlannedInput& input) { return input.Shade; });
  variant.GradientOpacity = std::any_of(scene.Inputs.begin(), scene.Inputs.end(),
    [](const PlannedInput& input) { return input.GradientOpacity; });
  // Point normals only for a shaded input with vertex gradients (point scalars).
  variant.PointNormals = std::any_of(scene.Inputs.begin(), scene.Inputs.end(),
    [](const PlannedInput& input) { return input.Shade && input.PointNormals; });
  variant.Stratified = vtkStochasticTetrahedraMapper::IsStratified(settings.Estimator);
  // Clipping code only for clipping planes (the raster limit has none).
  variant.ClipPlanes = settings.RasterLimit ? 0 : static_cast<int>(scene.Clip.size());
  if (!settings.ShaderVariants)
  {
    variant.OpaqueDepth = true; // the most general program
    variant.CellScalars = false;
    variant.MultiVolume = true;
  }
  return variant;
}

/// Everything the ensemble depends on: restart it when any part changes.
EnsembleKey PlanKey(const FrameSettings& settings, const FrameScene& scene, const ShaderVariant& variant)
{
  EnsembleKey key = scene.Key;
  std::string settingsKey = variant.Defines() + "/" + std::to_string(settings.Seed) + "/" +
    vtkStochasticTetrahedraMapper::GetEstimatorName(settings.Estimator);
  std::vector<vtkMTimeType> times = { scene.CameraTime };
  std::vector<double> matrices;
  for (const PlannedInput& input : scene.Inputs)
  {
    settingsKey += "|" + std::to_string(input.Port) + ":" + input.SelectionKey;
    times.push_back(input.PropertyTime);
    // The matrix by value, not by time: ParaView's LOD prop (vtkLODProp3D)
    // sets the same matrix on its inner volume, modifying both, every render.
    matrices.insert(matrices.end(), input.Matrix, input.Matrix + 16);
  }
  // The planes by value (their number is in the defines).
  for (const HalfSpace& plane : scene.Clip)
  {
    matrices.insert(matrices.end(), { plane.Normal[0], plane.Normal[1], plane.Normal[2], plane.Offset });
  }
  key.Settings = settingsKey + key.Settings;
  key.Times.insert(key.Times.begin(), times.begin(), times.end());
  key.Matrices.insert(key.Matrices.begin(), matrices.begin(), matrices.end());
  return key;
}
}

//------------------------------------------------------------------------------
FramePlan PlanFrame(
  const FrameSettings& settings, const FrameScene& scene, const EnsembleKey& lastKey)
{
  FramePlan plan;
  plan.Variant = PlanVariant(settings, scene);
  // The raster limit measures rasterization alone: no coverage pass.
  plan.AnalyticCoverage =
    vtkStochasticTetrahedraMapper::UsesAnalyticCoverage(settings.Estimator) && !settings.RasterLimit;
  // The track-length pass (in parallel the ranks share each batch's nearest
  // depths before it and add their sums after it: sptDistributedEnsemble.h).
  plan.TrackLength = vtkStochasticTetrahedraMapper::UsesTrackLength(settings.Estimator) &&
    plan.AnalyticCoverage;
  plan.Key = PlanKey(settings, scene, plan.Variant);
  // (A single repetition kept without a sum cannot be added to.)
  plan.Keep = settings.ProgressiveRefinement && !scene.Rebuilt && plan.Key == lastKey &&
    settings.AccumulatedRepetitionCount > 0 && !scene.MeanInParticles;

  // While interacting, VTK allots a time per prop: fit the repetitions to it.
  plan.Repetitions = settings.RepetitionCount;
  if (scene.SecondsPerRepetition > 0.0)
  {
    const double affordable = scene.AllocatedRenderTime / scene.SecondsPerRepetition;
    plan.Repetitions = std::max(1, std::min(plan.Repetitions, static_cast<int>(affordable)));
  }
  if (plan.Keep)
  {
    plan.Repetitions = std::min(
      plan.Repetitions, settings.MaximumRepetitionCount - settings.AccumulatedRepetitionCount);
  }
  // One repetition that nothing will add to is the mean itself: no sum to
  // clear, no accumulation pass (EnsembleBuffers, "When one repetition...").
  // (In parallel the ranks' particles meet in the sum: never direct.)
  plan.Cells = scene.DrawnCells > 0;
  plan.Anything = plan.Cells || scene.Surfaces;
  plan.Direct = settings.DirectSingleRepetition && !settings.ProgressiveRefinement &&
    plan.Repetitions == 1 && plan.Anything && !scene.Parallel && !plan.TrackLength;
  return plan;
}

//------------------------------------------------------------------------------
void ApplyAgreement(FramePlan& plan, const FrameAgreement& agreement, int repetitionCount)
{
  plan.Repetitions = agreement.Repetitions;
  if (plan.Keep && !agreement.Keep)
  {
    plan.Repetitions = std::min(repetitionCount, agreement.Repetitions);
  }
  plan.Keep = agreement.Keep;
}

//------------------------------------------------------------------------------
int CompositingBatch(bool allAtOnce, int repetitions, int regionPixels)
{
  if (!allAtOnce)
  {
    return 1;
  }
  const long long perRepetition = 24LL * std::max(1, regionPixels);
  return static_cast<int>(
    std::min<long long>(repetitions, std::max(1LL, (256LL << 20) / perRepetition)));
}

//------------------------------------------------------------------------------
FrameTerms MakeFrameTerms(const FramePlan& plan, const FrameSettings& settings,
  vtkIdType drawnCells, int width, int height, int compositing, const double clippingRange[2])
{
  FrameTerms terms;
  terms.Width = width;
  terms.Height = height;
  terms.Seed = settings.Seed;
  terms.Estimator = settings.Estimator;
  terms.DepthMode = settings.DepthMode;
  terms.Compositing = compositing;
  terms.Repetitions = plan.Repetitions;
  terms.Keep = plan.Keep;
  terms.Accumulated = plan.Keep ? settings.AccumulatedRepetitionCount : 0;
  std::copy(plan.Key.Region, plan.Key.Region + 4, terms.Region);
  terms.DrawnCells = drawnCells;
  std::memcpy(&terms.NearBits, clippingRange, sizeof(terms.NearBits));
  std::memcpy(&terms.FarBits, clippingRange + 1, sizeof(terms.FarBits));
  return terms;
}
}
