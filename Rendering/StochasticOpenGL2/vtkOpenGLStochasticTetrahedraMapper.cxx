#include "vtkOpenGLStochasticTetrahedraMapper.h"

#include "sptCompositeLeaves.h"
#include "sptDepthPeelingCall.h"
#include "sptDistributedEnsemble.h"
#include "sptEnsembleBuffers.h"
#include "sptEnsemblePasses.h"
#include "sptFramePlan.h"
#include "sptGPUVolumes.h"
#include "sptScreenBounds.h"
#include "sptRendererQueries.h"
#include "sptShaderVariant.h"
#include "sptTranslucentSurfaces.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkOpenGLStochasticTetrahedraMapper);

//------------------------------------------------------------------------------
struct vtkOpenGLStochasticTetrahedraMapper::Internals
{
  spt::GPUVolumes Volumes; // by input port
  spt::EnsembleBuffers Ensemble;
  spt::TranslucentSurfaces Surfaces; // AddTranslucentActor's, in the same buffer
  spt::DistributedEnsemble Distributed; // depth compositing across the Controller's ranks
  spt::EnsemblePasses Passes{ Ensemble, Surfaces, Distributed };
  spt::EnsembleKey LastKey;
  spt::DepthPeelingCall::Record Peel; // the last frame of VTK's depth peeling drawn
  vtkOpenGLRenderWindow* Window = nullptr;
  double SecondsPerRepetition = 0.0;
  std::vector<DrawnInput> Inputs; // drawn this frame
  bool WarnedParallelTrack = false;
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
  for (const DrawnInput& input : this->ResolveDrawnInputs(volume))
  {
    vtkDataObject* data = this->GetInputDataObject(input.Port, 0);
    std::string error, warning;
    const bool ready = internal.Volumes[input.Port].PrepareMesh(
      data, this->GetScalarSelection(input.Port, data), error, warning);
    this->ReportInput(input, ready, error, warning);
    if (ready)
    {
      internal.Inputs.push_back(input);
    }
  }
  return !internal.Inputs.empty();
}

//------------------------------------------------------------------------------
bool vtkOpenGLStochasticTetrahedraMapper::UploadVolumes(vtkOpenGLRenderWindow* window)
{
  Internals& internal = *this->Internal;
  std::vector<DrawnInput> uploaded;
  for (const DrawnInput& input : internal.Inputs)
  {
    std::string error, warning;
    const bool ready = internal.Volumes.Upload(input, window,
      (this->Specializations & UploadCache) != 0,
      (this->Specializations & CullTransparentCells) != 0, this->MaximumCellsPerBatch, error,
      warning, UsesTrackLength(this->Estimator));
    this->ReportInput(input, ready, error, warning);
    if (ready)
    {
      uploaded.push_back(input);
    }
  }
  internal.Inputs = uploaded;
  return !internal.Inputs.empty();
}

//------------------------------------------------------------------------------
void vtkOpenGLStochasticTetrahedraMapper::Render(vtkRenderer* renderer, vtkVolume* volume)
{
  Internals& internal = *this->Internal;
  // Inside VTK's dual depth peeling of volumes: the whole image once per
  // frame, into the peel's front layer (sptDepthPeelingCall.h).
  spt::DepthPeelingCall peel(
    this, vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()), volume, internal.Peel);
  if (!peel.Draws())
  {
    return;
  }
  // Depth compositing across ranks: every rank must reach the frame agreement
  // once per frame, whatever happens to it before, or the others would wait
  // for it in a collective; after it, every rank runs every collective.
  const bool parallel = this->ParallelCompositing != NoCompositing &&
    spt::DistributedEnsemble::IsParallel(this->Controller);
  this->CompositedBytes = 0;
  internal.Distributed.ResetBytes();
  spt::EnsembleFrame frame;
  frame.Controller = parallel ? this->Controller : nullptr;
  // 1.-3. The inputs, their cells on the GPU, the frame's plan and programs:
  // nothing a collective waits for.
  const bool ready = this->PrepareFrame(renderer, volume, frame);
  frame.TargetOrigin[0] = peel.TargetX(frame.Origin[0]);
  frame.TargetOrigin[1] = peel.TargetY(frame.Origin[1]);
  if (parallel && !this->AgreeOnFrame(ready, frame))
  {
    return;
  }
  if (!ready)
  {
    return;
  }
  // 4.-6. The passes (sptEnsemblePasses.h).
  std::vector<std::string> errors;
  double secondsPerRepetition = 0.0;
  const bool drawn = internal.Passes.Run(frame, errors, secondsPerRepetition);
  for (const std::string& error : errors)
  {
    vtkErrorMacro(<< error << ".");
  }
  if (frame.DrawsRepetitions() && (drawn || parallel))
  {
    internal.SecondsPerRepetition = secondsPerRepetition;
    this->AccumulatedRepetitionCount += frame.Plan.Repetitions;
  }
  this->CompositedBytes = internal.Distributed.GetBytes();
}

