#include "vtkStochasticTetrahedraMapper.h"

#include "vtkObjectFactory.h"

vtkAbstractObjectFactoryNewMacro(vtkStochasticTetrahedraMapper);

//------------------------------------------------------------------------------
vtkStochasticTetrahedraMapper::vtkStochasticTetrahedraMapper() = default;

//------------------------------------------------------------------------------
vtkStochasticTetrahedraMapper::~vtkStochasticTetrahedraMapper() = default;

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
