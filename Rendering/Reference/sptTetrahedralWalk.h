/**
 * @file sptTetrahedralWalk.h
 * @brief One tetrahedral mesh made ready for rays that walk it cell to cell
 *        through shared faces: what spt::ExactScene integrates along.
 *
 * A ray enters the mesh through a boundary face, found with a hierarchy over
 * the boundary faces only; from there each cell's exit face names the next
 * cell (Garrity 1990), until the ray leaves through a boundary face again or
 * ends. Every boundary crossing of the ray is listed once, so a mesh that is
 * not convex (holes, several components) is re-entered where the ray comes
 * back. A boundary face is a face no other kept cell shares: the mesh's
 * surface, the faces of dropped (flat) cells, a face shared by three or more
 * cells, and the hanging faces of a non-conforming mesh (a face matched on
 * the other side by smaller faces): the walk leaves there and re-enters at
 * the same t through the smaller face, so those meshes need no special case.
 *
 * The cells are the ones spt::PrepareTetrahedronCells makes, with the same
 * planes (one per face, shared bitwise by the face's two cells) and the same
 * fill rule, so the walk finds exactly the cells, and the crossings, that a
 * test of every cell would. A ray that starts inside the mesh (the camera
 * inside) walks from the cell that holds its origin, found by a walk toward
 * the origin from the cell the thread's last such ray started in (neighbouring
 * rays start in the same cell or the next), else through the cell hierarchy.
 * Where it could not be sure of that (an origin on a face, an edge or a vertex
 * of a cell, a ray that leaves a cell through an edge or a vertex, or a
 * crossing that does not continue where the last one ended), it falls back
 * to that test, through a hierarchy over every cell: same segments, slower.
 *
 * Host memory: 64 bytes per cell (four face references, four neighbours,
 * the scalar as a linear function: one cache line), 32 per face (about two
 * per cell) and the two hierarchies.
 */
#ifndef sptTetrahedralWalk_h
#define sptTetrahedralWalk_h

#include "sptRenderingReferenceModule.h" // For export macro

#include "sptBoundingVolumeHierarchy.h"
#include "sptTetrahedronCells.h"

#include <algorithm>
#include <array>
#include <limits>
#include <cstdint>
#include <functional>
#include <vector>

namespace spt
{
struct TetrahedralMesh;

class SPTRENDERINGREFERENCE_EXPORT TetrahedralWalk
{
public:
  /// A crossing of the ray with a cell, as the walk or the fallback finds it.
  struct Crossing
  {
    double TIn, TOut;
    double SIn, SOut; ///< the scalar at TIn and TOut
    std::uint32_t Cell; ///< which cell (ScalarGradient)
  };

  /// One boundary face the ray crosses (per-thread scratch).
  struct BoundaryEvent
  {
    double T;
    std::uint32_t Cell;
    bool Exit;
  };

  /// Scratch space of one thread: reuse it from ray to ray.
  struct Workspace
  {
    std::vector<BoundaryEvent> Events;
    std::size_t Walks = 0, Fallbacks = 0; ///< rays per path, for tests and tuning
    std::size_t InsideStarts = 0; ///< walked rays that started inside a cell
    /// The cell the last ray that started inside a cell of Owner started in:
    /// where the search for the next one's starts.
    const TetrahedralWalk* Owner = nullptr;
    std::uint32_t StartCell = 0;
  };

  /// Prepares mesh, each vertex through place(const double*) -> Vec3;
  /// bounds (world, i.e. placed plus anchor) grows by each kept cell's box.
  void Build(const TetrahedralMesh& mesh, const std::function<Vec3(const double*)>& place,
    const Vec3& anchor, double bounds[6]);

  /**
   * Calls emit(crossing) for every cell the ray origin + t * direction,
   * t in [0, tEnd], crosses on a positive length, in depth order when it
   * walks (in any order when it falls back; emit is told to start over with
   * restart() first). inverse holds 1 / direction per axis.
   */
  template <typename Emit, typename Restart>
  void Trace(const double origin[3], const double direction[3], const double inverse[3],
    double tEnd, Workspace& workspace, Emit&& emit, Restart&& restart) const;