//------------------------------------------------------------------------------
bool vtkOpenGLStochasticTetrahedraMapper::PrepareFrame(
  vtkRenderer* renderer, vtkVolume* volume, spt::EnsembleFrame& frame)
{
  Internals& internal = *this->Internal;
  // A rank that owns no cells draws nothing but takes part.
  const bool emptyRank = frame.Controller && spt::HasNoCells(this->GetInputDataObject(0, 0));
  // 1. Tetrahedra and scalars of every input (no GL needed: bad input is
  //    reported first).
  if (emptyRank)
  {
    internal.Inputs.clear();
  }
  else if (!this->PrepareVolumes(volume))
  {
    return false;
  }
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
  if (UsesTrackLength(this->Estimator) && frame.Controller && !internal.WarnedParallelTrack)
  {
    vtkWarningMacro("The track-length estimator is not composited across ranks yet; "
                    "stratified-coverage is used in parallel.");
    internal.WarnedParallelTrack = true;
  }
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

//------------------------------------------------------------------------------
void vtkOpenGLStochasticTetrahedraMapper::GetScreenRegion(int region[4])
{
  std::copy(this->Internal->LastKey.Region, this->Internal->LastKey.Region + 4, region);
}

//------------------------------------------------------------------------------
vtkShaderProgram* vtkOpenGLStochasticTetrahedraMapper::ReadyCoverageProgram(
  vtkOpenGLRenderWindow* window, const spt::ShaderVariant& variant)
{
  return this->Internal->Passes.ReadyProgram(window, variant);
}

//------------------------------------------------------------------------------
bool vtkOpenGLStochasticTetrahedraMapper::GetLastImage(vtkImageData* image)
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
  internal.Volumes.ReleaseGraphicsResources(window);
  internal.Ensemble.ReleaseGraphicsResources(window);
  internal.Surfaces.ReleaseGraphicsResources(window);
  internal.LastKey = spt::EnsembleKey();
  internal.Window = nullptr;
  this->AccumulatedRepetitionCount = 0;
}

//------------------------------------------------------------------------------
std::string vtkOpenGLStochasticTetrahedraMapper::GetShaderDefines()
{
  return this->Internal->Passes.GetShaderDefines();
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
vtkIdType vtkOpenGLStochasticTetrahedraMapper::GetNumberOfTrackPasses()
{
  return static_cast<vtkIdType>(this->Internal->Ensemble.GetNumberOfTrackPasses());
}

//------------------------------------------------------------------------------
vtkIdType vtkOpenGLStochasticTetrahedraMapper::GetNumberOfCoveragePasses()
{
  return static_cast<vtkIdType>(this->Internal->Ensemble.GetNumberOfCoveragePasses());
}

//------------------------------------------------------------------------------
vtkIdType vtkOpenGLStochasticTetrahedraMapper::GetNumberOfCellUploads()
{
  return this->Internal->Volumes.GetNumberOfCellUploads();
}

//------------------------------------------------------------------------------
vtkIdType vtkOpenGLStochasticTetrahedraMapper::GetNumberOfTableUploads()
{
  return this->Internal->Volumes.GetNumberOfTableUploads();
}

//------------------------------------------------------------------------------
vtkIdType vtkOpenGLStochasticTetrahedraMapper::GetGPUMemoryInBytes()
{
  return static_cast<vtkIdType>(this->Internal->Ensemble.GetGPUBytes()) +
    static_cast<vtkIdType>(this->Internal->Surfaces.GetGPUBytes()) +
    this->Internal->Volumes.GetGPUBytes();
}

//------------------------------------------------------------------------------
vtkIdType vtkOpenGLStochasticTetrahedraMapper::GetHostMemoryInBytes()
{
  return this->Internal->Volumes.GetHostBytes();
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
  this->Internal->Volumes.PrintSelf(os, indent);
}
