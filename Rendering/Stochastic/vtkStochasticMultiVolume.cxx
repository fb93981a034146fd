#include "vtkStochasticMultiVolume.h"

#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkStochasticTetrahedraMapper.h"

#include <algorithm>

vtkStandardNewMacro(vtkStochasticMultiVolume);

//------------------------------------------------------------------------------
vtkStochasticMultiVolume::vtkStochasticMultiVolume() = default;
vtkStochasticMultiVolume::~vtkStochasticMultiVolume() = default;

//------------------------------------------------------------------------------
double* vtkStochasticMultiVolume::GetBounds()
{
  vtkMath::UninitializeBounds(this->Bounds);
  auto* mapper = vtkStochasticTetrahedraMapper::SafeDownCast(this->Mapper);
  if (!mapper)
  {
    // Another mapper: VTK's own rule (vtkGPUVolumeRayCastMapper).
    return this->Superclass::GetBounds();
  }
  mapper->Update();
  bool first = true;
  for (const auto& entry : this->Volumes)
  {
    double data[6];
    if (!entry.second || !mapper->GetInputBounds(entry.first, data))
    {
      continue;
    }
    entry.second->ComputeMatrix();
    const std::array<double, 6> world = this->ComputeAABounds(data, entry.second->GetMatrix());
    for (int i = 0; i < 3; ++i)
    {
      this->Bounds[2 * i] = first ? world[2 * i] : std::min(this->Bounds[2 * i], world[2 * i]);
      this->Bounds[2 * i + 1] =
        first ? world[2 * i + 1] : std::max(this->Bounds[2 * i + 1], world[2 * i + 1]);
    }
    first = false;
  }
  return this->Bounds;
}

//------------------------------------------------------------------------------
void vtkStochasticMultiVolume::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
