#include "vtkStochasticTetrahedraMapper.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <string>

vtkAbstractObjectFactoryNewMacro(vtkStochasticTetrahedraMapper);

//------------------------------------------------------------------------------
vtkStochasticTetrahedraMapper::vtkStochasticTetrahedraMapper()
{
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
  return this->Superclass::GetBounds();
}

//------------------------------------------------------------------------------
const char* vtkStochasticTetrahedraMapper::GetDepthModeName(int mode)
{
  switch (mode)
  {
    case Sampled:
      return "Sampled";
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
bool vtkStochasticTetrahedraMapper::UsesAnalyticCoverage(int estimator)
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

