// The frame's preparation of vtkOpenGLStochasticTetrahedraMapper: the inputs
// and their GPU data, the frame's plan (sptFramePlan.h), its programs, and the
// ranks' agreement. Render() (vtkOpenGLStochasticTetrahedraMapper.cxx) runs
// these steps, then the passes (sptEnsemblePasses.h).
#include "vtkOpenGLStochasticTetrahedraMapperInternals.h"

#include "sptCompositeLeaves.h"
#include "sptFramePlan.h"
#include "sptRendererQueries.h"
#include "sptScreenBounds.h"
#include "sptShaderVariant.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"

#include <algorithm>
#include <string>

//------------------------------------------------------------------------------
bool vtkOpenGLStochasticTetrahedraMapper::PrepareFrame(
  vtkRenderer* renderer, vtkVolume* volume, spt::EnsembleFrame& frame)
{
  Internals& internal = *this->Internal;
  // A rank that owns no cells draws nothing but takes part.
  const bool emptyRank = frame.Controller && spt::HasNoCells(this->GetInputDataObject(0, 0));
  // 1. Tetrahedra and scalars of every input (no GL needed: bad input is
  //    reported first), and the clipping planes, which clip every input.
  if (!this->GetClipHalfSpaces(frame.Clip))
  {
    return false;
  }
  if (emptyRank)
  {
    internal.Inputs.clear();
  }
  else if (!this->PrepareVolumes(volume))
  {
    return false;
  }
  this->WarnUnmodelledLighting(renderer, internal.Inputs);
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!window)
  {
    vtkErrorMacro("Needs an OpenGL render window.");
    return false;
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
    return false;
  }
  frame.Surfaces = internal.Surfaces.Prepare(window, renderer, this->TranslucentActors, this);
  renderer->GetTiledSizeAndOrigin(frame.Size, frame.Size + 1, frame.Origin, frame.Origin + 1);
  if (frame.Size[0] <= 0 || frame.Size[1] <= 0 ||
    !internal.Ensemble.Resize(window, frame.Size[0], frame.Size[1]))
  {
    vtkErrorMacro("Could not allocate the ensemble buffers (" << frame.Size[0] << " x "
                                                              << frame.Size[1] << ").");
    return false;
  }
  frame.Window = window;
  frame.Camera = renderer->GetActiveCamera();
  frame.AspectRatio = renderer->GetTiledAspectRatio();
  frame.Seed = this->Seed;
  frame.Compositing = this->ParallelCompositing;

  // 3. The frame's plan (sptFramePlan.h) and its programs.
  this->PlanThisFrame(renderer, volume, frame);
  // Before the agreement: a rank whose shader fails, or whose coverage
  // buffer cannot be allocated, says so there and every rank aborts.
  std::string error;
  const bool ready = internal.Passes.Ready(frame,
    [this](vtkOpenGLRenderWindow* w, const spt::ShaderVariant& variant) {
      return this->ReadyCoverageProgram(w, variant);
    },
    error);
  if (!ready)
  {
    vtkErrorMacro(<< error << ".");
  }
  return ready;
}

//------------------------------------------------------------------------------
spt::FrameSettings vtkOpenGLStochasticTetrahedraMapper::GetFrameSettings() const
{
  spt::FrameSettings settings;
  settings.DepthMode = this->DepthMode;
  settings.Estimator = this->Estimator;
  settings.Seed = this->Seed;
  settings.RasterLimit = this->RasterLimitMode;
  settings.RandomNumbers = this->RandomNumberMode;
  settings.ShaderVariants = (this->Specializations & ShaderVariants) != 0;
  settings.DirectSingleRepetition = (this->Specializations & DirectSingleRepetition) != 0;
  settings.ProgressiveRefinement = this->ProgressiveRefinement;
  settings.RepetitionCount = this->RepetitionCount;
  settings.MaximumRepetitionCount = this->MaximumRepetitionCount;
  settings.AccumulatedRepetitionCount = this->AccumulatedRepetitionCount;
  return settings;
}

