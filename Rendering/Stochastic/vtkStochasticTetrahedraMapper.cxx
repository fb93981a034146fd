#include "vtkStochasticTetrahedraMapper.h"

#include "vtkAlgorithm.h"
#include "vtkCompositeDataSet.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"

vtkAbstractObjectFactoryNewMacro(vtkStochasticTetrahedraMapper);

//------------------------------------------------------------------------------
vtkStochasticTetrahedraMapper::vtkStochasticTetrahedraMapper() = default;

//------------------------------------------------------------------------------
vtkStochasticTetrahedraMapper::~vtkStochasticTetrahedraMapper() = default;

//------------------------------------------------------------------------------
int vtkStochasticTetrahedraMapper::FillInputPortInformation(int port, vtkInformation* info)
{
  this->Superclass::FillInputPortInformation(port, info);
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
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
