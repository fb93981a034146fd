#include "vtkStochasticVolumeRepresentation.h"

#include "vtkAutoInit.h"
#include "vtkColorTransferFunction.h"
#include "vtkObjectFactory.h"
#include "vtkStochasticTetrahedraMapper.h"
#include "vtkVolumeProperty.h"

// vtkStochasticTetrahedraMapper::New() returns the OpenGL implementation only
// once its module's object factory is registered: do that when the plugin loads.
VTK_MODULE_INIT(sptRenderingStochasticOpenGL2);

vtkStandardNewMacro(vtkStochasticVolumeRepresentation);

//------------------------------------------------------------------------------
vtkStochasticVolumeRepresentation::vtkStochasticVolumeRepresentation() = default;

//------------------------------------------------------------------------------
vtkStochasticVolumeRepresentation::~vtkStochasticVolumeRepresentation() = default;

//------------------------------------------------------------------------------
void vtkStochasticVolumeRepresentation::SetStochasticMapper(vtkStochasticTetrahedraMapper* mapper)
{
  if (this->StochasticMapper == mapper)
  {
    return;
  }
  this->StochasticMapper = mapper;
  this->AddVolumeMapper(GetStochasticMapperName(), mapper);
  this->SetActiveVolumeMapper(GetStochasticMapperName());
  this->Modified();
}

//------------------------------------------------------------------------------
vtkStochasticTetrahedraMapper* vtkStochasticVolumeRepresentation::GetStochasticMapper()
{
  if (!this->StochasticMapper)
  {
    vtkSmartPointer<vtkStochasticTetrahedraMapper> mapper =
      vtkSmartPointer<vtkStochasticTetrahedraMapper>::Take(vtkStochasticTetrahedraMapper::New());
    if (!mapper)
    {
      vtkErrorMacro("vtkStochasticTetrahedraMapper has no OpenGL implementation registered.");
      return nullptr;
    }
    this->SetStochasticMapper(mapper);
  }
  return this->StochasticMapper;
}

//------------------------------------------------------------------------------
void vtkStochasticVolumeRepresentation::UpdateMapperParameters()
{
  this->GetStochasticMapper(); // a representation made without its proxy has one too
  this->Superclass::UpdateMapperParameters();
  // A vector array shows the colour map's choice: its magnitude or one component.
  vtkColorTransferFunction* colors =
    this->Property ? this->Property->GetRGBTransferFunction(0) : nullptr;
  if (this->StochasticMapper && colors)
  {
    this->StochasticMapper->SetArrayComponent(
      colors->GetVectorMode() == vtkScalarsToColors::COMPONENT ? colors->GetVectorComponent()
                                                               : -1);
  }
}

//------------------------------------------------------------------------------
void vtkStochasticVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StochasticMapper: " << this->StochasticMapper.GetPointer() << "\n";
}
