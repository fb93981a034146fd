#include "vtkStochasticMultiVolume.h"

#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkStochasticTetrahedraMapper.h"

#include <algorithm>

vtkStandardNewMacro(vtkStochasticMultiVolume);

namespace
{
/// Bounds of the input on port of another unstructured-grid mapper with one
/// input per port (vtkExactTetrahedraMapper): false when it has none.
bool InputBounds(vtkAbstractVolumeMapper* mapper, int port, double bounds[6])
{
  if (port < 0 || port >= mapper->GetNumberOfInputPorts() ||
    mapper->GetNumberOfInputConnections(port) == 0)
  {
    return false;
  }
  vtkDataObject* input = mapper->GetInputDataObject(port, 0);
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
  {
    composite->GetBounds(bounds);
  }
  else if (auto* dataset = vtkDataSet::SafeDownCast(input))
  {
    dataset->GetBounds(bounds);
  }
  else
  {
    return false;
  }
  return vtkMath::AreBoundsInitialized(bounds);
}
}

//------------------------------------------------------------------------------
vtkStochasticMultiVolume::vtkStochasticMultiVolume() = default;
vtkStochasticMultiVolume::~vtkStochasticMultiVolume() = default;

//------------------------------------------------------------------------------
double* vtkStochasticMultiVolume::GetBounds()
{
  vtkMath::UninitializeBounds(this->Bounds);
  auto* mapper = vtkStochasticTetrahedraMapper::SafeDownCast(this->Mapper);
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
    const bool has = mapper ? mapper->GetInputBounds(entry.first, data)
                            : InputBounds(unstructured, entry.first, data);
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
