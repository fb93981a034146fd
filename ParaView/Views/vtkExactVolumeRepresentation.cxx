#include "vtkExactVolumeRepresentation.h"

#include "vtkColorTransferFunction.h"
#include "vtkExactTetrahedraMapper.h"
#include "vtkObjectFactory.h"
#include "vtkVolumeProperty.h"

vtkStandardNewMacro(vtkExactVolumeRepresentation);

//------------------------------------------------------------------------------
vtkExactVolumeRepresentation::vtkExactVolumeRepresentation() = default;

//------------------------------------------------------------------------------
vtkExactVolumeRepresentation::~vtkExactVolumeRepresentation() = default;

//------------------------------------------------------------------------------
void vtkExactVolumeRepresentation::SetExactMapper(vtkExactTetrahedraMapper* mapper)
{
  if (this->ExactMapper == mapper)
  {
    return;
  }
  this->ExactMapper = mapper;
  this->AddVolumeMapper(GetExactMapperName(), mapper);
  this->SetActiveVolumeMapper(GetExactMapperName());
  this->Modified();
}

//------------------------------------------------------------------------------
vtkExactTetrahedraMapper* vtkExactVolumeRepresentation::GetExactMapper()
{
  if (!this->ExactMapper)
  {
    this->SetExactMapper(vtkSmartPointer<vtkExactTetrahedraMapper>::New());
  }
  return this->ExactMapper;
}

//------------------------------------------------------------------------------
void vtkExactVolumeRepresentation::UpdateMapperParameters()
{
  this->GetExactMapper(); // a representation made without its proxy has one too
  this->Superclass::UpdateMapperParameters();
  // A vector array shows the colour map's choice: its magnitude or one component.
  vtkColorTransferFunction* colors =
    this->Property ? this->Property->GetRGBTransferFunction(0) : nullptr;
  if (colors)
  {
    this->ExactMapper->SetArrayComponent(
      colors->GetVectorMode() == vtkScalarsToColors::COMPONENT ? colors->GetVectorComponent()
                                                               : -1);
  }
}

//------------------------------------------------------------------------------
void vtkExactVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ExactMapper: " << this->ExactMapper.GetPointer() << "\n";
}
