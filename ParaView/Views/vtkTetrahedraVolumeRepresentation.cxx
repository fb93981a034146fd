#include "vtkTetrahedraVolumeRepresentation.h"

#include "sptViewTranslucentSurfaces.h"

#include "vtkColorTransferFunction.h"
#include "vtkTetrahedraVolumeMapper.h"
#include "vtkVolumeProperty.h"

//------------------------------------------------------------------------------
vtkTetrahedraVolumeRepresentation::vtkTetrahedraVolumeRepresentation()
{
  // The receiver runs at render time, when the subclass is complete.
  this->Surfaces.reset(new spt::ViewTranslucentSurfaces(this,
    [this](const std::vector<vtkActor*>& actors) { this->GiveTranslucentActors(actors); }));
}

//------------------------------------------------------------------------------
vtkTetrahedraVolumeRepresentation::~vtkTetrahedraVolumeRepresentation() = default;

//------------------------------------------------------------------------------
bool vtkTetrahedraVolumeRepresentation::AddToView(vtkView* view)
{
  if (!this->Superclass::AddToView(view))
  {
    return false;
  }
  this->Surfaces->Attach(view);
  return true;
}

//------------------------------------------------------------------------------
bool vtkTetrahedraVolumeRepresentation::RemoveFromView(vtkView* view)
{
  this->Surfaces->Detach();
  return this->Superclass::RemoveFromView(view);
}

//------------------------------------------------------------------------------
void vtkTetrahedraVolumeRepresentation::SetTranslucentSurfaces(int enabled)
{
  if (this->Surfaces->GetEnabled() != (enabled != 0))
  {
    this->Surfaces->SetEnabled(enabled != 0);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkTetrahedraVolumeRepresentation::GetTranslucentSurfaces()
{
  return this->Surfaces->GetEnabled() ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkTetrahedraVolumeRepresentation::GetNumberOfTranslucentSurfaces()
{
  return this->Surfaces->GetNumberOfTakenSurfaces();
}

//------------------------------------------------------------------------------
void vtkTetrahedraVolumeRepresentation::UpdateMapperParameters()
{
  // A representation made without its proxy has a mapper too.
  vtkTetrahedraVolumeMapper* mapper = this->GetTetrahedraMapper();
  this->Superclass::UpdateMapperParameters();
  // A vector array shows the colour map's choice: its magnitude or one component.
  vtkColorTransferFunction* colors =
    this->Property ? this->Property->GetRGBTransferFunction(0) : nullptr;
  if (mapper && colors)
  {
    mapper->SetArrayComponent(
      colors->GetVectorMode() == vtkScalarsToColors::COMPONENT ? colors->GetVectorComponent()
                                                               : -1);
  }
}

//------------------------------------------------------------------------------
void vtkTetrahedraVolumeRepresentation::SetShade(bool shade)
{
  this->Property->SetShade(shade ? 1 : 0);
}

//------------------------------------------------------------------------------
void vtkTetrahedraVolumeRepresentation::SetAmbient(double ambient)
{
  this->Property->SetAmbient(ambient);
}

//------------------------------------------------------------------------------
void vtkTetrahedraVolumeRepresentation::SetDiffuse(double diffuse)
{
  this->Property->SetDiffuse(diffuse);
}

//------------------------------------------------------------------------------
void vtkTetrahedraVolumeRepresentation::SetSpecular(double specular)
{
  this->Property->SetSpecular(specular);
}

//------------------------------------------------------------------------------
void vtkTetrahedraVolumeRepresentation::SetSpecularPower(double power)
{
  this->Property->SetSpecularPower(power);
}

//------------------------------------------------------------------------------
void vtkTetrahedraVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TranslucentSurfaces: " << this->GetTranslucentSurfaces() << " ("
     << this->GetNumberOfTranslucentSurfaces() << " in the last render)\n";
  os << indent << "Shade: " << this->Property->GetShade() << " (Ambient "
     << this->Property->GetAmbient() << ", Diffuse " << this->Property->GetDiffuse()
     << ", Specular " << this->Property->GetSpecular() << ", SpecularPower "
     << this->Property->GetSpecularPower() << ")\n";
}
