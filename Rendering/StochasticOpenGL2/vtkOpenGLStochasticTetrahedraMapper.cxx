#include "vtkOpenGLStochasticTetrahedraMapper.h"

#include "sptDistributedEnsemble.h"
#include "sptEnsembleBuffers.h"
#include "sptEnsembleKey.h"
#include "sptGPUVolume.h"
#include "sptScreenBounds.h"
#include "sptRendererQueries.h"
#include "sptShaderVariant.h"
#include "sptTranslucentSurfaces.h"

#include "vtkCamera.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkMultiVolume.h"
#include "vtkStochasticMultiVolume.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGridBase.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkSmartPointer.h"
#include "vtk_glew.h"

#include "sptRandomNumbers.h"
#include "sptRasterLimitFS.h"
#include "sptStochasticTetrahedraFS.h"
#include "sptStochasticTetrahedraVS.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>

vtkStandardNewMacro(vtkOpenGLStochasticTetrahedraMapper);

namespace
{
/// Whether data (a dataset or a composite of them) holds no cell at all.
bool HasNoCells(vtkDataObject* data)
{
  if (auto* dataset = vtkDataSet::SafeDownCast(data))
  {
    return dataset->GetNumberOfCells() == 0;
  }
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    return composite->GetNumberOfCells() == 0;
  }
  return data == nullptr;
}

/// Row-major VTK matrix -> the column-major floats GLSL expects.
void UploadMatrix(vtkShaderProgram* program, const char* name, vtkMatrix4x4* matrix)
{
  vtkNew<vtkMatrix4x4> transposed;
  vtkMatrix4x4::Transpose(matrix, transposed);
  program->SetUniformMatrix(name, transposed);
}

}

//------------------------------------------------------------------------------
struct vtkOpenGLStochasticTetrahedraMapper::Internals
{
  std::unique_ptr<spt::GPUVolume> Volumes[MaximumNumberOfInputs]; // by input port
  spt::EnsembleBuffers Ensemble;
  spt::TranslucentSurfaces Surfaces; // AddTranslucentActor's, in the same buffer
  spt::DistributedEnsemble Distributed; // depth compositing across the Controller's ranks
  spt::EnsembleKey LastKey;
  vtkOpenGLRenderWindow* Window = nullptr;
  double SecondsPerRepetition = 0.0;
  bool WarnedPlainVolume = false;
  bool WarnedParallelTrack = false;
  std::string ShaderDefines; // of the last program readied

  /// An input that is drawn this frame.
  struct DrawnInput
  {
    int Port;
    vtkVolume* Volume; // gives the property and the matrix
  };
  std::vector<DrawnInput> Inputs;

  /// of(volume) summed over every input's volume (the counters and sizes).
  template <typename Of>
  vtkIdType Sum(Of of) const
  {
    vtkIdType total = 0;
    for (const auto& gpu : this->Volumes)
    {
      total += gpu ? static_cast<vtkIdType>(of(*gpu)) : 0;
    }
    return total;
  }

  spt::GPUVolume& Volume(int port)
  {
    if (!this->Volumes[port])
    {
      this->Volumes[port].reset(new spt::GPUVolume);
    }
    return *this->Volumes[port];
  }
};

//------------------------------------------------------------------------------
vtkOpenGLStochasticTetrahedraMapper::vtkOpenGLStochasticTetrahedraMapper()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkOpenGLStochasticTetrahedraMapper::~vtkOpenGLStochasticTetrahedraMapper() = default;

