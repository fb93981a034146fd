/**
 * @file sptViewTranslucentSurfaces.h
 * @brief The translucent surface representations of a ParaView render view,
 *        taken over for each frame by one volume representation whose mapper
 *        draws them in its own buffer (ParaView/docs/translucent-surfaces.md).
 *
 * A volume representation (the owner) holds one ViewTranslucentSurfaces. At
 * the start of every render of the view's renderer (its StartEvent, after
 * every representation has prepared its data), the first visible owner of
 * the view, in the view's order, finds the visible surface representations
 * (vtkGeometryRepresentation and its subclasses: Surface, Surface With
 * Edges, from any filter) whose opacity is below 1 and whose data are
 * polygons, hands a stand-in actor of each to its mapper (Receiver), and
 * hides their own actors for that render only: ParaView's translucent pass
 * does not draw them again. At the render's EndEvent their actors are shown
 * again, so the representations' state (visibility, picking, bounds) is
 * ParaView's between frames. Every other owner hands its mapper no surface.
 *
 * A stand-in is a plain vtkActor with a vtkPolyDataMapper: the
 * representation's polygons (blocks appended), its mapper's colouring (array,
 * lookup table, scalar mode), its colour and opacity, its matrix; drawn
 * unlit. It is updated only when its source changed, so an unchanged view
 * keeps the mapper's ensemble (progressive refinement goes on).
 */
#ifndef sptViewTranslucentSurfaces_h
#define sptViewTranslucentSurfaces_h

#include "vtkActorCollection.h" // For GiveTranslucentActors
#include "vtkWeakPointer.h"     // For the view and the hidden actors

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

class vtkActor;
class vtkCallbackCommand;
class vtkGeometryRepresentation;
class vtkObject;
class vtkPVDataRepresentation;
class vtkPVRenderView;
class vtkRenderer;
class vtkView;

namespace spt
{
class SurfaceStandIn;

/**
 * Gives mapper (any mapper with AddTranslucentActor and its siblings) the
 * actors, changing its list only when they differ: the mapper's image (its
 * ensemble, progressive refinement) depends on it.
 */
template <typename Mapper>
void GiveTranslucentActors(Mapper* mapper, const std::vector<vtkActor*>& actors)
{
  if (!mapper)
  {
    return;
  }
  vtkActorCollection* held = mapper->GetTranslucentActors();
  bool same = held->GetNumberOfItems() == static_cast<int>(actors.size());
  for (std::size_t i = 0; same && i < actors.size(); ++i)
  {
    same = held->GetItemAsObject(static_cast<int>(i)) == actors[i];
  }
  if (!same)
  {
    mapper->RemoveAllTranslucentActors();
    for (vtkActor* actor : actors)
    {
      mapper->AddTranslucentActor(actor);
    }
  }
}

class ViewTranslucentSurfaces
{
public:
  /// Gives the owner's mapper the stand-ins to draw this frame (maybe none).
  using Receiver = std::function<void(const std::vector<vtkActor*>&)>;

  ViewTranslucentSurfaces(vtkPVDataRepresentation* owner, Receiver receiver);
  ~ViewTranslucentSurfaces();

  /// Observes the view's renderer (from the owner's AddToView).
  void Attach(vtkView* view);
  /// Stops observing; shows what it hid, hands the mapper none (RemoveFromView).
  void Detach();

  /// Off: this owner takes no surface (the next owner of the view may).
  void SetEnabled(bool enabled) { this->Enabled = enabled; }
  bool GetEnabled() const { return this->Enabled; }

  /// A condition the owner adds (e.g. no depth compositing across ranks).
  void SetCondition(std::function<bool()> condition) { this->Condition = std::move(condition); }
  /**
   * Where this holds (depth compositing across ranks), a surface is drawn
   * from the rank's own pieces (the geometry representation's rendered data
   * object, full resolution), not from the data ParaView delivered to its
   * actor for ordered compositing.
   */
  void SetOwnPieces(std::function<bool()> own) { this->OwnPieces = std::move(own); }
  /**
   * What is wrong with the surfaces taken, if anything (empty: nothing), as
   * the owner knows it (ordered compositing of overlapping partitions):
   * given as one warning per view, by the first render that takes a surface.
   */
  void SetWarning(std::function<std::string()> warning) { this->Warning = std::move(warning); }
  /// Enabled, and the owner's condition holds.
  bool Takes() const { return this->Enabled && (!this->Condition || this->Condition()); }

  /// Surfaces handed to the mapper in the last render.
  int GetNumberOfTakenSurfaces() const { return this->Taken; }

  /**
   * Whether rep draws as a surface the mapper can take: a visible geometry
   * representation drawn as Surface (or Surface With Edges) with opacity
   * below 1, through a polygon mapper (not glyphs), its back faces drawn as
   * its front faces. (Whether its data are polygons only is checked on its
   * stand-in.)
   */
  static bool IsTranslucentSurface(vtkGeometryRepresentation* rep);

private:
  ViewTranslucentSurfaces(const ViewTranslucentSurfaces&) = delete;
  void operator=(const ViewTranslucentSurfaces&) = delete;

  static void OnRenderEvent(vtkObject* caller, unsigned long event, void* self, void*);
  void Take();
  void Restore();
  vtkRenderer* GetRenderer() const;

  vtkPVDataRepresentation* Owner;
  Receiver Give;
  bool Enabled = true;
  std::function<bool()> Condition;
  std::function<bool()> OwnPieces;
  std::function<std::string()> Warning;
  bool Warned = false; // in this view
  int Taken = 0;
  vtkWeakPointer<vtkPVRenderView> View;
  vtkCallbackCommand* Observer = nullptr;
  unsigned long StartTag = 0;
  unsigned long EndTag = 0;
  std::map<vtkActor*, std::unique_ptr<SurfaceStandIn>> StandIns; // by the source actor
  std::vector<vtkWeakPointer<vtkActor>> Hidden; // hidden for the current render
};
}

#endif
