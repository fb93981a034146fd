#include "vtkTetrahedraVolumeMapper.h"

#include "sptClipping.h"
#include "sptCompositeLeaves.h"
#include "sptTetrahedralMesh.h"

#include "vtkAbstractArray.h"
#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMultiVolume.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkStochasticMultiVolume.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

//------------------------------------------------------------------------------
vtkTetrahedraVolumeMapper::vtkTetrahedraVolumeMapper()
{
  // Port 0 is the one volume; ports 1... are the further volumes of a vtkMultiVolume.
  this->SetNumberOfInputPorts(MaximumNumberOfInputs);
  std::fill(this->InputComponents, this->InputComponents + MaximumNumberOfInputs, -1);
}

//------------------------------------------------------------------------------
vtkTetrahedraVolumeMapper::~vtkTetrahedraVolumeMapper() = default;

//------------------------------------------------------------------------------
int vtkTetrahedraVolumeMapper::FillInputPortInformation(int port, vtkInformation* info)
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
bool vtkTetrahedraVolumeMapper::ComputeInputBounds(
  vtkAlgorithm* algorithm, int port, double bounds[6])
{
  if (!algorithm || port < 0 || port >= algorithm->GetNumberOfInputPorts() ||
    algorithm->GetNumberOfInputConnections(port) == 0)
  {
    return false;
  }
  vtkDataObject* input = algorithm->GetInputDataObject(port, 0);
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
bool vtkTetrahedraVolumeMapper::GetInputBounds(int port, double bounds[6])
{
  return ComputeInputBounds(this, port, bounds);
}

//------------------------------------------------------------------------------
bool vtkTetrahedraVolumeMapper::GetLastImage(vtkImageData*)
{
  return false;
}

//------------------------------------------------------------------------------
double* vtkTetrahedraVolumeMapper::GetBounds()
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
void vtkTetrahedraVolumeMapper::SelectInputScalarArray(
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
bool vtkTetrahedraVolumeMapper::GetInputScalarArray(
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
spt::ScalarSelection vtkTetrahedraVolumeMapper::GetScalarSelection(
  int port, vtkDataObject* inputObject)
{
  spt::ScalarSelection selection;
  const char* name = nullptr;
  int association = 0, component = -1;
  if (this->GetInputScalarArray(port, name, association, component))
  {
    selection.ArrayName = name;
    selection.Association = association == vtkDataObject::FIELD_ASSOCIATION_CELLS
      ? spt::ScalarSelection::CellData
      : spt::ScalarSelection::PointData;
    selection.Component = component;
    return selection;
  }
  // The mapper's own selection, as VTK's mappers read it; an array chosen by
  // id is looked up on the first dataset, every other one must have it too.
  vtkDataSet* input = spt::FirstDatasetLeaf(inputObject);
  const int mode = this->ScalarMode;
  const bool byField =
    mode == VTK_SCALAR_MODE_USE_POINT_FIELD_DATA || mode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA;
  bool cells = mode == VTK_SCALAR_MODE_USE_CELL_DATA || mode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA;
  if (mode == VTK_SCALAR_MODE_DEFAULT && input && !input->GetPointData()->GetScalars() &&
    input->GetCellData()->GetScalars())
  {
    cells = true; // as VTK's mappers do: point scalars if any, else cell scalars
  }
  selection.Association = cells ? spt::ScalarSelection::CellData : spt::ScalarSelection::PointData;
  if (byField && this->ArrayAccessMode == VTK_GET_ARRAY_BY_NAME && this->ArrayName)
  {
    selection.ArrayName = this->ArrayName;
  }
  else if (byField)
  {
    vtkFieldData* data = input ? (cells ? static_cast<vtkFieldData*>(input->GetCellData())
                                        : static_cast<vtkFieldData*>(input->GetPointData()))
                               : nullptr;
    const char* arrayName = data && data->GetAbstractArray(this->ArrayId)
      ? data->GetAbstractArray(this->ArrayId)->GetName()
      : nullptr;
    selection.ArrayName = arrayName ? arrayName : "";
  }
  selection.Component = this->ArrayComponent;
  return selection;
}

//------------------------------------------------------------------------------
std::vector<spt::DrawnInput> vtkTetrahedraVolumeMapper::ResolveDrawnInputs(
  vtkVolume* volume)
{
  std::vector<DrawnInput> inputs;
  auto* multiVolume = vtkMultiVolume::SafeDownCast(volume);
  auto* ours = vtkStochasticMultiVolume::SafeDownCast(multiVolume);
  for (int port = 0; port < this->GetNumberOfInputPorts(); ++port)
  {
    if (this->GetNumberOfInputConnections(port) == 0)
    {
      continue;
    }
    if (!multiVolume && port > 0)
    {
      if (!this->WarnedPlainVolume)
      {
        vtkWarningMacro("Input port " << port << " is connected, but a plain vtkVolume shows "
                                      << "port 0 only; use a vtkStochasticMultiVolume.");
        this->WarnedPlainVolume = true;
      }
      continue;
    }
    // (vtkMultiVolume::GetVolume reports an error itself for a missing port.)
    vtkVolume* shownBy =
      ours ? ours->FindVolumeOfPort(port) : (multiVolume ? multiVolume->GetVolume(port) : volume);
    if (!shownBy)
    {
      vtkErrorMacro("Input port " << port << " has no vtkVolume in the vtkMultiVolume "
                                  << "(SetVolume(volume, " << port << ")); it is not drawn.");
      continue;
    }
    if (port > 0)
    {
      this->GetInputAlgorithm(port, 0)->Update(); // vtkVolume::Update updates port 0
    }
    inputs.push_back({ port, shownBy, multiVolume != nullptr });
  }
  return inputs;
}

//------------------------------------------------------------------------------
void vtkTetrahedraVolumeMapper::ReportInput(
  const DrawnInput& input, bool ready, const std::string& error, const std::string& warning)
{
  const std::string where =
    input.InMultiVolume ? "port " + std::to_string(input.Port) : "this volume";
  if (!warning.empty())
  {
    vtkWarningMacro(<< (input.InMultiVolume ? where + ": " : "") << warning);
  }
  if (!ready && !error.empty())
  {
    vtkErrorMacro("Nothing is drawn for " << where << ": " << error << ".");
  }
}

//------------------------------------------------------------------------------
void vtkTetrahedraVolumeMapper::WarnUnmodelledLighting(
  vtkRenderer* renderer, const std::vector<DrawnInput>& inputs)
{
  if (this->WarnedLighting || !renderer)
  {
    return;
  }
  const bool shaded = std::any_of(inputs.begin(), inputs.end(), [](const DrawnInput& input) {
    return input.Volume && input.Volume->GetProperty()->GetShade(0);
  });
  if (!shaded)
  {
    return;
  }
  int switchedOn = 0;
  bool headlight = true;
  vtkLightCollection* lights = renderer->GetLights();
  lights->InitTraversal();
  while (vtkLight* light = lights->GetNextItem())
  {
    if (light->GetSwitch())
    {
      ++switchedOn;
      headlight = headlight && light->LightTypeIsHeadlight();
    }
  }
  if (switchedOn > 1 || !headlight)
  {
    vtkWarningMacro("Shading uses one white headlight at the camera; the renderer's "
      << switchedOn << " light(s) are not modelled (their number, position and colour).");
    this->WarnedLighting = true;
  }
}

//------------------------------------------------------------------------------
bool vtkTetrahedraVolumeMapper::GetClipHalfSpaces(std::vector<spt::HalfSpace>& planes)
{
  std::string error;
  if (!spt::HalfSpacesFromPlanes(this->ClippingPlanes, planes, error))
  {
    vtkErrorMacro("Nothing is drawn: " << error << ".");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkTetrahedraVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ArrayComponent: " << this->ArrayComponent << "\n";
  os << indent << "PointNormals: " << this->PointNormals << "\n";
  for (int port = 0; port < MaximumNumberOfInputs; ++port)
  {
    const char* name = nullptr;
    int association = 0, component = -1;
    if (this->GetInputScalarArray(port, name, association, component))
    {
      os << indent << "Port " << port << " array: " << name
         << (association == vtkDataObject::FIELD_ASSOCIATION_CELLS ? " (cells" : " (points")
         << ", component " << component << ")\n";
    }
  }
}
