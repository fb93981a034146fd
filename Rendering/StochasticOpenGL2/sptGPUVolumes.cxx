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
