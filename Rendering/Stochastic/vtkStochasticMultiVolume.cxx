#include "vtkStochasticMultiVolume.h"

#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkTetrahedraVolumeMapper.h"

#include <algorithm>

vtkStandardNewMacro(vtkStochasticMultiVolume);

//------------------------------------------------------------------------------
vtkStochasticMultiVolume::vtkStochasticMultiVolume() = default;
vtkStochasticMultiVolume::~vtkStochasticMultiVolume() = default;

//------------------------------------------------------------------------------
double* vtkStochasticMultiVolume::GetBounds()
{
  vtkMath::UninitializeBounds(this->Bounds);
  auto* unstructured = vtkUnstructuredGridVolumeMapper::SafeDownCast(this->Mapper);
  if (!unstructured)
  {
    // Another mapper: VTK's own rule (vtkGPUVolumeRayCastMapper).
    return this->Superclass::GetBounds();
  }
  unstructured->Update();
  bool first = true;
  for (const auto& entry : this->Volumes)
  {
    double data[6];
    const bool has = vtkTetrahedraVolumeMapper::ComputeInputBounds(unstructured, entry.first, data);
    if (!entry.second || !has)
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