  std::size_t GetNumberOfCells() const { return this->Records.size(); }
  /// The scalar's gradient in cell (world axes): constant in a linear tetrahedron.
  const double* ScalarGradient(std::uint32_t cell) const { return &this->Records[cell].Field[1]; }
  /// The mesh tetrahedron (index into TetrahedralMesh::Tetrahedra / 4) cell was built from.
  vtkIdType SourceTetrahedron(std::uint32_t cell) const { return this->Sources[cell]; }
  std::size_t GetNumberOfBoundaryFaces() const { return this->Boundary.size(); }
  /// Faces matched by three or more cells (treated as boundary faces).
  std::size_t GetNumberOfNonManifoldFaces() const { return this->NonManifoldFaces; }
  std::size_t GetMemoryBytes() const;

private:
  /// Cell c's inward plane of its face f: the face's plane, negated when
  /// bit 0 of the reference is set.
  bool Clip(std::uint32_t cell, const double origin[3], const double direction[3], double tEnd,
    CellCrossing& crossing) const;
  /// Where the ray meets cell's face (the same t as Clip), and whether it enters there.
  double FaceT(std::uint32_t cell, int face, const double origin[3], const double direction[3],
    bool& entering) const;
  double ScalarAt(std::uint32_t cell, const double origin[3], const double direction[3],
    double t) const;
  /// Where a point lies: strictly inside one cell, outside every cell, or
  /// unsure (on a face, an edge or a vertex of a cell, or in two cells).
  enum class Location
  {
    Inside,
    Outside,
    Unsure
  };
  /// The cell that holds point strictly inside it (the ray's start).
  Location Locate(const double point[3], const double inverse[3], Workspace& workspace,
    std::uint32_t& cell) const;
  /// The smallest of cell's four inward plane values at point, and the face.
  double LeastInside(std::uint32_t cell, const double point[3], int& face) const;
  template <typename Emit>
  bool Walk(const double origin[3], const double direction[3], const double inverse[3],
    double tEnd, Workspace& workspace, Emit& emit) const;

