#include "sptViewTranslucentSurfaces.h"

#include "vtkActor.h"
#include "vtkAppendPolyData.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkCompositeRepresentation.h"
#include "vtkGeometryRepresentation.h"
#include "vtkGeometryRepresentationWithFaces.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPVDataRepresentation.h"
#include "vtkPVLODActor.h"
#include "vtkPVRenderView.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <set>

namespace
{
/// The owners alive, to find the first visible one of a view.
std::map<vtkPVDataRepresentation*, spt::ViewTranslucentSurfaces*>& Owners()
{
  // Never destroyed: representations may outlive static destruction at exit.
  static auto* owners = new std::map<vtkPVDataRepresentation*, spt::ViewTranslucentSurfaces*>;
  return *owners;
}

/// What a representation of the view draws: a composite's active one.
vtkPVDataRepresentation* Drawn(vtkDataRepresentation* rep)
{
  auto* pv = vtkPVDataRepresentation::SafeDownCast(rep);
  if (!pv || !pv->GetVisibility())
  {
    return nullptr;
  }
  if (auto* composite = vtkCompositeRepresentation::SafeDownCast(pv))
  {
    pv = composite->GetActiveRepresentation();
  }
  return pv && pv->GetVisibility() ? pv : nullptr;
}
}

namespace spt
{
/**
 * A plain actor that draws what a geometry representation's actor draws, as
 * vtkStochasticTetrahedraMapper::AddTranslucentActor takes it: polygons of
 * one vtkPolyData, the source mapper's colouring, colour and opacity, matrix.
 */
class SurfaceStandIn
{
public:
  SurfaceStandIn()
  {
    this->Mapper->SetInputData(this->Data);
    this->Actor->SetMapper(this->Mapper);
    this->Actor->SetProperty(this->Property);
    this->Actor->SetUserMatrix(this->Matrix);
    this->Property->LightingOff(); // drawn unlit: say so, and no warning per surface
  }

  /**
   * Follows source (only what changed); false when it has no polygons to draw.
   * pieces, when given, replaces the data of source's mapper (the rank's own
   * pieces under depth compositing).
   */
  bool Sync(vtkActor* source, vtkDataObject* pieces = nullptr)
  {
    vtkMapper* mapper = source->GetMapper(); // the LOD mapper while ParaView uses it
    if (!mapper)
    {
      return false;
    }
    if (mapper != this->SourceMapper || mapper->GetMTime() != this->MapperTime)
    {
      // vtkMapper's own copy: colouring only, not vtkPolyDataMapper's input.
      this->Mapper->vtkMapper::ShallowCopy(mapper);
      this->SourceMapper = mapper;
      this->MapperTime = mapper->GetMTime();
    }
    this->SyncData(mapper, pieces);
    vtkProperty* property = source->GetProperty();
    if (property->GetMTime() != this->PropertyTime)
    {
      this->Property->SetColor(property->GetDiffuseColor());
      this->Property->SetOpacity(property->GetOpacity());
      this->PropertyTime = property->GetMTime();
    }
    vtkNew<vtkMatrix4x4> matrix;
    source->GetMatrix(matrix);
    if (!std::equal(matrix->GetData(), matrix->GetData() + 16, this->Matrix->GetData()))
    {
      this->Matrix->DeepCopy(matrix);
    }
    return this->Data->GetNumberOfPolys() + this->Data->GetNumberOfStrips() > 0 &&
      this->Data->GetNumberOfLines() + this->Data->GetNumberOfVerts() == 0;
  }

