#include "vtkStochasticTetrahedraMapper.h"

#include "vtkAlgorithm.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"

#include <algorithm>

vtkAbstractObjectFactoryNewMacro(vtkStochasticTetrahedraMapper);

//------------------------------------------------------------------------------
vtkStochasticTetrahedraMapper::vtkStochasticTetrahedraMapper()
{
  // Port 0 is the one volume; ports 1... are the further volumes of a vtkMultiVolume.
  this->SetNumberOfInputPorts(MaximumNumberOfInputs);
  std::fill(this->InputComponents, this->InputComponents + MaximumNumberOfInputs, -1);
}

//------------------------------------------------------------------------------
vtkStochasticTetrahedraMapper::~vtkStochasticTetrahedraMapper() = default;

//------------------------------------------------------------------------------
int vtkStochasticTetrahedraMapper::FillInputPortInformation(int port, vtkInformation* info)
{
  this->Superclass::FillInputPortInformation(port, info);
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  if (port > 0)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkStochasticTetrahedraMapper::GetInputBounds(int port, double bounds[6])
{
  if (port < 0 || port >= this->GetNumberOfInputPorts() ||
    this->GetNumberOfInputConnections(port) == 0)
  {
    return false;
  }
  vtkDataObject* input = this->GetInputDataObject(port, 0);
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

//------------------------------------------------------------------------------
void vtkStochasticTetrahedraMapper::SelectInputScalarArray(
  int port, const char* name, int association, int component)
{
  if (port < 0 || port >= MaximumNumberOfInputs || !name)
  {
    vtkErrorMacro("SelectInputScalarArray: port " << port << " is not one of 0.."
                                                  << MaximumNumberOfInputs - 1
                                                  << " or the name is empty.");
    return;
  }
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS &&
    association != vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    vtkErrorMacro("SelectInputScalarArray: the association must be points or cells.");
    return;
  }
  this->SetInputArrayToProcess(port, port, 0, association, name);
  this->InputComponents[port] = component < 0 ? -1 : component;
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkStochasticTetrahedraMapper::GetInputScalarArray(
  int port, const char*& name, int& association, int& component)
{
  if (port < 0 || port >= MaximumNumberOfInputs)
  {
    return false;
  }
  vtkInformation* info = this->GetInputArrayInformation(port);
  if (!info || !info->Has(vtkDataObject::FIELD_NAME()) ||
    !info->Has(vtkAlgorithm::INPUT_PORT()) || info->Get(vtkAlgorithm::INPUT_PORT()) != port)
  {
    return false;
  }
  name = info->Get(vtkDataObject::FIELD_NAME());
  association = info->Has(vtkDataObject::FIELD_ASSOCIATION())
    ? info->Get(vtkDataObject::FIELD_ASSOCIATION())
    : vtkDataObject::FIELD_ASSOCIATION_POINTS;
  component = this->InputComponents[port];
  return name != nullptr;
}

//------------------------------------------------------------------------------
double* vtkStochasticTetrahedraMapper::GetBounds()
{
  auto* composite = vtkCompositeDataSet::SafeDownCast(this->GetInputDataObject(0, 0));
  if (!composite)
  {
    return this->Superclass::GetBounds();
  }
  composite->GetBounds(this->Bounds);
  return this->Bounds;
}

//------------------------------------------------------------------------------
bool vtkStochasticTetrahedraMapper::GetEnsembleImage(vtkImageData*)
{
  return false;
}

//------------------------------------------------------------------------------
const char* vtkStochasticTetrahedraMapper::GetDepthModeName(int mode)
{
  switch (mode)
  {
    case Exact:
      return "Exact";
    case Front:
      return "Front";
    case Middle:
      return "Middle";
    case Back:
      return "Back";
    default:
      return "Unknown";
  }
}

//------------------------------------------------------------------------------
void vtkStochasticTetrahedraMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DepthMode: " << GetDepthModeName(this->DepthMode) << "\n";
  os << indent << "RepetitionCount: " << this->RepetitionCount << "\n";
  os << indent << "MaximumRepetitionCount: " << this->MaximumRepetitionCount << "\n";
  os << indent << "ProgressiveRefinement: " << (this->ProgressiveRefinement ? "On" : "Off")
     << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "ArrayComponent: " << this->ArrayComponent << "\n";
  os << indent << "NumberOfDrawnCells: " << this->NumberOfDrawnCells << "\n";
  os << indent << "AccumulatedRepetitionCount: " << this->AccumulatedRepetitionCount << "\n";
}
