#include "sptGPUVolumes.h"

#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

namespace spt
{
//------------------------------------------------------------------------------
GPUVolume& GPUVolumes::operator[](int port)
{
  if (!this->Volumes[port])
  {
    this->Volumes[port].reset(new GPUVolume);
  }
  return *this->Volumes[port];
}

//------------------------------------------------------------------------------
bool GPUVolumes::Upload(const DrawnInput& input, vtkOpenGLRenderWindow* window, bool cache,
  bool cull, vtkIdType maximumCellsPerBatch, std::string& error, std::string& warning,
  bool trackLength, bool pointNormals)
{
  GPUVolume& gpu = (*this)[input.Port];
  if (!cache)
  {
    gpu.Invalidate();
  }
  return gpu.PrepareTables(input.Volume->GetProperty(), window, cull, error, warning, trackLength) &&
    gpu.UploadCells(window, maximumCellsPerBatch, error, pointNormals);
}

//------------------------------------------------------------------------------
template <typename Of>
vtkIdType GPUVolumes::Sum(Of of) const
{
  vtkIdType total = 0;
  for (const auto& gpu : this->Volumes)
  {
    total += gpu ? static_cast<vtkIdType>(of(*gpu)) : 0;
  }
  return total;
}

//------------------------------------------------------------------------------
vtkIdType GPUVolumes::GetNumberOfCellUploads() const
{
  return this->Sum([](const GPUVolume& v) { return v.GetNumberOfCellUploads(); });
}

//------------------------------------------------------------------------------
vtkIdType GPUVolumes::GetNumberOfTableUploads() const
{
  return this->Sum([](const GPUVolume& v) { return v.GetNumberOfTableUploads(); });
}

//------------------------------------------------------------------------------
vtkIdType GPUVolumes::GetGPUBytes() const
{
  return this->Sum([](const GPUVolume& v) { return v.GetGPUBytes(); });
}

//------------------------------------------------------------------------------
vtkIdType GPUVolumes::GetHostBytes() const
{
  return this->Sum([](const GPUVolume& v) { return v.GetHostBytes(); });
}

//------------------------------------------------------------------------------
void GPUVolumes::Describe(const std::vector<DrawnInput>& drawn, FrameScene& scene,
  std::vector<EnsembleFrame::Volume>& volumes)
{
  for (const DrawnInput& input : drawn)
  {
    GPUVolume& gpu = (*this)[input.Port];
    scene.Rebuilt = gpu.TakeChanged() || scene.Rebuilt;
    scene.DrawnCells += gpu.GetNumberOfDrawnCells();
    scene.CellBatches += gpu.GetNumberOfCellBatches();
    PlannedInput planned;
    planned.Port = input.Port;
    planned.SelectionKey = gpu.GetSelectionKey();
    planned.PropertyTime = input.Volume->GetProperty()->GetMTime();
    std::copy_n(input.Volume->GetMatrix()->GetData(), 16, planned.Matrix);
    planned.CellScalars = gpu.HasCellScalars();
    planned.Shade = gpu.GetShading().Shade;
    planned.GradientOpacity = gpu.GetShading().GradientOpacity;
    planned.PointNormals = gpu.HasVertexGradients();
    scene.Inputs.push_back(planned);
    volumes.push_back({ &gpu, input.Volume->GetMatrix() });
  }
}

//------------------------------------------------------------------------------
PixelRectangle GPUVolumes::ScreenRectangle(
  const std::vector<DrawnInput>& drawn, vtkMatrix4x4* worldToClip, int width, int height)
{
  vtkNew<vtkMatrix4x4> modelToClip;
  PixelRectangle covered;
  for (const DrawnInput& input : drawn)
  {
    const GPUVolume& gpu = (*this)[input.Port];
    if (gpu.GetNumberOfDrawnCells() > 0)
    {
      vtkMatrix4x4::Multiply4x4(worldToClip, input.Volume->GetMatrix(), modelToClip);
      covered = Union(
        covered, spt::ScreenRectangle(gpu.GetBounds(), modelToClip->GetData(), width, height));
    }
  }
  return covered;
}

//------------------------------------------------------------------------------
void GPUVolumes::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& gpu : this->Volumes)
  {
    if (gpu)
    {
      gpu->ReleaseGraphicsResources(window);
    }
  }
}

//------------------------------------------------------------------------------
void GPUVolumes::PrintSelf(std::ostream& os, vtkIndent indent) const
{
  for (int port = 0; port < MaximumNumberOfPorts; ++port)
  {
    if (this->Volumes[port])
    {
      os << indent << "Port " << port << ": " << this->Volumes[port]->GetNumberOfDrawnCells()
         << " cells on the GPU\n";
    }
  }
}
}