//------------------------------------------------------------------------------
bool vtkOpenGLStochasticTetrahedraMapper::PrepareVolumes(vtkVolume* volume)
{
  Internals& internal = *this->Internal;
  internal.Inputs.clear();
  auto* multiVolume = vtkMultiVolume::SafeDownCast(volume);
  for (int port = 0; port < this->GetNumberOfInputPorts(); ++port)
  {
    if (this->GetNumberOfInputConnections(port) == 0)
    {
      continue;
    }
    if (!multiVolume && port > 0)
    {
      if (!internal.WarnedPlainVolume)
      {
        vtkWarningMacro("Input port " << port << " is connected, but a plain vtkVolume shows "
                                      << "port 0 only; use a vtkStochasticMultiVolume.");
        internal.WarnedPlainVolume = true;
      }
      continue;
    }
    // (vtkMultiVolume::GetVolume reports an error itself for a missing port.)
    auto* ours = vtkStochasticMultiVolume::SafeDownCast(multiVolume);
    vtkVolume* shownBy =
      ours ? ours->FindVolumeOfPort(port) : (multiVolume ? multiVolume->GetVolume(port) : volume);
    if (!shownBy)
    {
      vtkErrorMacro("Input port " << port << " has no vtkVolume in the vtkMultiVolume "
                                  << "(SetVolume(volume, " << port << ")); it is not drawn.");
      continue;
    }
    if (port > 0)
    {
      this->GetInputAlgorithm(port, 0)->Update(); // vtkVolume::Update updates port 0
    }
    vtkDataObject* data = this->GetInputDataObject(port, 0);
    std::string error, warning;
    const bool ready =
      internal.Volume(port).PrepareMesh(data, this->GetScalarSelection(port, data), error, warning);
    const std::string where = multiVolume ? "port " + std::to_string(port) : "this volume";
    if (!warning.empty())
    {
      vtkWarningMacro(<< (multiVolume ? where + ": " : "") << warning);
    }
    if (!ready && !error.empty())
    {
      vtkErrorMacro("Nothing is drawn for " << where << ": " << error << ".");
    }
    if (ready)
    {
      internal.Inputs.push_back({ port, shownBy });
    }
  }
  return !internal.Inputs.empty();
}

//------------------------------------------------------------------------------
bool vtkOpenGLStochasticTetrahedraMapper::UploadVolumes(vtkOpenGLRenderWindow* window)
{
  Internals& internal = *this->Internal;
  std::vector<Internals::DrawnInput> uploaded;
  for (const Internals::DrawnInput& input : internal.Inputs)
  {
    spt::GPUVolume& gpu = internal.Volume(input.Port);
    if (!(this->Specializations & UploadCache))
    {
      gpu.Invalidate();
    }
    std::string error, warning;
    const bool ready = gpu.PrepareTables(input.Volume->GetProperty(), window,
                         (this->Specializations & CullTransparentCells) != 0, error, warning,
                         UsesTrackLength(this->Estimator)) &&
      gpu.UploadCells(window, this->MaximumCellsPerBatch, error);
    const bool multi = internal.Inputs.size() > 1 || input.Port > 0;
    if (!warning.empty())
    {
      vtkWarningMacro(<< (multi ? "port " + std::to_string(input.Port) + ": " : "") << warning);
    }
    if (!ready)
    {
      vtkErrorMacro("Nothing is drawn for "
        << (multi ? "port " + std::to_string(input.Port) : "this volume") << ": " << error << ".");
      continue;
    }
    uploaded.push_back(input);
  }
  internal.Inputs = uploaded;
  return !internal.Inputs.empty();
}

