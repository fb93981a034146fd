/**
 * @file sptFramePlan.h
 * @brief What a frame of vtkOpenGLStochasticTetrahedraMapper will do, decided
 *        before any GL call: the shader variant, the ensemble key, whether
 *        the ensemble is kept (progressive refinement) or restarted, how many
 *        repetitions it adds, and whether the one repetition is the image
 *        itself (direct, no float sum).
 *
 * Pure functions of the mapper's settings and of what the scene holds, so
 * that every rule is unit tested (Testing/Unit/TestFramePlan.cxx). In
 * parallel the ranks' agreement may change the repetitions and keep/restart
 * afterwards (ApplyAgreement).
 */
#ifndef sptFramePlan_h
#define sptFramePlan_h

#include "sptClipping.h"
#include "sptDepthComposite.h"
#include "sptEnsembleKey.h"
#include "sptShaderVariant.h"

#include "vtkType.h"

#include <string>
#include <vector>

namespace spt
{
/// The mapper's settings a frame depends on.
struct FrameSettings
{
  int DepthMode = 0;
  int Estimator = 0; ///< vtkStochasticTetrahedraMapper::Estimators
  unsigned int Seed = 0;
  bool RasterLimit = false;
  bool RandomNumbers = false;         ///< tests: fragments write their random numbers
  bool ShaderVariants = true;         ///< specialize the shader (else the most general one)
  bool DirectSingleRepetition = true; ///< LR 1 without refinement: no float sum
  bool ProgressiveRefinement = false;
  int RepetitionCount = 1;
  int MaximumRepetitionCount = 1;
  int AccumulatedRepetitionCount = 0; ///< in the ensemble before this frame
};

/// One drawn input, as the plan sees it.
struct PlannedInput
{
  int Port = 0;
  std::string SelectionKey; ///< the array and mesh selection (spt::GPUVolume)
  vtkMTimeType PropertyTime = 0;
  double Matrix[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  bool CellScalars = false;
  bool Shade = false;           ///< its property has Shade on
  bool GradientOpacity = false; ///< its property has a gradient opacity in use
  bool PointNormals = false;    ///< shaded with point normals: its vertex gradients are uploaded
};

/// What the scene of this frame holds.
struct FrameScene
{
  std::vector<PlannedInput> Inputs;
  vtkIdType DrawnCells = 0;
  int CellBatches = 0;
  bool Surfaces = false;        ///< translucent actors to draw
  bool Rebuilt = false;         ///< an input's cells changed since the last frame
  bool ParallelProjection = false;
  bool OpaqueGeometry = false;  ///< the renderer has opaque geometry besides volumes
  bool Parallel = false;        ///< depth compositing across ranks
  bool MeanInParticles = false; ///< the ensemble is one repetition without a sum
  vtkMTimeType CameraTime = 0;
  double AllocatedRenderTime = 0.0;  ///< VTK's time for this prop (seconds)
  double SecondsPerRepetition = 0.0; ///< measured by the last frame (0: unknown)
  std::vector<HalfSpace> Clip;       ///< the clipping planes (world), of every volume
  /// The rest of the key (surfaces, viewport, region, window), filled by the caller.
  EnsembleKey Key;
};

/// The plan of a frame.
struct FramePlan
{
  ShaderVariant Variant;
  EnsembleKey Key;
  bool AnalyticCoverage = false; ///< an analytic-coverage estimator (not in raster-limit mode)
  bool TrackLength = false;   ///< the track-length passes (serial, analytic coverage)
  bool Keep = false;          ///< add to the ensemble rather than restart it
  int Repetitions = 0;        ///< repetitions this frame adds
  bool Cells = false;         ///< cells to draw
  bool Anything = false;      ///< cells or surfaces to draw
  bool Direct = false;        ///< one repetition that is the image: no sum, no accumulation

  /// Whether the frame draws the coverage pass (once per ensemble).
  bool CoveragePass() const { return this->AnalyticCoverage && !this->Keep && this->Repetitions > 0; }
  /// Whether the float sum is cleared before the repetitions.
  bool ClearSum() const { return !this->Keep && !this->Direct; }
};

/// The frame's plan; lastKey is the key of the ensemble kept so far. (When
/// the plan does not keep the ensemble, its count goes back to 0.)
FramePlan PlanFrame(
  const FrameSettings& settings, const FrameScene& scene, const EnsembleKey& lastKey);

/**
 * What the ranks agreed on (sptDepthComposite.h) replaces the local
 * repetitions and keep/restart; a rank that would have kept its ensemble
 * while another restarts restarts too, with at most repetitionCount
 * repetitions.
 */
void ApplyAgreement(FramePlan& plan, const FrameAgreement& agreement, int repetitionCount);

/**
 * Repetitions composited across the ranks in one batch: all of the frame's
 * (allAtOnce) within a bound on the host memory they hold (24 bytes per
 * pixel and repetition, 256 MiB), else one.
 */
int CompositingBatch(bool allAtOnce, int repetitions, int regionPixels);

/**
 * This rank's terms of the frame agreement: the plan (accumulated: the
 * ensemble's count after PlanFrame), the image size, the compositing mode and
 * the camera's clipping range (window depths compare across ranks only under
 * the same projection).
 */
FrameTerms MakeFrameTerms(const FramePlan& plan, const FrameSettings& settings,
  vtkIdType drawnCells, int width, int height, int compositing, const double clippingRange[2]);
}

#endif
