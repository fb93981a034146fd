// The API and resources of vtkOpenGLStochasticTetrahedraMapper, and Render()
// as its steps; the frame's preparation is in
// vtkOpenGLStochasticTetrahedraMapperFrame.cxx, the passes in sptEnsemblePasses.
#include "vtkOpenGLStochasticTetrahedraMapperInternals.h"

#include "sptFramePlan.h"
#include "sptShaderVariant.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkOpenGLStochasticTetrahedraMapper);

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
      warning, UsesTrackLength(this->Estimator), this->PointNormals != 0);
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
  os << indent << "RandomNumberMode: " << (this->RandomNumberMode ? "On" : "Off") << "\n";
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