//------------------------------------------------------------------------------
void vtkOpenGLStochasticTetrahedraMapper::Render(vtkRenderer* renderer, vtkVolume* volume)
{
  Internals& internal = *this->Internal;
  // Depth compositing across ranks: every rank must reach the frame agreement
  // (below) once per frame, whatever happens to it before, or the others
  // would wait for it in a collective.
  const bool parallel = this->ParallelCompositing != NoCompositing &&
    spt::DistributedEnsemble::IsParallel(this->Controller);
  this->CompositedBytes = 0;
  internal.Distributed.ResetBytes();
  spt::FrameTerms terms;
  spt::FrameAgreement agreement;
  auto abortFrame = [&]() {
    if (parallel)
    {
      terms.Failed = 1;
      internal.Distributed.Agree(this->Controller, terms, agreement);
      this->CompositedBytes = internal.Distributed.GetBytes();
    }
  };
  // A rank that owns no cells draws nothing but takes part.
  const bool emptyRank = parallel && HasNoCells(this->GetInputDataObject(0, 0));
  // 1. Tetrahedra and scalars of every input (no GL needed: bad input is
  //    reported first).
  if (emptyRank)
  {
    internal.Inputs.clear();
  }
  else if (!this->PrepareVolumes(volume))
  {
    abortFrame();
    return;
  }
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!window)
  {
    vtkErrorMacro("Needs an OpenGL render window.");
    abortFrame();
    return;
  }
  if (internal.Window && internal.Window != window)
  {
    this->ReleaseGraphicsResources(internal.Window);
  }
  internal.Window = window;

  // 2. Transfer-function tables and cells on the GPU (cached), and the
  //    translucent actors' triangles, if any.
  if (!emptyRank && !this->UploadVolumes(window))
  {
    abortFrame();
    return;
  }
  const bool surfaces =
    internal.Surfaces.Prepare(window, renderer, this->TranslucentActors, this);
  bool rebuilt = false;
  this->NumberOfDrawnCells = 0;
  this->NumberOfCellBatches = 0;
  for (const Internals::DrawnInput& input : internal.Inputs)
  {
    rebuilt = internal.Volume(input.Port).TakeChanged() || rebuilt;
    this->NumberOfDrawnCells += internal.Volume(input.Port).GetNumberOfDrawnCells();
    this->NumberOfCellBatches += internal.Volume(input.Port).GetNumberOfCellBatches();
  }

  int width, height, x, y;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
  if (width <= 0 || height <= 0 || !internal.Ensemble.Resize(window, width, height))
  {
    vtkErrorMacro("Could not allocate the ensemble buffers (" << width << " x " << height << ").");
    abortFrame();
    return;
  }

  // The shader variant: only what this scene uses (sptShaderVariant.h).
  vtkCamera* camera = renderer->GetActiveCamera();
  spt::ShaderVariant variant;
  variant.DepthMode = this->DepthMode;
  variant.ParallelProjection = camera->GetParallelProjection() != 0;
  variant.OpaqueDepth = spt::HasOpaqueGeometry(renderer);
  variant.CellScalars = true;
  for (const Internals::DrawnInput& input : internal.Inputs)
  {
    // One program draws every volume: the cell variant only when all are.
    variant.CellScalars = variant.CellScalars && internal.Volume(input.Port).HasCellScalars();
  }
  // Cells numbered from an offset: several volumes, or one in several batches.
  // In parallel every rank numbers its cells after the lower ranks' (the
  // agreement's offset), so that no two ranks share random numbers.
  variant.MultiVolume = internal.Inputs.size() > 1 || this->NumberOfCellBatches > 1 || parallel;
  variant.RasterLimit = this->RasterLimitMode;
  variant.Stratified = IsStratified(this->Estimator);
  // The raster limit measures rasterization alone: no coverage pass.
  const bool exactCoverage = UsesExactCoverage(this->Estimator) && !this->RasterLimitMode;
  // The track-length pass after each repetition's particles (serial only:
  // in parallel each rank would need the ranks' composited nearest depth
  // back before its pass; there it is the stratified-coverage estimator).
  const bool track = UsesTrackLength(this->Estimator) && exactCoverage && !parallel;
  if (UsesTrackLength(this->Estimator) && parallel && !internal.WarnedParallelTrack)
  {
    vtkWarningMacro("The track-length estimator is not composited across ranks yet; "
                    "stratified-coverage is used in parallel.");
    internal.WarnedParallelTrack = true;
  }
  if (!(this->Specializations & ShaderVariants))
  {
    variant.OpaqueDepth = true; // the most general program
    variant.CellScalars = false;
    variant.MultiVolume = true;
  }

  // Restart the ensemble when anything it depends on changed.
  spt::EnsembleKey key;
  key.Settings = variant.Defines() + "/" + std::to_string(this->Seed) + "/" +
    GetEstimatorName(this->Estimator);
  key.Times = { camera->GetMTime() };
  for (const Internals::DrawnInput& input : internal.Inputs)
  {
    key.Settings += "|" + std::to_string(input.Port) + ":" +
      internal.Volume(input.Port).GetSelectionKey();
    key.Times.push_back(input.Volume->GetProperty()->GetMTime());
    // The matrix by value, not by time: ParaView's LOD prop (vtkLODProp3D)
    // sets the same matrix on its inner volume, modifying both, every render.
    const double* matrix = input.Volume->GetMatrix()->GetData();
    key.Matrices.insert(key.Matrices.end(), matrix, matrix + 16);
  }
  internal.Surfaces.AddToKey(key);
  const int viewport[4] = { x, y, width, height };
  std::copy(viewport, viewport + 4, key.Viewport);
  // Where the volumes can show: every pass is scissored to it.
  if (this->Specializations & ScreenRegion)
  {
    this->ComputeScreenRegion(renderer, width, height, key.Region);
  }
  else
  {
    key.Region[0] = key.Region[1] = 0;
    key.Region[2] = width;
    key.Region[3] = height;
  }
  internal.Ensemble.SetRegion(key.Region);
  key.Window = window;
  // (A single repetition kept without a sum, below, cannot be added to.)
  bool keep = this->ProgressiveRefinement && !rebuilt && key == internal.LastKey &&
    this->AccumulatedRepetitionCount > 0 && !internal.Ensemble.IsMeanInParticles();
  if (!keep)
  {
    this->AccumulatedRepetitionCount = 0;
  }
  internal.LastKey = key;

  // While interacting, VTK allots a time per prop: fit the repetitions to it.
  int repetitions = this->RepetitionCount;
  if (internal.SecondsPerRepetition > 0.0)
  {
    const double affordable = volume->GetAllocatedRenderTime() / internal.SecondsPerRepetition;
    repetitions = std::max(1, std::min(repetitions, static_cast<int>(affordable)));
  }
  if (keep)
  {
    repetitions = std::min(repetitions,
      this->MaximumRepetitionCount - this->AccumulatedRepetitionCount);
  }
  // One repetition that nothing will add to is the mean itself: no sum to
  // clear, no accumulation pass (EnsembleBuffers, "When one repetition...").
  // (In parallel the ranks' particles meet in the sum: never direct.)
  const bool anything = this->NumberOfDrawnCells > 0 || surfaces;
  const bool direct = (this->Specializations & DirectSingleRepetition) &&
    !this->ProgressiveRefinement && repetitions == 1 && anything && !parallel && !track;

  // The programs, before the agreement: a rank whose shader fails says so there.
  vtkShaderProgram* program = nullptr;
  spt::ShaderVariant trackVariant = variant;
  trackVariant.TrackPass = true;
  vtkShaderProgram* trackProgram = nullptr;
  if (track && this->NumberOfDrawnCells > 0 && repetitions > 0)
  {
    trackProgram = this->ReadyProgram(window, trackVariant);
    if (!trackProgram)
    {
      vtkErrorMacro("The track-length pass's shader did not compile; nothing is drawn.");
      return;
    }
  }
  if (this->NumberOfDrawnCells > 0 && repetitions > 0)
  {
    program = this->ReadyProgram(window, variant);
    if (!program)
    {
      vtkErrorMacro("The stochastic tetrahedra shader did not compile; nothing is drawn.");
      abortFrame();
      return;
    }
  }

  // The frame agreement (parallel only): the same size, settings and
  // repetitions on every rank, the union of their regions, this rank's first
  // cell number; or every rank aborts the frame.
  int cellNumberOffset = 0;
  if (parallel)
  {
    terms.Width = width;
    terms.Height = height;
    terms.Seed = this->Seed;
    terms.Estimator = this->Estimator;
    terms.DepthMode = this->DepthMode;
    terms.Compositing = this->ParallelCompositing;
    terms.Repetitions = repetitions;
    terms.Keep = keep;
    terms.Accumulated = this->AccumulatedRepetitionCount;
    std::copy(key.Region, key.Region + 4, terms.Region);
    terms.DrawnCells = this->NumberOfDrawnCells;
    const double* clipping = camera->GetClippingRange();
    std::memcpy(&terms.NearBits, clipping, sizeof(terms.NearBits));
    std::memcpy(&terms.FarBits, clipping + 1, sizeof(terms.FarBits));
    const bool agreed = internal.Distributed.Agree(this->Controller, terms, agreement);
    this->CompositedBytes = internal.Distributed.GetBytes();
    if (!agreed)
    {
      vtkErrorMacro("Parallel compositing: " << agreement.Error << ".");
      this->AccumulatedRepetitionCount = 0;
      internal.LastKey = spt::EnsembleKey(); // the next frame starts afresh
      return;
    }
    internal.Ensemble.SetRegion(agreement.Region);
    repetitions = agreement.Repetitions;
    cellNumberOffset = static_cast<int>(agreement.CellOffset);
    if (keep && !agreement.Keep)
    {
      this->AccumulatedRepetitionCount = 0;
      repetitions = std::min(this->RepetitionCount, agreement.Repetitions);
    }
    keep = agreement.Keep;
  }

  // The ensemble's passes set these; VTK's state comes back afterwards.
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglViewport savedViewport(state);
  vtkOpenGLState::ScopedglScissor savedScissor(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlend(state);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  vtkOpenGLState::ScopedglDepthFunc savedDepthFunc(state);
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedBlending(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable savedCulling(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglEnableDisable savedScissorTest(state, GL_SCISSOR_TEST);
  if (!keep && !direct)
  {
    internal.Ensemble.ClearSum();
  }

  // 3. The opaque scene's depth, under this viewport, if it has any.
  if (variant.OpaqueDepth)
  {
    internal.Ensemble.CaptureOpaqueDepth(x, y);
  }

  // What all volumes share: the camera and the viewport.
  vtkNew<vtkMatrix4x4> eyeToClip, clipToEye;
  eyeToClip->DeepCopy(
    camera->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1.0, 1.0));
  vtkMatrix4x4::Invert(eyeToClip, clipToEye);
  vtkMatrix4x4* worldToEye = camera->GetViewTransformMatrix();
  auto setViewUniforms = [&](vtkShaderProgram* program, const spt::ShaderVariant& of) {
    UploadMatrix(program, "eyeToClip", eyeToClip);
    if (of.OpaqueDepth)
    {
      UploadMatrix(program, "clipToEye", clipToEye);
      const float size[2] = { float(width), float(height) };
      program->SetUniform2f("viewportSize", size);
    }
    program->SetUniformf("nearDistance", static_cast<float>(camera->GetClippingRange()[0]));
    program->SetUniformi("seed", static_cast<int>(this->Seed));
  };
  // Every volume's cells, with program (already bound and set up).
  auto drawVolumes = [&](vtkShaderProgram* program, const spt::ShaderVariant& of) {
    vtkTextureObject* opaqueDepth = of.OpaqueDepth ? internal.Ensemble.GetOpaqueDepth() : nullptr;
    if (opaqueDepth)
    {
      opaqueDepth->Activate();
      program->SetUniformi("opaqueDepth", opaqueDepth->GetTextureUnit());
    }
    int cellOffset = cellNumberOffset; // no two volumes (or ranks) share random numbers
    for (const Internals::DrawnInput& input : internal.Inputs)
    {
      spt::GPUVolume& gpu = internal.Volume(input.Port);
      gpu.Draw(state, program, of, worldToEye, input.Volume->GetMatrix(), cellOffset);
      cellOffset += static_cast<int>(gpu.GetNumberOfDrawnCells());
    }
    if (opaqueDepth)
    {
      opaqueDepth->Deactivate();
    }
  };
  // The translucent actors, into the same buffer (their own program; none
  // without them).
  auto drawSurfaces = [&](const spt::ShaderVariant& of, int repetition) {
    return !surfaces ||
      internal.Surfaces.Draw(window, of, eyeToClip, worldToEye,
        of.OpaqueDepth ? internal.Ensemble.GetOpaqueDepth() : nullptr, repetition, this->Seed);
  };

  // The track-length estimator's pass after a batch of repetitions (their
  // nearest particles' depths stored by StoreParticleDepth): every cell and
  // surface adds (c sigma, sigma) integrated up to each repetition's nearest
  // particle into the sum (sptTrackLength.h), one draw for the whole batch.
  auto drawTrack = [&](int count, int first) {
    internal.Ensemble.BeginTrack();
    vtkTextureObject* const* depths = internal.Ensemble.GetParticleDepths();
    if (trackProgram)
    {
      window->GetShaderCache()->ReadyShaderProgram(trackProgram);
      setViewUniforms(trackProgram, trackVariant);
      UploadMatrix(trackProgram, "depthToEye", clipToEye);
      const float size[2] = { float(width), float(height) };
      trackProgram->SetUniform2f("trackViewportSize", size);
      trackProgram->SetUniformi("trackCount", count);
      trackProgram->SetUniformi("repetition", first); // the batch's first: its own particles

      for (int i = 0; i < 4; ++i)
      {
        depths[i]->Activate();
        const std::string name = "particleDepths" + std::to_string(i);
        trackProgram->SetUniformi(name.c_str(), depths[i]->GetTextureUnit());
      }
      drawVolumes(trackProgram, trackVariant);
      for (int i = 0; i < 4; ++i)
      {
        depths[i]->Deactivate();
      }
    }
    const bool drawn = !surfaces ||
      internal.Surfaces.Draw(window, trackVariant, eyeToClip, worldToEye,
        trackVariant.OpaqueDepth ? internal.Ensemble.GetOpaqueDepth() : nullptr, count,
        this->Seed, depths);
    internal.Ensemble.EndTrack();
    return drawn;
  };
  int trackBatch = 0; // repetitions stored since the last track pass

  // 4. The exact-coverage estimators: once per ensemble, the optical depth of
  // every segment summed along each ray (sptEstimator.h). Kept while
  // progressive refinement adds repetitions: it does not depend on them.
  internal.Ensemble.SetExactCoverage(exactCoverage);
  if (exactCoverage && !keep && repetitions > 0)
  {
    spt::ShaderVariant coverageVariant = variant;
    coverageVariant.CoveragePass = true;
    vtkShaderProgram* coverage =
      anything ? this->ReadyProgram(window, coverageVariant) : nullptr;
    if (anything && !coverage)
    {
      vtkErrorMacro("The coverage pass's shader did not compile; nothing is drawn.");
      return;
    }
    if (!internal.Ensemble.BeginCoverage())
    {
      vtkErrorMacro("Could not allocate the coverage buffer (" << width << " x " << height << ").");
      return;
    }
    if (coverage)
    {
      setViewUniforms(coverage, coverageVariant);
      drawVolumes(coverage, coverageVariant);
    }
    const bool drawn = drawSurfaces(coverageVariant, 0);
    internal.Ensemble.EndCoverage();
    // Optical depths add along a ray, whichever rank's cells they cross.
    if (parallel && !internal.Distributed.ReduceCoverage(this->Controller, internal.Ensemble))
    {
      vtkErrorMacro("Parallel compositing: the coverage reduction failed.");
    }
    if (!drawn)
    {
      vtkErrorMacro("The translucent surfaces' shader did not compile; nothing is drawn.");
      if (!parallel) // (in parallel the other ranks wait in the collectives below)
      {
        return;
      }
    }
  }

  if (repetitions > 0 && (anything || parallel))
  {
    if (program)
    {
      window->GetShaderCache()->ReadyShaderProgram(program);
      setViewUniforms(program, variant);
    }
    if (parallel)
    {
      // AllAtOnce: the whole frame in one batch, within a bound on the host
      // memory it holds (24 bytes per pixel and repetition).
      const long long perRepetition = 24LL * std::max(1, internal.Ensemble.GetRegionPixels());
      const int batch = this->ParallelCompositing == AllAtOnce
        ? static_cast<int>(std::min<long long>(repetitions, std::max(1LL, (256LL << 20) / perRepetition)))
        : 1;
      internal.Distributed.BeginFrame(this->Controller, internal.Ensemble.GetRegionPixels(), batch);
    }

    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    // 5. The repetitions: one exact sample of the particle model each, all
    //    volumes' particles in the same depth test.
    bool composited = true;
    for (int r = 0; r < repetitions; ++r)
    {
      internal.Ensemble.BeginRepetition();
      if (program)
      {
        window->GetShaderCache()->ReadyShaderProgram(program);
        program->SetUniformi("repetition", this->AccumulatedRepetitionCount + r);
        drawVolumes(program, variant);
      }
      const bool surfacesDrawn = drawSurfaces(variant, this->AccumulatedRepetitionCount + r);
      if (parallel)
      {
        // The ranks' particles meet in the sum (sptDistributedEnsemble.h).
        internal.Distributed.ReadRepetition(internal.Ensemble);
        internal.Ensemble.EndRepetition(false);
        composited = internal.Distributed.CompositeFullBatch(internal.Ensemble) && composited;
      }
      else if (track)
      {
        internal.Ensemble.EndRepetition(false);
        if (!internal.Ensemble.StoreParticleDepth(trackBatch++))
        {
          vtkErrorMacro("Could not allocate the track-length depths (" << width << " x " << height << ").");
          return;
        }
        const int batch = trackBatch;
        if ((batch == spt::EnsembleBuffers::TrackBatch || r + 1 == repetitions) &&
          !drawTrack(batch, this->AccumulatedRepetitionCount + r + 1 - std::exchange(trackBatch, 0)))
        {
          vtkErrorMacro("The translucent surfaces' track shader did not compile; nothing is drawn.");
          return;
        }
      }
      else
      {
        internal.Ensemble.EndRepetition(!direct);
      }
      if (!surfacesDrawn)
      {
        vtkErrorMacro("The translucent surfaces' shader did not compile; nothing is drawn.");
        if (!parallel) // (in parallel the other ranks wait in the collectives)
        {
          return;
        }
        composited = false;
      }
    }
    if (parallel)
    {
      composited = internal.Distributed.EndFrame(internal.Ensemble) && composited;
      this->CompositedBytes = internal.Distributed.GetBytes();
      if (!composited)
      {
        vtkErrorMacro("Parallel compositing: a collective failed; the image is incomplete.");
      }
    }
    // Wait for the GPU so the time per repetition is real: it budgets the
    // repetitions of interactive renders.
    glFinish();
    timer->StopTimer();
    internal.SecondsPerRepetition = timer->GetElapsedTime() / repetitions;
    this->AccumulatedRepetitionCount += repetitions;
  }

  // 6. The estimator's image over the scene: in parallel on rank 0 only, the
  // other ranks draw no volume (their compositor must not blend it twice).
  if (!parallel || this->Controller->GetLocalProcessId() == 0)
  {
    internal.Ensemble.Composite(x, y, 1.0f / std::max(1, this->AccumulatedRepetitionCount));
  }
}

//------------------------------------------------------------------------------
void vtkOpenGLStochasticTetrahedraMapper::ComputeScreenRegion(
  vtkRenderer* renderer, int width, int height, int region[4])
{
  Internals& internal = *this->Internal;
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> worldToClip, modelToClip;
  worldToClip->DeepCopy(
    camera->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1.0, 1.0));
  vtkMatrix4x4::Multiply4x4(worldToClip, camera->GetViewTransformMatrix(), worldToClip);
  spt::PixelRectangle covered;
  for (const Internals::DrawnInput& input : internal.Inputs)
  {
    const spt::GPUVolume& gpu = internal.Volume(input.Port);
    if (gpu.GetNumberOfDrawnCells() > 0)
    {
      vtkMatrix4x4::Multiply4x4(worldToClip, input.Volume->GetMatrix(), modelToClip);
      covered = spt::Union(
        covered, spt::ScreenRectangle(gpu.GetBounds(), modelToClip->GetData(), width, height));
    }
  }
  double surfaceBounds[6];
  if (internal.Surfaces.GetBounds(surfaceBounds))
  {
    covered = spt::Union(
      covered, spt::ScreenRectangle(surfaceBounds, worldToClip->GetData(), width, height));
  }
  region[0] = covered.X0;
  region[1] = covered.Y0;
  region[2] = covered.X1;
  region[3] = covered.Y1;
}

