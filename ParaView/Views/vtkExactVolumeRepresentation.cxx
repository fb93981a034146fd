#include "vtkExactVolumeRepresentation.h"

#include "sptViewTranslucentSurfaces.h"

#include "vtkColorTransferFunction.h"
#include "vtkExactTetrahedraMapper.h"
#include "vtkObjectFactory.h"
#include "vtkVolumeProperty.h"

vtkStandardNewMacro(vtkExactVolumeRepresentation);

//------------------------------------------------------------------------------
vtkExactVolumeRepresentation::vtkExactVolumeRepresentation()
{
  this->Surfaces.reset(new spt::ViewTranslucentSurfaces(this,
    [this](const std::vector<vtkActor*>& actors)
    { spt::GiveTranslucentActors(this->ExactMapper.GetPointer(), actors); }));
}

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
bool vtkExactVolumeRepresentation::AddToView(vtkView* view)
{
  if (!this->Superclass::AddToView(view))
  {
    return false;
  }
  this->Surfaces->Attach(view);
  return true;
}

//------------------------------------------------------------------------------
bool vtkExactVolumeRepresentation::RemoveFromView(vtkView* view)
{
  this->Surfaces->Detach();
  return this->Superclass::RemoveFromView(view);
}

//------------------------------------------------------------------------------
void vtkExactVolumeRepresentation::SetTranslucentSurfaces(int enabled)
{
  if (this->Surfaces->GetEnabled() != (enabled != 0))
  {
    this->Surfaces->SetEnabled(enabled != 0);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkExactVolumeRepresentation::GetTranslucentSurfaces()
{
  return this->Surfaces->GetEnabled() ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkExactVolumeRepresentation::GetNumberOfTranslucentSurfaces()
{
  return this->Surfaces->GetNumberOfTakenSurfaces();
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
void vtkExactVolumeRepresentation::SetShade(bool shade)
{
  this->Property->SetShade(shade ? 1 : 0);
}

//------------------------------------------------------------------------------
void vtkExactVolumeRepresentation::SetAmbient(double ambient)
{
  this->Property->SetAmbient(ambient);
}

//------------------------------------------------------------------------------
void vtkExactVolumeRepresentation::SetDiffuse(double diffuse)
{
  this->Property->SetDiffuse(diffuse);
}

//------------------------------------------------------------------------------
void vtkExactVolumeRepresentation::SetSpecular(double specular)
{
  this->Property->SetSpecular(specular);
}

//------------------------------------------------------------------------------
void vtkExactVolumeRepresentation::SetSpecularPower(double power)
{
  this->Property->SetSpecularPower(power);
}

//------------------------------------------------------------------------------
void vtkExactVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ExactMapper: " << this->ExactMapper.GetPointer() << "\n";
  os << indent << "TranslucentSurfaces: " << this->GetTranslucentSurfaces() << " ("
     << this->GetNumberOfTranslucentSurfaces() << " in the last render)\n";
  os << indent << "Shade: " << this->Property->GetShade() << " (Ambient "
     << this->Property->GetAmbient() << ", Diffuse " << this->Property->GetDiffuse()
     << ", Specular " << this->Property->GetSpecular() << ", SpecularPower "
     << this->Property->GetSpecularPower() << ")\n";
}