//------------------------------------------------------------------------------
void vtkOpenGLStochasticTetrahedraMapper::PlanThisFrame(
  vtkRenderer* renderer, vtkVolume* volume, spt::EnsembleFrame& frame)
{
  Internals& internal = *this->Internal;
  spt::FrameScene scene;
  internal.Volumes.Describe(internal.Inputs, scene, frame.Volumes);
  this->NumberOfDrawnCells = scene.DrawnCells;
  this->NumberOfCellBatches = scene.CellBatches;
  scene.Surfaces = frame.Surfaces;
  scene.ParallelProjection = frame.Camera->GetParallelProjection() != 0;
  scene.OpaqueGeometry = spt::HasOpaqueGeometry(renderer);
  scene.Parallel = frame.Controller != nullptr;
  scene.MeanInParticles = internal.Ensemble.IsMeanInParticles();
  scene.CameraTime = frame.Camera->GetMTime();
  scene.AllocatedRenderTime = volume->GetAllocatedRenderTime();
  scene.SecondsPerRepetition = internal.SecondsPerRepetition;
  scene.Clip = frame.Clip;
  internal.Surfaces.AddToKey(scene.Key);
  const int viewport[4] = { frame.Origin[0], frame.Origin[1], frame.Size[0], frame.Size[1] };
  std::copy(viewport, viewport + 4, scene.Key.Viewport);
  // Where the volumes can show: every pass is scissored to it.
  const int whole[4] = { 0, 0, frame.Size[0], frame.Size[1] };
  std::copy(whole, whole + 4, scene.Key.Region);
  if (this->Specializations & ScreenRegion)
  {
    this->ComputeScreenRegion(renderer, frame.Size[0], frame.Size[1], scene.Key.Region);
  }
  scene.Key.Window = frame.Window;

  frame.Plan = spt::PlanFrame(this->GetFrameSettings(), scene, internal.LastKey);
  internal.Ensemble.SetRegion(frame.Plan.Key.Region);
  if (!frame.Plan.Keep)
  {
    this->AccumulatedRepetitionCount = 0;
  }
  frame.FirstRepetition = this->AccumulatedRepetitionCount;
  internal.LastKey = frame.Plan.Key;
}

//------------------------------------------------------------------------------
bool vtkOpenGLStochasticTetrahedraMapper::AgreeOnFrame(bool ready, spt::EnsembleFrame& frame)
{
  // The same size, settings and repetitions on every rank, the union of
  // their regions, this rank's first cell number; or every rank aborts the
  // frame. A rank that is not ready only says so.
  Internals& internal = *this->Internal;
  spt::FrameTerms terms;
  if (ready)
  {
    terms = spt::MakeFrameTerms(frame.Plan, this->GetFrameSettings(), this->NumberOfDrawnCells,
      frame.Size[0], frame.Size[1], this->ParallelCompositing, frame.Camera->GetClippingRange());
  }
  terms.Failed = ready ? 0 : 1;
  spt::FrameAgreement agreement;
  const bool agreed = internal.Distributed.Agree(this->Controller, terms, agreement);
  this->CompositedBytes = internal.Distributed.GetBytes();
  if (!ready)
  {
    return false;
  }
  if (!agreed)
  {
    vtkErrorMacro("Parallel compositing: " << agreement.Error << ".");
    this->AccumulatedRepetitionCount = 0;
    internal.LastKey = spt::EnsembleKey(); // the next frame starts afresh
    return false;
  }
  internal.Ensemble.SetRegion(agreement.Region);
  frame.CellOffset = static_cast<int>(agreement.CellOffset);
  spt::ApplyAgreement(frame.Plan, agreement, this->RepetitionCount);
  if (!frame.Plan.Keep)
  {
    this->AccumulatedRepetitionCount = 0;
  }
  frame.FirstRepetition = this->AccumulatedRepetitionCount;
  return true;
}

//------------------------------------------------------------------------------
void vtkOpenGLStochasticTetrahedraMapper::ComputeScreenRegion(
  vtkRenderer* renderer, int width, int height, int region[4])
{
  Internals& internal = *this->Internal;
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> worldToClip;
  worldToClip->DeepCopy(
    camera->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1.0, 1.0));
  vtkMatrix4x4::Multiply4x4(worldToClip, camera->GetViewTransformMatrix(), worldToClip);
  spt::PixelRectangle covered =
    internal.Volumes.ScreenRectangle(internal.Inputs, worldToClip, width, height);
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