//------------------------------------------------------------------------------
void vtkOpenGLStochasticTetrahedraMapper::GetScreenRegion(int region[4])
{
  std::copy(this->Internal->LastKey.Region, this->Internal->LastKey.Region + 4, region);
}

//------------------------------------------------------------------------------
vtkShaderProgram* vtkOpenGLStochasticTetrahedraMapper::ReadyProgram(
  vtkOpenGLRenderWindow* window, const spt::ShaderVariant& variant)
{
  // Only the variant this scene needs is compiled; the shader cache keeps
  // one program per variant.
  this->Internal->ShaderDefines = variant.Defines();
  // The benchmark's raster limit: the same vertex stage, no fragment work.
  std::string fragment = variant.RasterLimit ? sptRasterLimitFS : sptStochasticTetrahedraFS;
  for (const auto& splice : { std::make_pair(std::string("//SPT::Defines"), this->Internal->ShaderDefines),
         std::make_pair(std::string("//SPT::Random"), std::string(sptRandomNumbers)) })
  {
    const std::size_t at = fragment.find(splice.first);
    if (at != std::string::npos)
    {
      fragment.replace(at, splice.first.size(), splice.second);
    }
  }
  return window->GetShaderCache()->ReadyShaderProgram(
    sptStochasticTetrahedraVS, fragment.c_str(), "");
}