  vtkActor* GetActor() { return this->Actor; }

private:
  /// The mapper's input (or own) as one vtkPolyData (the visible blocks appended).
  void SyncData(vtkMapper* mapper, vtkDataObject* own)
  {
    vtkDataObject* input = own ? own : mapper->GetInputDataObject(0, 0);
    auto* composite = vtkCompositeDataSet::SafeDownCast(input);
    vtkCompositeDataDisplayAttributes* attributes = nullptr;
    if (auto* blocks = vtkCompositePolyDataMapper2::SafeDownCast(mapper))
    {
      attributes = blocks->GetCompositeDataDisplayAttributes();
    }
    std::vector<vtkPolyData*> pieces;
    vtkMTimeType time = input ? input->GetMTime() : 0;
    if (attributes)
    {
      time = std::max(time, attributes->GetMTime());
    }
    if (auto* poly = vtkPolyData::SafeDownCast(input))
    {
      pieces.push_back(poly);
    }
    else if (composite)
    {
      vtkSmartPointer<vtkCompositeDataIterator> it;
      it.TakeReference(composite->NewIterator());
      for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      {
        auto* poly = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
        if (!poly || (attributes && attributes->HasBlockVisibility(poly) &&
                       !attributes->GetBlockVisibility(poly)))
        {
          continue;
        }
        pieces.push_back(poly);
        time = std::max(time, poly->GetMTime());
      }
    }
    if (input == this->SourceData && time == this->DataTime && pieces.size() == this->Pieces)
    {
      return;
    }
    this->SourceData = input;
    this->DataTime = time;
    this->Pieces = pieces.size();
    if (pieces.size() == 1)
    {
      this->Data->ShallowCopy(pieces[0]);
    }
    else if (pieces.empty())
    {
      this->Data->Initialize();
    }
    else
    {
      vtkNew<vtkAppendPolyData> append;
      for (vtkPolyData* piece : pieces)
      {
        append->AddInputData(piece);
      }
      append->Update();
      this->Data->ShallowCopy(append->GetOutput());
    }
  }

