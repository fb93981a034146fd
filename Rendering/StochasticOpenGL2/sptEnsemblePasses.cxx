#include "sptEnsemblePasses.h"

#include "sptDistributedEnsemble.h"
#include "sptEnsembleBuffers.h"
#include "sptGPUVolume.h"
#include "sptRandom.h"
#include "sptScopedPassState.h"
#include "sptTranslucentSurfaces.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkStochasticTetrahedraMapper.h"
#include "vtkTextureObject.h"
#include "vtkTimerLog.h"
#include "vtk_glew.h"

#include "sptClipPlanes.h"
#include "sptRandomNumbers.h"
#include "sptShadingFS.h"
#include "sptRasterLimitFS.h"
#include "sptStochasticTetrahedraFS.h"
#include "sptTransferFunctionTableFS.h"
#include "sptStochasticTetrahedraVS.h"

#include <algorithm>
#include <string>
#include <utility>

namespace spt
{
namespace
{
/// Row-major VTK matrix -> the column-major floats GLSL expects.
void UploadMatrix(vtkShaderProgram* program, const char* name, vtkMatrix4x4* matrix)
{
  vtkNew<vtkMatrix4x4> transposed;
  vtkMatrix4x4::Transpose(matrix, transposed);
  program->SetUniformMatrix(name, transposed);
}

const char* const SurfacesFailed =
  "The translucent surfaces' shader did not compile; nothing is drawn";
}

//------------------------------------------------------------------------------
EnsemblePasses::EnsemblePasses(
  EnsembleBuffers& ensemble, TranslucentSurfaces& surfaces, DistributedEnsemble& distributed)
  : Ensemble(ensemble)
  , Surfaces(surfaces)
  , Distributed(distributed)
{
}

//------------------------------------------------------------------------------
EnsemblePasses::~EnsemblePasses() = default;

//------------------------------------------------------------------------------
bool EnsemblePasses::Ready(
  EnsembleFrame& frame, const ProgramSource& coverageProgram, std::string& error)
{
  const FramePlan& plan = frame.Plan;
  if (plan.AnalyticCoverage && plan.Repetitions > 0 && (!plan.Keep || frame.Controller))
  {
    if (plan.Anything)
    {
      ShaderVariant coverage = plan.Variant;
      coverage.CoveragePass = true;
      frame.Coverage = coverageProgram(frame.Window, coverage);
      if (!frame.Coverage)
      {
        error = "The coverage pass's shader did not compile; nothing is drawn";
        return false;
      }
    }
    if (!this->Ensemble.AllocateCoverage())
    {
      error = "Could not allocate the coverage buffer (" + std::to_string(frame.Size[0]) + " x " +
        std::to_string(frame.Size[1]) + ")";
      return false;
    }
  }
  if (plan.TrackLength && plan.Cells && plan.Repetitions > 0)
  {
    ShaderVariant track = plan.Variant;
    track.TrackPass = true;
    frame.Track = this->ReadyProgram(frame.Window, track);
    if (!frame.Track)
    {
      error = "The track-length pass's shader did not compile; nothing is drawn";
      return false;
    }
  }
  // (Readied last: GetShaderDefines() is the particle program's where there is one.)
  if (plan.Cells && plan.Repetitions > 0)
  {
    frame.Program = this->ReadyProgram(frame.Window, plan.Variant);
    if (!frame.Program)
    {
      error = "The stochastic tetrahedra shader did not compile; nothing is drawn";
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
vtkShaderProgram* EnsemblePasses::ReadyProgram(
  vtkOpenGLRenderWindow* window, const ShaderVariant& variant)
{
  // Only the variant this scene needs is compiled; the shader cache keeps
  // one program per variant.
  const std::string defines = variant.Defines();
  this->ShaderDefines = defines;
  // The benchmark's raster limit: the same vertex stage, no fragment work.
  std::string fragment = variant.RasterLimit ? sptRasterLimitFS : sptStochasticTetrahedraFS;
  // The shading functions and the clipping code only in the variants that
  // use them (sptShadingFS.glsl, sptClipPlanes.glsl).
  const bool shading = variant.Shade || variant.GradientOpacity;
  const std::string clip = variant.ClipPlanes > 0 ? std::string(sptClipPlanes) : std::string();
  for (const auto& splice : { std::make_pair(std::string("//SPT::Defines"), defines),
         std::make_pair(std::string("//SPT::Random"), std::string(sptRandomNumbers)),
         std::make_pair(std::string("//SPT::Tables"), std::string(sptTransferFunctionTableFS)),
         std::make_pair(std::string("//SPT::Shading"), std::string(shading ? sptShadingFS : "")),
         std::make_pair(std::string("//SPT::Clip"), clip) })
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
bool EnsemblePasses::Run(
  const EnsembleFrame& frame, std::vector<std::string>& errors, double& secondsPerRepetition)
{
  const bool parallel = frame.Controller != nullptr;
  secondsPerRepetition = 0.0;
  // The passes set these; VTK's state comes back afterwards.
  vtkOpenGLState* state = frame.Window->GetState();
  const ScopedPassState saved(state);
  if (frame.Plan.ClearSum())
  {
    this->Ensemble.ClearSum();
  }
  // The opaque scene's depth, under this viewport, if it has any.
  if (frame.Plan.Variant.OpaqueDepth)
  {
    this->Ensemble.CaptureOpaqueDepth(frame.Origin[0], frame.Origin[1]);
  }
  // What all volumes share: the camera and the viewport.
  this->EyeToClip->DeepCopy(
    frame.Camera->GetProjectionTransformMatrix(frame.AspectRatio, -1.0, 1.0));
  vtkMatrix4x4::Invert(this->EyeToClip, this->ClipToEye);

  this->Ensemble.SetAnalyticCoverage(frame.Plan.AnalyticCoverage);
  bool ok = true;
  if (frame.Plan.CoveragePass())
  {
    ok = this->DrawCoverage(frame, errors);
    if (!ok && !parallel)
    {
      return false;
    }
  }
  if (frame.DrawsRepetitions())
  {
    ok = this->DrawRepetitions(frame, errors, secondsPerRepetition) && ok;
    if (!ok && !parallel)
    {
      return false;
    }
  }
  // The estimator's image over the scene: in parallel on rank 0 only, the
  // other ranks draw no volume (their compositor must not blend it twice).
  if (!parallel || frame.Controller->GetLocalProcessId() == 0)
  {
    const int count = frame.FirstRepetition + (frame.DrawsRepetitions() ? frame.Plan.Repetitions : 0);
    this->Ensemble.Composite(frame.TargetOrigin[0], frame.TargetOrigin[1], 1.0f / std::max(1, count));
  }
  return ok;
}

//------------------------------------------------------------------------------
bool EnsemblePasses::DrawCoverage(const EnsembleFrame& frame, std::vector<std::string>& errors)
{
  // The analytic-coverage estimators: once per ensemble, the optical depth of
  // every segment summed along each ray (sptEstimator.h). Kept while
  // progressive refinement adds repetitions: it does not depend on them.
  // (Its program and buffer were readied before the ranks' agreement.)
  ShaderVariant variant = frame.Plan.Variant;
  variant.CoveragePass = true;
  this->Ensemble.BeginCoverage();
  if (frame.Coverage)
  {
    frame.Window->GetShaderCache()->ReadyShaderProgram(frame.Coverage);
    this->SetViewUniforms(frame, frame.Coverage, variant);
    this->DrawVolumes(frame, frame.Coverage, variant);
  }
  bool ok = this->DrawSurfaces(frame, variant, 0);
  if (!ok)
  {
    errors.push_back(SurfacesFailed);
  }
  this->Ensemble.EndCoverage();
  // Optical depths add along a ray, whichever rank's cells they cross.
  if (frame.Controller && !this->Distributed.ReduceCoverage(frame.Controller, this->Ensemble))
  {
    errors.push_back("Parallel compositing: the coverage reduction failed");
    ok = false;
  }
  return ok;
}

//------------------------------------------------------------------------------
bool EnsemblePasses::DrawRepetitions(
  const EnsembleFrame& frame, std::vector<std::string>& errors, double& secondsPerRepetition)
{
  const bool parallel = frame.Controller != nullptr;
  const int repetitions = frame.Plan.Repetitions;
  if (frame.Program)
  {
    frame.Window->GetShaderCache()->ReadyShaderProgram(frame.Program);
    this->SetViewUniforms(frame, frame.Program, frame.Plan.Variant);
  }
  if (parallel && frame.Plan.TrackLength)
  {
    this->Distributed.BeginTrackFrame(frame.Controller, this->Ensemble.GetRegionPixels());
  }
  else if (parallel)
  {
    this->Distributed.BeginFrame(frame.Controller, this->Ensemble.GetRegionPixels(),
      CompositingBatch(frame.Compositing == vtkStochasticTetrahedraMapper::AllAtOnce, repetitions,
        this->Ensemble.GetRegionPixels()));
  }

  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  // One exact sample of the particle model each, all volumes' particles in
  // the same depth test.
  bool surfacesDrawn = true, composited = true;
  int trackBatch = 0; // repetitions stored since the last track pass
  for (int r = 0; r < repetitions; ++r)
  {
    const int repetition = frame.FirstRepetition + r;
    this->Ensemble.BeginRepetition();
    if (frame.Program)
    {
      frame.Window->GetShaderCache()->ReadyShaderProgram(frame.Program);
      frame.Program->SetUniformi("repetition", repetition);
      this->DrawVolumes(frame, frame.Program, frame.Plan.Variant);
    }
    const bool drawn = this->DrawSurfaces(frame, frame.Plan.Variant, repetition);
    if (parallel && frame.Plan.TrackLength)
    {
      // The ranks' nearest depths, then each rank's tracks up to them, added
      // on rank 0 (sptDistributedEnsemble.h). A rank whose surfaces failed
      // still runs every collective.
      this->Distributed.ReadRepetitionDepth(this->Ensemble, trackBatch++);
      this->Ensemble.EndRepetition(false);
      if (trackBatch == EnsembleBuffers::TrackBatch || r + 1 == repetitions)
      {
        const int count = std::exchange(trackBatch, 0);
        bool written = false;
        bool shared = this->Distributed.ShareTrackDepths(this->Ensemble, count, written);
        if (written && this->Ensemble.GetRegionPixels() > 0)
        {
          this->DrawTrack(frame, count, repetition + 1 - count);
        }
        else if (shared && !written)
        {
          errors.push_back("Could not allocate the track-length estimator's depths");
        }
        shared = shared && this->Distributed.ReduceTrack(this->Ensemble) && written;
        composited = shared && composited;
      }
    }
    else if (parallel)
    {
      // The ranks' particles meet in the sum (sptDistributedEnsemble.h).
      this->Distributed.ReadRepetition(this->Ensemble);
      this->Ensemble.EndRepetition(false);
      composited = this->Distributed.CompositeFullBatch(this->Ensemble) && composited;
    }
    else if (frame.Plan.TrackLength)
    {
      this->Ensemble.EndRepetition(false);
      if (!this->Ensemble.StoreParticleDepth(trackBatch++))
      {
        errors.push_back("Could not allocate the track-length estimator's depths");
        return false;
      }
      const int batch = trackBatch;
      if ((batch == EnsembleBuffers::TrackBatch || r + 1 == repetitions) &&
        !this->DrawTrack(frame, batch, repetition + 1 - std::exchange(trackBatch, 0)) && drawn)
      {
        errors.push_back(SurfacesFailed);
        return false;
      }
    }
    else
    {
      this->Ensemble.EndRepetition(!frame.Plan.Direct);
    }
    if (!drawn)
    {
      if (surfacesDrawn)
      {
        errors.push_back(SurfacesFailed);
      }
      surfacesDrawn = false;
      if (!parallel) // (in parallel the other ranks wait in the collectives)
      {
        return false;
      }
    }
  }
  if (parallel)
  {
    composited = this->Distributed.EndFrame(this->Ensemble) && composited;
    if (!composited)
    {
      errors.push_back("Parallel compositing: a collective failed; the image is incomplete");
    }
  }
  // Wait for the GPU so the time per repetition is real: it budgets the
  // repetitions of interactive renders.
  glFinish();
  timer->StopTimer();
  secondsPerRepetition = timer->GetElapsedTime() / repetitions;
  return surfacesDrawn && composited;
}

//------------------------------------------------------------------------------
bool EnsemblePasses::DrawTrack(const EnsembleFrame& frame, int count, int first)
{
  // Every cell and surface adds (c sigma, sigma) integrated up to each of the
  // batch's nearest particles into the sum (sptTrackLength.h), in one draw.
  ShaderVariant variant = frame.Plan.Variant;
  variant.TrackPass = true;
  this->Ensemble.BeginTrack();
  vtkTextureObject* const* depths = this->Ensemble.GetParticleDepths();
  if (frame.Track)
  {
    vtkShaderProgram* program = frame.Track;
    frame.Window->GetShaderCache()->ReadyShaderProgram(program);
    this->SetViewUniforms(frame, program, variant);
    UploadMatrix(program, "depthToEye", this->ClipToEye);
    const float size[2] = { float(frame.Size[0]), float(frame.Size[1]) };
    program->SetUniform2f("trackViewportSize", size);
    program->SetUniformi("trackCount", count);
    program->SetUniformi("repetition", first); // the batch's first: the cells' own particles
    for (int i = 0; i < 4; ++i)
    {
      depths[i]->Activate();
      const std::string name = "particleDepths" + std::to_string(i);
      program->SetUniformi(name.c_str(), depths[i]->GetTextureUnit());
    }
    this->DrawVolumes(frame, program, variant);
    for (int i = 0; i < 4; ++i)
    {
      depths[i]->Deactivate();
    }
  }
  // (The surfaces' program reads the batch's size as its repetition.)
  const bool drawn = this->DrawSurfaces(frame, variant, count, depths);
  this->Ensemble.EndTrack();
  return drawn;
}

//------------------------------------------------------------------------------
void EnsemblePasses::SetViewUniforms(
  const EnsembleFrame& frame, vtkShaderProgram* program, const ShaderVariant& of)
{
  UploadMatrix(program, "eyeToClip", this->EyeToClip);
  if (of.OpaqueDepth)
  {
    UploadMatrix(program, "clipToEye", this->ClipToEye);
    const float size[2] = { float(frame.Size[0]), float(frame.Size[1]) };
    program->SetUniform2f("viewportSize", size);
  }
  program->SetUniformf("nearDistance", static_cast<float>(frame.Camera->GetClippingRange()[0]));
  program->SetUniformi("seed", static_cast<int>(frame.Seed));
  if (of.ClipPlanes > 0 && !of.RasterLimit)
  {
    this->SetClipUniforms(frame, program);
  }
}

//------------------------------------------------------------------------------
void EnsemblePasses::SetClipUniforms(const EnsembleFrame& frame, vtkShaderProgram* program)
{
  // The planes from world to eye coordinates, where the shader's rays are
  // (in double; the view matrix is rigid, so distances are kept).
  vtkNew<vtkMatrix4x4> eyeToWorld;
  vtkMatrix4x4::Invert(frame.Camera->GetViewTransformMatrix(), eyeToWorld);
  float planes[MaximumClipPlanes][4];
  const int count = static_cast<int>(std::min<std::size_t>(frame.Clip.size(), MaximumClipPlanes));
  for (int k = 0; k < count; ++k)
  {
    const HalfSpace eye = TransformHalfSpace(frame.Clip[k], eyeToWorld->GetData());
    for (int i = 0; i < 3; ++i)
    {
      planes[k][i] = static_cast<float>(eye.Normal[i]);
    }
    planes[k][3] = static_cast<float>(eye.Offset);
  }
  program->SetUniform4fv("clipPlanes", count, planes);
}

//------------------------------------------------------------------------------
void EnsemblePasses::DrawVolumes(
  const EnsembleFrame& frame, vtkShaderProgram* program, const ShaderVariant& of)
{
  vtkTextureObject* opaqueDepth = of.OpaqueDepth ? this->Ensemble.GetOpaqueDepth() : nullptr;
  if (opaqueDepth)
  {
    opaqueDepth->Activate();
    program->SetUniformi("opaqueDepth", opaqueDepth->GetTextureUnit());
  }
  vtkOpenGLState* state = frame.Window->GetState();
  vtkMatrix4x4* worldToEye = frame.Camera->GetViewTransformMatrix();
  int cellOffset = frame.CellOffset; // no two volumes (or ranks) share random numbers
  for (const EnsembleFrame::Volume& volume : frame.Volumes)
  {
    volume.Cells->Draw(state, program, of, worldToEye, volume.Matrix, cellOffset);
    cellOffset += static_cast<int>(volume.Cells->GetNumberOfDrawnCells());
  }
  if (opaqueDepth)
  {
    opaqueDepth->Deactivate();
  }
}

//------------------------------------------------------------------------------
bool EnsemblePasses::DrawSurfaces(const EnsembleFrame& frame, const ShaderVariant& of,
  int repetition, vtkTextureObject* const* particleDepths)
{
  if (!frame.Surfaces)
  {
    return true;
  }
  this->Surfaces.SetFirstTriangle(frame.Controller
      ? spt::firstSurfaceTriangle(
          frame.Controller->GetLocalProcessId(), frame.Controller->GetNumberOfProcesses())
      : 0u);
  return this->Surfaces.Draw(frame.Window, of, this->EyeToClip, frame.Camera->GetViewTransformMatrix(),
      of.OpaqueDepth ? this->Ensemble.GetOpaqueDepth() : nullptr, repetition, frame.Seed,
      particleDepths);
}
}
