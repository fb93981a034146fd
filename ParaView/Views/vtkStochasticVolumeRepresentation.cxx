#include "vtkStochasticVolumeRepresentation.h"

#include "sptRankBounds.h"
#include "sptViewTranslucentSurfaces.h"

#include "vtkAutoInit.h"
#include "vtkCommunicator.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODVolume.h"
#include "vtkPVRenderView.h"
#include "vtkPVView.h"
#include "vtkStochasticTetrahedraMapper.h"

#include <algorithm>

// vtkStochasticTetrahedraMapper::New() returns the OpenGL implementation only
// once its module's object factory is registered: do that when the plugin loads.
VTK_MODULE_INIT(sptRenderingStochasticOpenGL2);

vtkStandardNewMacro(vtkStochasticVolumeRepresentation);

//------------------------------------------------------------------------------
vtkStochasticVolumeRepresentation::vtkStochasticVolumeRepresentation()
{
  // Under depth compositing every rank draws its own surface pieces into its
  // particle buffer, composited by depth with the cells; a rank whose mapper
  // is not called (no colour array: left out of the ranks that render) leaves
  // its pieces to ParaView.
  this->Surfaces->SetCondition(
    [this]()
    {
      vtkMultiProcessController* global = vtkMultiProcessController::GetGlobalController();
      if (this->ParallelCompositing == Ordered || !global || global->GetNumberOfProcesses() < 2)
      {
        return true;
      }
      const int rank = global->GetLocalProcessId();
      return rank < static_cast<int>(this->RenderingRanks.size()) && this->RenderingRanks[rank];
    });
  this->Surfaces->SetOwnPieces(
    [this]()
    {
      vtkMultiProcessController* global = vtkMultiProcessController::GetGlobalController();
      return this->ParallelCompositing != Ordered && global && global->GetNumberOfProcesses() > 1;
    });
  this->Surfaces->SetWarning(
    [this]() -> std::string
    {
      vtkMultiProcessController* global = vtkMultiProcessController::GetGlobalController();
      if (this->ParallelCompositing != Ordered || !this->PartitionsOverlap ||
        global->GetLocalProcessId() != 0)
      {
        return {};
      }
      return "Translucent surfaces under ordered compositing with UseDataPartitions on: the "
             "ranks' partitions overlap, so ParaView gives a surface inside the overlap to each "
             "of them (it is drawn more than once) and no order of the ranks is a visibility "
             "order; the image is wrong there. Set ParallelCompositing to Depth, or turn "
             "UseDataPartitions off.";
    });
}

//------------------------------------------------------------------------------
vtkStochasticVolumeRepresentation::~vtkStochasticVolumeRepresentation()
{
  this->Surfaces.reset(); // hands the mapper no surface while this is still its owner
}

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
vtkTetrahedraVolumeMapper* vtkStochasticVolumeRepresentation::GetTetrahedraMapper()
{
  return this->GetStochasticMapper();
}

//------------------------------------------------------------------------------
void vtkStochasticVolumeRepresentation::GiveTranslucentActors(
  const std::vector<vtkActor*>& actors)
{
  spt::GiveTranslucentActors(this->StochasticMapper.GetPointer(), actors);
}

//------------------------------------------------------------------------------
void vtkStochasticVolumeRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters(); // makes the mapper if there is none
  if (this->StochasticMapper && this->ParallelCompositing == Ordered)
  {
    this->StochasticMapper->SetParallelCompositing(vtkStochasticTetrahedraMapper::NoCompositing);
    this->StochasticMapper->SetController(nullptr);
  }
}

