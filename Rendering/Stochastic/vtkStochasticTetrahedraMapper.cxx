#include "vtkStochasticTetrahedraMapper.h"

#include "sptTetrahedralMesh.h"

#include "vtkAbstractArray.h"
#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <string>

vtkAbstractObjectFactoryNewMacro(vtkStochasticTetrahedraMapper);

namespace
{
/// The first dataset of an input (a composite's first leaf): where an array
/// chosen by id is looked up.
vtkDataSet* FirstDataset(vtkDataObject* input)
{
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* leaf = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        return leaf;
      }
    }
    return nullptr;
  }
  return vtkDataSet::SafeDownCast(input);
}
}

//------------------------------------------------------------------------------
vtkStochasticTetrahedraMapper::vtkStochasticTetrahedraMapper()
{
  // Port 0 is the one volume; ports 1... are the further volumes of a vtkMultiVolume.
  this->SetNumberOfInputPorts(MaximumNumberOfInputs);
  std::fill(this->InputComponents, this->InputComponents + MaximumNumberOfInputs, -1);
  this->TranslucentActors = vtkActorCollection::New();
}

//------------------------------------------------------------------------------
vtkStochasticTetrahedraMapper::~vtkStochasticTetrahedraMapper()
{
  this->SetController(nullptr);
  this->TranslucentActors->Delete();
}

//------------------------------------------------------------------------------
void vtkStochasticTetrahedraMapper::AddTranslucentActor(vtkActor* actor)
{
  if (!actor)
  {
    vtkErrorMacro("AddTranslucentActor: the actor is null.");
    return;
  }
  if (!this->TranslucentActors->IsItemPresent(actor))
  {
    this->TranslucentActors->AddItem(actor);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkStochasticTetrahedraMapper::RemoveTranslucentActor(vtkActor* actor)
{
  if (actor && this->TranslucentActors->IsItemPresent(actor))
  {
    this->TranslucentActors->RemoveItem(actor);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkStochasticTetrahedraMapper::RemoveAllTranslucentActors()
{
  if (this->TranslucentActors->GetNumberOfItems() > 0)
  {
    this->TranslucentActors->RemoveAllItems();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkStochasticTetrahedraMapper::GetNumberOfTranslucentActors()
{
  return this->TranslucentActors->GetNumberOfItems();
}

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
  // Depth compositing: rank 0 draws every rank's cells, so a compositor that
  // crops each rank's image to its prop bounds (IceT) must see all of them.
  if (this->ParallelCompositing != NoCompositing && this->Controller &&
    this->Controller->GetNumberOfProcesses() > 1 &&
    this->CompositedBounds[0] <= this->CompositedBounds[1])
  {
    std::copy(this->CompositedBounds, this->CompositedBounds + 6, this->Bounds);
    return this->Bounds;
  }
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
const char* vtkStochasticTetrahedraMapper::GetEstimatorName(int estimator)
{
  switch (estimator)
  {
    case Plain:
      return "plain";
    case Stratified:
      return "stratified";
    case Coverage:
      return "coverage";
    case StratifiedCoverage:
      return "stratified-coverage";
    case TrackLength:
      return "track-length";
    default:
      return nullptr;
  }
}

//------------------------------------------------------------------------------
int vtkStochasticTetrahedraMapper::GetEstimatorFromName(const char* name)
{
  for (int estimator = 0; name && estimator < NumberOfEstimators; ++estimator)
  {
    if (std::string(name) == GetEstimatorName(estimator))
    {
      return estimator;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
bool vtkStochasticTetrahedraMapper::IsStratified(int estimator)
{
  return estimator == Stratified || estimator == StratifiedCoverage || estimator == TrackLength;
}

//------------------------------------------------------------------------------
bool vtkStochasticTetrahedraMapper::UsesExactCoverage(int estimator)
{
  return estimator == Coverage || estimator == StratifiedCoverage || estimator == TrackLength;
}

//------------------------------------------------------------------------------
bool vtkStochasticTetrahedraMapper::UsesTrackLength(int estimator)
{
  return estimator == TrackLength;
}

//------------------------------------------------------------------------------
void vtkStochasticTetrahedraMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DepthMode: " << GetDepthModeName(this->DepthMode) << "\n";
  os << indent << "Estimator: " << GetEstimatorName(this->Estimator) << "\n";
  os << indent << "TranslucentActors: " << this->TranslucentActors->GetNumberOfItems() << "\n";
  os << indent << "RepetitionCount: " << this->RepetitionCount << "\n";
  os << indent << "MaximumRepetitionCount: " << this->MaximumRepetitionCount << "\n";
  os << indent << "ProgressiveRefinement: " << (this->ProgressiveRefinement ? "On" : "Off")
     << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "ArrayComponent: " << this->ArrayComponent << "\n";
  os << indent << "NumberOfDrawnCells: " << this->NumberOfDrawnCells << "\n";
  os << indent << "AccumulatedRepetitionCount: " << this->AccumulatedRepetitionCount << "\n";
  static const char* const compositing[] = { "NoCompositing", "PerRepetition", "AllAtOnce" };
  os << indent << "ParallelCompositing: " << compositing[this->ParallelCompositing] << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "CompositedBytes: " << this->CompositedBytes << "\n";
  os << indent << "CompositedBounds: (" << this->CompositedBounds[0] << ", "
     << this->CompositedBounds[1] << ", " << this->CompositedBounds[2] << ", "
     << this->CompositedBounds[3] << ", " << this->CompositedBounds[4] << ", "
     << this->CompositedBounds[5] << ")\n";
}

//------------------------------------------------------------------------------
vtkCxxSetObjectMacro(vtkStochasticTetrahedraMapper, Controller, vtkMultiProcessController);

//------------------------------------------------------------------------------
spt::ScalarSelection vtkStochasticTetrahedraMapper::GetScalarSelection(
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
  vtkDataSet* input = FirstDataset(inputObject);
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