  /// What a step of the walk reads of a cell, in one cache line.
  struct alignas(64) CellRecord
  {
    std::array<std::uint32_t, 4> Faces;     ///< face index << 1 | negated
    std::array<std::int32_t, 4> Neighbours; ///< across face f; -1: boundary
    std::array<double, 4> Field;            ///< s(x) = Field[0] + Field[1..3] . x
  };
  static_assert(sizeof(CellRecord) == 64, "one cache line per cell");
  std::vector<std::array<double, 4>> FacePlanes; ///< canonical (global-id order) plane
  std::vector<CellRecord> Records;               ///< per cell, in Z order of their centres
  std::vector<std::uint32_t> Sources;            ///< per cell, its mesh tetrahedron
  std::vector<std::uint32_t> Boundary;                 ///< cell << 2 | face, per boundary face
  BoundingVolumeHierarchy BoundaryHierarchy;           ///< over Boundary's faces
  BoundingVolumeHierarchy CellHierarchy;               ///< over every cell: the fallback
  double Box[6] = { 0, -1, 0, -1, 0, -1 };             ///< of every kept cell, placed
  std::size_t NonManifoldFaces = 0;
};

//------------------------------------------------------------------------------
inline bool TetrahedralWalk::Clip(std::uint32_t cell, const double origin[3],
  const double direction[3], double tEnd, CellCrossing& crossing) const
{
  // ClipRayToTetrahedron's test, with each plane read from its face.
  const std::array<std::uint32_t, 4>& faces = this->Records[cell].Faces;
  return ClipRayToFaces(
    [&](int f, double& inside, double& rate) {
      const double* plane = this->FacePlanes[faces[f] >> 1].data();
      inside = plane[0] * origin[0] + plane[1] * origin[1] + plane[2] * origin[2] + plane[3];
      rate = plane[0] * direction[0] + plane[1] * direction[1] + plane[2] * direction[2];
      const bool negated = (faces[f] & 1u) != 0;
      if (negated)
      {
        inside = -inside;
        rate = -rate;
      }
      return !negated;
    },
    0.0, tEnd, crossing);
}

//------------------------------------------------------------------------------
inline double TetrahedralWalk::FaceT(std::uint32_t cell, int face, const double origin[3],
  const double direction[3], bool& entering) const
{
  const std::uint32_t reference = this->Records[cell].Faces[face];
  const double* plane = this->FacePlanes[reference >> 1].data();
  double inside = plane[0] * origin[0] + plane[1] * origin[1] + plane[2] * origin[2] + plane[3];
  double rate = plane[0] * direction[0] + plane[1] * direction[1] + plane[2] * direction[2];
  if (reference & 1u)
  {
    inside = -inside;
    rate = -rate;
  }
  entering = rate > 0.0;
  return rate != 0.0 ? -inside / rate : std::numeric_limits<double>::quiet_NaN();
}

//------------------------------------------------------------------------------
inline double TetrahedralWalk::ScalarAt(
  std::uint32_t cell, const double origin[3], const double direction[3], double t) const
{
  const std::array<double, 4>& field = this->Records[cell].Field;
  return field[0] + field[1] * (origin[0] + t * direction[0]) +
    field[2] * (origin[1] + t * direction[1]) + field[3] * (origin[2] + t * direction[2]);
}

//------------------------------------------------------------------------------
template <typename Emit>
bool TetrahedralWalk::Walk(const double origin[3], const double direction[3],
  const double inverse[3], double tEnd, Workspace& workspace, Emit& emit) const
{
  std::vector<BoundaryEvent>& events = workspace.Events;
  events.clear();
  // Every boundary face the ray crosses, where it enters or leaves its cell
  // (a face among several the ray meets at one edge or vertex counts too).
  // A cell the ray only touches (an edge or a vertex on the boundary) makes
  // the walk unsure of what lies beyond: the caller falls back.
  const double touch = 1e-10 * tEnd;
  bool touching = false;
  this->BoundaryHierarchy.Traverse(origin, inverse, 0.0, tEnd, [&](std::uint32_t i) {
    const std::uint32_t cell = this->Boundary[i] >> 2;
    const int face = static_cast<int>(this->Boundary[i] & 3u);
    CellCrossing crossing;
    if (!this->Clip(cell, origin, direction, tEnd, crossing))
    {
      touching = touching || (crossing.TOut >= crossing.TIn - touch && crossing.TIn <= tEnd);
      return;
    }
    bool entering = false;
    const double t = this->FaceT(cell, face, origin, direction, entering);
    if (entering && t == crossing.TIn)
    {
      events.push_back({ crossing.TIn, cell, false });
    }
    else if (!entering && t == crossing.TOut)
    {
      events.push_back({ crossing.TOut, cell, true });
    }
  });
  if (touching)
  {
    return false;
  }
  bool inBox = true; // only a start inside the mesh's box can be inside a cell
  for (int axis = 0; axis < 3; ++axis)
  {
    inBox = inBox && origin[axis] >= this->Box[2 * axis] && origin[axis] <= this->Box[2 * axis + 1];
  }
  if (events.empty() && !inBox)
  {
    return true; // outside the mesh all along
  }
  // Few events per ray (two for a convex mesh): insertion sort, exits first at a tie.
  for (std::size_t i = 1; i < events.size(); ++i)
  {
    const BoundaryEvent event = events[i];
    std::size_t j = i;
    for (; j > 0 &&
         (events[j - 1].T > event.T || (events[j - 1].T == event.T && !events[j - 1].Exit && event.Exit));
         --j)
    {
      events[j] = events[j - 1];
    }
    events[j] = event;
  }
  // One event per cell and end (a cell that enters through two boundary faces at an edge).
  events.erase(std::unique(events.begin(), events.end(),
                 [](const BoundaryEvent& a, const BoundaryEvent& b) {
                   return a.T == b.T && a.Cell == b.Cell && a.Exit == b.Exit;
                 }),
    events.end());
  const std::size_t limit = this->Records.size();
  double reached = -1.0;
  // From cell (crossing: its clip) to where the ray leaves the mesh or ends;
  // false where the next cell is not sure.
  auto walkFrom = [&](std::uint32_t cell, CellCrossing crossing) {
    for (std::size_t steps = 0;; ++steps)
    {
      if (steps > limit)
      {
        return false;
      }
      emit(Crossing{ crossing.TIn, crossing.TOut,
        this->ScalarAt(cell, origin, direction, crossing.TIn),
        this->ScalarAt(cell, origin, direction, crossing.TOut), cell });
      if (crossing.ExitFace < 0)
      {
        reached = crossing.TOut; // the ray ends inside
        break;
      }
      const std::int32_t next = this->Records[cell].Neighbours[crossing.ExitFace];
      if (next < 0)
      {
        reached = crossing.TOut; // out through the boundary
        break;
      }
      CellCrossing after;
      if (!this->Clip(static_cast<std::uint32_t>(next), origin, direction, tEnd, after) ||
        after.TIn != crossing.TOut)
      {
        return false; // through an edge or a vertex: not sure which cell is next
      }
      cell = static_cast<std::uint32_t>(next);
      crossing = after;
    }
    return true;
  };
  // A ray whose first boundary crossing leaves the mesh (or that crosses
  // none inside the box) may start inside a cell: walk from there.
  const bool mayStartInside = inBox && (events.empty() || events.front().Exit);
  bool startedInside = false;
  if (mayStartInside)
  {
    std::uint32_t start = 0;
    const Location location = this->Locate(origin, inverse, workspace, start);
    if (location == Location::Unsure)
    {
      return false;
    }
    if (location == Location::Outside)
    {
      // In a hole: nothing before the first entry. A first crossing that
      // leaves the mesh from outside every cell is not a mesh to trust.
      return events.empty();
    }
    CellCrossing crossing;
    if (!this->Clip(start, origin, direction, tEnd, crossing) || crossing.TIn != 0.0 ||
      !walkFrom(start, crossing))
    {
      return false;
    }
    // The walk must leave where the first boundary crossing is (or end
    // inside when there is none).
    if (events.empty() ? reached != tEnd
                       : (!events.front().Exit || events.front().T != reached))
    {
      return false;
    }
    startedInside = true;
  }
  std::size_t exits = 0, entries = 0;
  for (const BoundaryEvent& event : events)
  {
    if (event.Exit)
    {
      ++exits;
      if (event.T > reached)
      {
        return false; // left a part the walk never entered
      }
      continue;
    }
    ++entries;
    if (event.T < reached)
    {
      return false; // cells that overlap: not a mesh the walk can trust
    }
    CellCrossing crossing;
    this->Clip(event.Cell, origin, direction, tEnd, crossing);
    if (!walkFrom(event.Cell, crossing))
    {
      return false;
    }
  }
  if (startedInside)
  {
    if (exits > entries + 1)
    {
      return false; // left more parts than it entered: overlapping cells at the start
    }
    ++workspace.InsideStarts;
  }
  return true;
}

//------------------------------------------------------------------------------
template <typename Emit, typename Restart>
void TetrahedralWalk::Trace(const double origin[3], const double direction[3],
  const double inverse[3], double tEnd, Workspace& workspace, Emit&& emit,
  Restart&& restart) const
{
  if (this->Walk(origin, direction, inverse, tEnd, workspace, emit))
  {
    ++workspace.Walks;
    return;
  }
  ++workspace.Fallbacks;
  restart();
  this->CellHierarchy.Traverse(origin, inverse, 0.0, tEnd, [&](std::uint32_t cell) {
    CellCrossing crossing;
    if (this->Clip(cell, origin, direction, tEnd, crossing))
    {
      emit(Crossing{ crossing.TIn, crossing.TOut,
        this->ScalarAt(cell, origin, direction, crossing.TIn),
        this->ScalarAt(cell, origin, direction, crossing.TOut), cell });
    }
  });
}
}

#endif