//------------------------------------------------------------------------------
bool vtkOpenGLStochasticTetrahedraMapper::GetEnsembleImage(vtkImageData* image)
{
  if (!image || this->AccumulatedRepetitionCount == 0 || !this->Internal->Window)
  {
    return false;
  }
  this->Internal->Window->MakeCurrent();
  return this->Internal->Ensemble.DownloadMean(
    image, 1.0f / this->AccumulatedRepetitionCount);
}

//------------------------------------------------------------------------------
void vtkOpenGLStochasticTetrahedraMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  Internals& internal = *this->Internal;
  for (auto& gpu : internal.Volumes)
  {
    if (gpu)
    {
      gpu->ReleaseGraphicsResources(window);
    }
  }
  internal.Ensemble.ReleaseGraphicsResources(window);
  internal.Surfaces.ReleaseGraphicsResources(window);
  internal.LastKey = spt::EnsembleKey();
  internal.Window = nullptr;
  this->AccumulatedRepetitionCount = 0;
}

//------------------------------------------------------------------------------
std::string vtkOpenGLStochasticTetrahedraMapper::GetShaderDefines()
{
  return this->Internal->ShaderDefines;
}

//------------------------------------------------------------------------------
std::string vtkOpenGLStochasticTetrahedraMapper::GetSurfaceShaderDefines()
{
  return this->Internal->Surfaces.GetShaderDefines();
}