  vtkNew<vtkActor> Actor;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkPolyData> Data;
  vtkNew<vtkProperty> Property;
  vtkNew<vtkMatrix4x4> Matrix;
  vtkMapper* SourceMapper = nullptr;
  vtkDataObject* SourceData = nullptr;
  std::size_t Pieces = 0;
  vtkMTimeType MapperTime = 0;
  vtkMTimeType PropertyTime = 0;
  vtkMTimeType DataTime = 0;
};

//------------------------------------------------------------------------------
ViewTranslucentSurfaces::ViewTranslucentSurfaces(vtkPVDataRepresentation* owner, Receiver receiver)
  : Owner(owner)
  , Give(std::move(receiver))
{
  Owners()[owner] = this;
}

//------------------------------------------------------------------------------
ViewTranslucentSurfaces::~ViewTranslucentSurfaces()
{
  this->Detach();
  Owners().erase(this->Owner);
}

//------------------------------------------------------------------------------
vtkRenderer* ViewTranslucentSurfaces::GetRenderer() const
{
  return this->View ? this->View->GetRenderer() : nullptr;
}

//------------------------------------------------------------------------------
void ViewTranslucentSurfaces::Attach(vtkView* view)
{
  this->Detach();
  this->View = vtkPVRenderView::SafeDownCast(view);
  this->Warned = false;
  vtkRenderer* renderer = this->GetRenderer();
  if (!renderer)
  {
    return;
  }
  this->Observer = vtkCallbackCommand::New();
  this->Observer->SetCallback(&ViewTranslucentSurfaces::OnRenderEvent);
  this->Observer->SetClientData(this);
  this->StartTag = renderer->AddObserver(vtkCommand::StartEvent, this->Observer);
  this->EndTag = renderer->AddObserver(vtkCommand::EndEvent, this->Observer);
}

//------------------------------------------------------------------------------
void ViewTranslucentSurfaces::Detach()
{
  this->Restore();
  if (vtkRenderer* renderer = this->GetRenderer())
  {
    renderer->RemoveObserver(this->StartTag);
    renderer->RemoveObserver(this->EndTag);
  }
  if (this->Observer)
  {
    this->Observer->Delete();
    this->Observer = nullptr;
  }
  this->View = nullptr;
  this->StandIns.clear();
  this->Taken = 0;
  this->Give({});
}

//------------------------------------------------------------------------------
void ViewTranslucentSurfaces::OnRenderEvent(vtkObject*, unsigned long event, void* self, void*)
{
  auto* surfaces = static_cast<ViewTranslucentSurfaces*>(self);
  if (event == vtkCommand::StartEvent)
  {
    surfaces->Take();
  }
  else
  {
    surfaces->Restore();
  }
}

//------------------------------------------------------------------------------
bool ViewTranslucentSurfaces::IsTranslucentSurface(vtkGeometryRepresentation* rep)
{
  vtkPVLODActor* actor = rep ? rep->GetActor() : nullptr;
  if (!actor || !rep->GetVisibility() || !actor->GetVisibility())
  {
    return false;
  }
  // A polygon mapper's geometry (not glyphs: vtkGlyph3DMapper draws other shapes).
  if (!vtkPolyDataMapper::SafeDownCast(actor->GetMapper()))
  {
    return false;
  }
  // Back faces drawn otherwise are a second actor of ParaView's.
  auto* faces = vtkGeometryRepresentationWithFaces::SafeDownCast(rep);
  if (faces && faces->GetBackfaceRepresentation() != vtkGeometryRepresentationWithFaces::FOLLOW_FRONTFACE)
  {
    return false;
  }
  // Surface With Edges sets its property to VTK_SURFACE with edges on.
  vtkProperty* property = actor->GetProperty();
  return property->GetRepresentation() == VTK_SURFACE && property->GetOpacity() < 1.0;
}

//------------------------------------------------------------------------------
void ViewTranslucentSurfaces::Take()
{
  this->Restore(); // a render that ended without its EndEvent
  vtkRenderer* renderer = this->GetRenderer();
  // Hardware selection (picking) renders the representations themselves.
  if (!this->Takes() || !renderer || renderer->GetSelector() || !this->Owner->GetVisibility())
  {
    this->Taken = 0;
    this->Give({});
    return;
  }
  vtkPVDataRepresentation* first = nullptr;
  std::vector<vtkGeometryRepresentation*> candidates;
  std::set<vtkPVDataRepresentation*> seen; // the view lists a composite and its parts
  for (int i = 0; i < this->View->GetNumberOfRepresentations(); ++i)
  {
    vtkPVDataRepresentation* drawn = Drawn(this->View->GetRepresentation(i));
    if (!drawn || !seen.insert(drawn).second)
    {
      continue;
    }
    auto owner = Owners().find(drawn);
    if (!first && owner != Owners().end() && owner->second->Takes())
    {
      first = drawn;
    }
    auto* geometry = vtkGeometryRepresentation::SafeDownCast(drawn);
    if (IsTranslucentSurface(geometry))
    {
      candidates.push_back(geometry);
    }
  }
  std::vector<vtkActor*> given;
  std::map<vtkActor*, std::unique_ptr<SurfaceStandIn>> kept;
  if (first == this->Owner)
  {
    for (vtkGeometryRepresentation* geometry : candidates)
    {
      vtkActor* source = geometry->GetActor();
      if (kept.count(source))
      {
        continue;
      }
      auto found = this->StandIns.find(source);
      std::unique_ptr<SurfaceStandIn> standIn = found != this->StandIns.end()
        ? std::move(found->second)
        : std::unique_ptr<SurfaceStandIn>(new SurfaceStandIn);
      // Depth compositing: this rank's pieces as the pipeline made them.
      // ParaView's redistribution for its ordered compositing gives every
      // rank the whole surface there (the ranks' cuts are one box), which
      // would be drawn once per rank.
      vtkDataObject* pieces =
        this->OwnPieces && this->OwnPieces() ? geometry->GetRenderedDataObject(0) : nullptr;
      if (!standIn->Sync(source, pieces))
      {
        continue; // lines or points, or nothing: ParaView draws it
      }
      given.push_back(standIn->GetActor());
      source->SetVisibility(0);
      this->Hidden.emplace_back(source);
      kept[source] = std::move(standIn);
    }
  }
  this->StandIns.swap(kept);
  this->Taken = static_cast<int>(given.size());
  if (this->Taken > 0 && this->Warning && !this->Warned)
  {
    const std::string warning = this->Warning();
    if (!warning.empty())
    {
      vtkWarningWithObjectMacro(this->Owner, << warning);
      this->Warned = true;
    }
  }
  this->Give(given);
}

//------------------------------------------------------------------------------
void ViewTranslucentSurfaces::Restore()
{
  for (vtkActor* actor : this->Hidden)
  {
    if (actor)
    {
      actor->SetVisibility(1);
    }
  }
  this->Hidden.clear();
}
}