//------------------------------------------------------------------------------
int vtkStochasticVolumeRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (this->ParallelCompositing == Ordered)
  {
    vtkMultiProcessController* global = vtkMultiProcessController::GetGlobalController();
    if (request_type == vtkPVView::REQUEST_UPDATE())
    {
      // Collective (the same properties on every rank); for the warning above.
      this->PartitionsOverlap = this->UseDataPartitions && global &&
        global->GetNumberOfProcesses() > 1 && spt::RankBoundsOverlap(global, this->DataBounds);
    }
    return 1;
  }
  if (request_type == vtkPVView::REQUEST_UPDATE())
  {
    // The cells stay where they are: the view is told to order the ranks by
    // their bounds (as with UseDataPartitions) instead of redistributing
    // them. Ordered compositing stays on: IceT blends the ranks' images, and
    // blending one rank's image over transparent ones, in any order, gives
    // it back exactly (depth compositing would drop the volume's pixels,
    // which have no depth).
    vtkPVRenderView::SetOrderedCompositingConfiguration(
      inInfo, this, vtkPVRenderView::USE_BOUNDS_FOR_REDISTRIBUTION);
    // Every rank declares the bounds of all ranks' cells, to the view (the
    // cuts that order the ranks) and through its mapper's bounds to IceT,
    // which composites a rank's pixels only inside the screen box of its
    // props' bounds: the one rank that draws the image draws every volume.
    vtkMultiProcessController* global = vtkMultiProcessController::GetGlobalController();
    if (global && global->GetNumberOfProcesses() > 1)
    {
      double mine[6], all[6];
      for (int i = 0; i < 3; ++i)
      {
        const bool valid = this->DataBounds[2 * i] <= this->DataBounds[2 * i + 1];
        mine[2 * i] = valid ? this->DataBounds[2 * i] : VTK_DOUBLE_MAX;
        mine[2 * i + 1] = valid ? -this->DataBounds[2 * i + 1] : VTK_DOUBLE_MAX;
      }
      global->AllReduce(mine, all, 6, vtkCommunicator::MIN_OP);
      double bounds[6];
      for (int i = 0; i < 3; ++i)
      {
        bounds[2 * i] = all[2 * i];
        bounds[2 * i + 1] = -all[2 * i + 1];
      }
      if (vtkStochasticTetrahedraMapper* mapper = this->GetStochasticMapper())
      {
        mapper->SetCompositedBounds(bounds);
      }
      if (bounds[0] <= bounds[1])
      {
        vtkNew<vtkMatrix4x4> matrix;
        this->Actor->GetMatrix(matrix);
        vtkPVRenderView::SetGeometryBounds(inInfo, this, bounds, matrix);
      }
    }
  }
  else if (request_type == vtkPVView::REQUEST_RENDER())
  {
    this->PrepareDepthCompositing();
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkStochasticVolumeRepresentation::PrepareDepthCompositing()
{
  vtkMultiProcessController* global = vtkMultiProcessController::GetGlobalController();
  vtkStochasticTetrahedraMapper* mapper = this->GetStochasticMapper();
  if (!mapper || !global || global->GetNumberOfProcesses() < 2)
  {
    return; // serial (or the client of a server): nothing to composite here
  }
  // What ParaView's LOD volume checks before it calls the mapper (it draws
  // nothing without the colour array): the ranks that will call the mapper
  // must be the ones that share its collectives.
  vtkDataSet* input = vtkDataSet::SafeDownCast(mapper->GetInputDataObject(0, 0));
  int unused = 0;
  const bool hasScalars = input &&
    vtkAbstractMapper::GetScalars(input, mapper->GetScalarMode(), mapper->GetArrayAccessMode(),
      mapper->GetArrayId(), mapper->GetArrayName(), unused) != nullptr;
  const int cells = input ? static_cast<int>(std::min<vtkIdType>(input->GetNumberOfCells(), 1)) : 0;
  const int visible = this->GetVisibility() ? 1 : 0;
  const int mine[2] = { hasScalars && visible ? 1 : 0, cells > 0 && !hasScalars ? 1 : 0 };
  const int ranks = global->GetNumberOfProcesses();
  std::vector<int> all(2 * ranks);
  global->AllGather(mine, all.data(), 2);
  std::vector<int> rendering(ranks);
  int failed = -1;
  for (int r = 0; r < ranks; ++r)
  {
    rendering[r] = all[2 * r];
    failed = failed < 0 && all[2 * r + 1] ? r : failed;
  }
  if (failed >= 0)
  {
    vtkErrorMacro("Depth compositing: rank " << failed << " holds cells but cannot render them "
                  << "(it has no array '" << (mapper->GetArrayName() ? mapper->GetArrayName() : "")
                  << "'); no rank draws this volume.");
    this->Actor->SetVisibility(0);
    return;
  }
  this->Actor->SetVisibility(this->GetVisibility());
  // A controller of the ranks that render, made again only when they change
  // (PartitionController is collective on every rank).
  if (rendering != this->RenderingRanks)
  {
    this->RenderingController.TakeReference(
      global->PartitionController(rendering[global->GetLocalProcessId()], global->GetLocalProcessId()));
    this->RenderingRanks = rendering;
  }
  mapper->SetController(this->RenderingController);
  mapper->SetParallelCompositing(this->ParallelCompositing == DepthAllAtOnce
      ? vtkStochasticTetrahedraMapper::AllAtOnce
      : vtkStochasticTetrahedraMapper::PerRepetition);
}

//------------------------------------------------------------------------------
void vtkStochasticVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StochasticMapper: " << this->StochasticMapper.GetPointer() << "\n";
  static const char* const modes[] = { "Ordered", "DepthPerRepetition", "DepthAllAtOnce" };
  os << indent << "ParallelCompositing: " << modes[this->ParallelCompositing] << "\n";
}