//------------------------------------------------------------------------------
vtkIdType vtkOpenGLStochasticTetrahedraMapper::GetNumberOfSurfaceDraws()
{
  return static_cast<vtkIdType>(this->Internal->Surfaces.GetNumberOfDraws());
}

//------------------------------------------------------------------------------
vtkIdType vtkOpenGLStochasticTetrahedraMapper::GetNumberOfSurfaceUploads()
{
  return static_cast<vtkIdType>(this->Internal->Surfaces.GetNumberOfUploads());
}

//------------------------------------------------------------------------------
vtkIdType vtkOpenGLStochasticTetrahedraMapper::GetNumberOfDrawnTriangles()
{
  return this->Internal->Surfaces.GetNumberOfTriangles();
}

//------------------------------------------------------------------------------
vtkIdType vtkOpenGLStochasticTetrahedraMapper::GetNumberOfAccumulationPasses()
{
  return static_cast<vtkIdType>(this->Internal->Ensemble.GetNumberOfAccumulationPasses());
}

//------------------------------------------------------------------------------
vtkIdType vtkOpenGLStochasticTetrahedraMapper::GetNumberOfCoveragePasses()
{
  return static_cast<vtkIdType>(this->Internal->Ensemble.GetNumberOfCoveragePasses());
}

//------------------------------------------------------------------------------
vtkIdType vtkOpenGLStochasticTetrahedraMapper::GetNumberOfTrackPasses()
{
  return static_cast<vtkIdType>(this->Internal->Ensemble.GetNumberOfTrackPasses());
}

