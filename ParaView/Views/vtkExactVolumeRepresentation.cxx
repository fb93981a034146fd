#include "vtkExactVolumeRepresentation.h"

#include "sptViewTranslucentSurfaces.h"

#include "vtkExactTetrahedraMapper.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkExactVolumeRepresentation);

//------------------------------------------------------------------------------
vtkExactVolumeRepresentation::vtkExactVolumeRepresentation() = default;

//------------------------------------------------------------------------------
vtkExactVolumeRepresentation::~vtkExactVolumeRepresentation()
{
  this->Surfaces.reset(); // hands the mapper no surface while this is still its owner
}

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
vtkTetrahedraVolumeMapper* vtkExactVolumeRepresentation::GetTetrahedraMapper()
{
  return this->GetExactMapper();
}

//------------------------------------------------------------------------------
void vtkExactVolumeRepresentation::GiveTranslucentActors(const std::vector<vtkActor*>& actors)
{
  spt::GiveTranslucentActors(this->ExactMapper.GetPointer(), actors);
}

//------------------------------------------------------------------------------
void vtkExactVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ExactMapper: " << this->ExactMapper.GetPointer() << "\n";
}