//------------------------------------------------------------------------------
vtkIdType vtkOpenGLStochasticTetrahedraMapper::GetNumberOfCellUploads()
{
  return this->Internal->Sum([](const spt::GPUVolume& v) { return v.GetNumberOfCellUploads(); });
}

//------------------------------------------------------------------------------
vtkIdType vtkOpenGLStochasticTetrahedraMapper::GetNumberOfTableUploads()
{
  return this->Internal->Sum([](const spt::GPUVolume& v) { return v.GetNumberOfTableUploads(); });
}

//------------------------------------------------------------------------------
vtkIdType vtkOpenGLStochasticTetrahedraMapper::GetGPUMemoryInBytes()
{
  return static_cast<vtkIdType>(this->Internal->Ensemble.GetGPUBytes()) +
    static_cast<vtkIdType>(this->Internal->Surfaces.GetGPUBytes()) +
    this->Internal->Sum([](const spt::GPUVolume& v) { return v.GetGPUBytes(); });
}

//------------------------------------------------------------------------------
vtkIdType vtkOpenGLStochasticTetrahedraMapper::GetHostMemoryInBytes()
{
  return this->Internal->Sum([](const spt::GPUVolume& v) { return v.GetHostBytes(); });
}

//------------------------------------------------------------------------------
void vtkOpenGLStochasticTetrahedraMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumCellsPerBatch: " << this->MaximumCellsPerBatch << "\n";
  os << indent << "NumberOfCellBatches: " << this->NumberOfCellBatches << "\n";
  os << indent << "Specializations: " << this->Specializations << "\n";
  os << indent << "RasterLimitMode: " << (this->RasterLimitMode ? "On" : "Off") << "\n";
  os << indent << "ShaderDefines (last render): " << this->GetShaderDefines() << "\n";
  int region[4];
  this->GetScreenRegion(region);
  os << indent << "ScreenRegion (last render): [" << region[0] << ", " << region[2] << ") x ["
     << region[1] << ", " << region[3] << ")\n";
  os << indent << "NumberOfAccumulationPasses: " << this->GetNumberOfAccumulationPasses() << "\n";
  os << indent << "NumberOfCoveragePasses: " << this->GetNumberOfCoveragePasses() << "\n";
  os << indent << "NumberOfTrackPasses: " << this->GetNumberOfTrackPasses() << "\n";
  os << indent << "SurfaceShaderDefines (last render): " << this->GetSurfaceShaderDefines() << "\n";
  os << indent << "NumberOfSurfaceDraws: " << this->GetNumberOfSurfaceDraws() << "\n";
  os << indent << "NumberOfSurfaceUploads: " << this->GetNumberOfSurfaceUploads() << "\n";
  os << indent << "NumberOfDrawnTriangles: " << this->GetNumberOfDrawnTriangles() << "\n";
  os << indent << "NumberOfCellUploads: " << this->GetNumberOfCellUploads() << "\n";
  os << indent << "NumberOfTableUploads: " << this->GetNumberOfTableUploads() << "\n";
  os << indent << "GPUMemoryInBytes: " << this->GetGPUMemoryInBytes() << "\n";
  os << indent << "HostMemoryInBytes: " << this->GetHostMemoryInBytes() << "\n";
  for (int port = 0; port < MaximumNumberOfInputs; ++port)
  {
    if (this->Internal->Volumes[port])
    {
      os << indent << "Port " << port << ": " << this->Internal->Volumes[port]->GetNumberOfDrawnCells()
         << " cells on the GPU\n";
    }
  }
}
