#include "sptTetrahedralWalk.h"

#include "sptTetrahedralMesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace spt
{
namespace
{
/// Interleaves the low 21 bits of x, y and z: the cell order along a
/// Z-order curve, so that cells near in space are near in memory.
std::uint64_t MortonCode(std::uint32_t x, std::uint32_t y, std::uint32_t z)
{
  auto spread = [](std::uint64_t v) {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  };
  return spread(x) | spread(y) << 1 | spread(z) << 2;
}

/// A cell's face by its three global point ids, sorted.
struct FaceKey
{
  vtkIdType Ids[3];
  std::uint32_t Cell;
  int Face;
  bool operator<(const FaceKey& other) const
  {
    return std::lexicographical_compare(Ids, Ids + 3, other.Ids, other.Ids + 3);
  }
  bool SameFace(const FaceKey& other) const
  {
    return Ids[0] == other.Ids[0] && Ids[1] == other.Ids[1] && Ids[2] == other.Ids[2];
  }
};
}

//------------------------------------------------------------------------------
void TetrahedralWalk::Build(const TetrahedralMesh& mesh,
  const std::function<Vec3(const double*)>& place, const Vec3& anchor, double bounds[6])
{
  std::vector<PreparedTetrahedron> prepared;
  std::vector<vtkIdType> source;
  std::vector<BoundingVolumeHierarchy::Box> boxes;
  PrepareTetrahedronCells(mesh, place, prepared, source, boxes);
  const std::size_t count = prepared.size();

  // The cells in Z order of their box centres.
  for (int axis = 0; axis < 3; ++axis)
  {
    this->Box[2 * axis] = std::numeric_limits<double>::infinity();
    this->Box[2 * axis + 1] = -std::numeric_limits<double>::infinity();
  }
  for (const BoundingVolumeHierarchy::Box& box : boxes)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      this->Box[2 * axis] = std::min(this->Box[2 * axis], box[2 * axis]);
      this->Box[2 * axis + 1] = std::max(this->Box[2 * axis + 1], box[2 * axis + 1]);
    }
  }
  std::vector<std::uint64_t> codes(count);
  for (std::size_t c = 0; c < count; ++c)
  {
    std::uint32_t grid[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      const double extent = this->Box[2 * axis + 1] - this->Box[2 * axis];
      const double centre = 0.5 * (boxes[c][2 * axis] + boxes[c][2 * axis + 1]);
      const double unit = extent > 0.0 ? (centre - this->Box[2 * axis]) / extent : 0.0;
      grid[axis] = static_cast<std::uint32_t>(std::min(std::max(unit, 0.0), 1.0) * 2097151.0);
    }
    codes[c] = MortonCode(grid[0], grid[1], grid[2]);
  }
  std::vector<std::uint32_t> order(count);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
    [&](std::uint32_t a, std::uint32_t b) { return codes[a] < codes[b]; });

  // Faces: the ones two cells share once, with their neighbours.
  std::vector<FaceKey> keys;
  keys.reserve(4 * count);
  for (std::uint32_t c = 0; c < count; ++c)
  {
    const vtkIdType* ids = &mesh.Tetrahedra[4 * source[order[c]]];
    for (int f = 0; f < 4; ++f)
    {
      FaceKey key;
      for (int k = 0; k < 3; ++k)
      {
        key.Ids[k] = ids[TetrahedronFaces[f][k]];
      }
      std::sort(key.Ids, key.Ids + 3);
      key.Cell = c;
      key.Face = f;
      keys.push_back(key);
    }
  }
  std::sort(keys.begin(), keys.end());
  CellRecord empty;
  empty.Faces = { 0, 0, 0, 0 };
  empty.Neighbours = { -1, -1, -1, -1 };
  empty.Field = { 0.0, 0.0, 0.0, 0.0 };
  this->Records.assign(count, empty);
  this->Sources.assign(count, 0u);
  this->FacePlanes.clear();
  this->FacePlanes.reserve(keys.size() / 2 + 1);
  this->Boundary.clear();
  this->NonManifoldFaces = 0;
  std::vector<std::uint32_t> group(keys.size()); // first key of each key's face
  for (std::size_t k = 0; k < keys.size(); ++k)
  {
    group[k] = k > 0 && keys[k].SameFace(keys[k - 1]) ? group[k - 1] : static_cast<std::uint32_t>(k);
  }
  // Faces numbered in the order their first cell comes, for locality.
  std::vector<std::uint32_t> faceOfKey(keys.size(), std::numeric_limits<std::uint32_t>::max());
  std::vector<std::uint32_t> keyOfCellFace(4 * count);
  for (std::size_t k = 0; k < keys.size(); ++k)
  {
    keyOfCellFace[4 * keys[k].Cell + keys[k].Face] = static_cast<std::uint32_t>(k);
  }
  for (std::uint32_t c = 0; c < count; ++c)
  {
    const PreparedTetrahedron& cell = prepared[order[c]];
    for (int f = 0; f < 4; ++f)
    {
      const std::uint32_t k = keyOfCellFace[4 * c + f];
      const std::uint32_t first = group[k];
      std::size_t size = 1;
      while (first + size < keys.size() && group[first + size] == first)
      {
        ++size;
      }
      const bool shared = size == 2;
      const std::uint32_t slot = shared ? first : k; // the face's owner key
      const bool canonicalInward = (cell.CanonicalInward & (1u << f)) != 0;
      if (faceOfKey[slot] == std::numeric_limits<std::uint32_t>::max())
      {
        faceOfKey[slot] = static_cast<std::uint32_t>(this->FacePlanes.size());
        std::array<double, 4> plane;
        for (int i = 0; i < 4; ++i)
        {
          plane[i] = canonicalInward ? cell.Planes[4 * f + i] : -cell.Planes[4 * f + i];
        }
        this->FacePlanes.push_back(plane);
      }
      this->Records[c].Faces[f] = faceOfKey[slot] << 1 | (canonicalInward ? 0u : 1u);
      if (shared)
      {
        const FaceKey& other = keys[first] .Cell == c && keys[first].Face == f ? keys[first + 1] : keys[first];
        this->Records[c].Neighbours[f] = static_cast<std::int32_t>(other.Cell);
      }
      else
      {
        this->Boundary.push_back(c << 2 | static_cast<std::uint32_t>(f));
        if (size > 2 && group[k] == k)
        {
          ++this->NonManifoldFaces;
        }
      }
    }
    // s(x) = s0 + g . (x - p0) = (s0 - g . p0) + g . x
    const std::array<double, 7>& field = cell.Field;
    this->Records[c].Field = { field[3] - (field[4] * field[0] + field[5] * field[1] + field[6] * field[2]),
      field[4], field[5], field[6] };
    this->Sources[c] = static_cast<std::uint32_t>(source[order[c]]);
  }
  this->FacePlanes.shrink_to_fit();

  // The hierarchies: over the boundary faces, and over every cell.
  std::vector<BoundingVolumeHierarchy::Box> faceBoxes;
  faceBoxes.reserve(this->Boundary.size());
  for (std::uint32_t reference : this->Boundary)
  {
    const std::uint32_t c = reference >> 2;
    const int f = static_cast<int>(reference & 3u);
    const vtkIdType* ids = &mesh.Tetrahedra[4 * source[order[c]]];
    BoundingVolumeHierarchy::Box box;
    for (int axis = 0; axis < 3; ++axis)
    {
      box[2 * axis] = std::numeric_limits<double>::infinity();
      box[2 * axis + 1] = -std::numeric_limits<double>::infinity();
    }
    for (int k = 0; k < 3; ++k)
    {
      const Vec3 p = place(&mesh.Points[3 * ids[TetrahedronFaces[f][k]]]);
      for (int axis = 0; axis < 3; ++axis)
      {
        box[2 * axis] = std::min(box[2 * axis], p[axis]);
        box[2 * axis + 1] = std::max(box[2 * axis + 1], p[axis]);
      }
    }
    faceBoxes.push_back(box);
  }
  this->BoundaryHierarchy.Build(faceBoxes);
  std::vector<BoundingVolumeHierarchy::Box> cellBoxes(count);
  for (std::uint32_t c = 0; c < count; ++c)
  {
    cellBoxes[c] = boxes[order[c]];
    for (int axis = 0; axis < 3; ++axis)
    {
      bounds[2 * axis] = std::min(bounds[2 * axis], cellBoxes[c][2 * axis] + anchor[axis]);
      bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], cellBoxes[c][2 * axis + 1] + anchor[axis]);
    }
  }
  // Only the rays the walk is unsure of use it: larger leaves, less memory.
  this->CellHierarchy.Build(cellBoxes, 16);
}

//------------------------------------------------------------------------------
double TetrahedralWalk::LeastInside(std::uint32_t cell, const double point[3], int& face) const
{
  // The planes Clip reads (a face's two cells see bitwise opposite values),
  // so a point strictly inside here is where Clip starts the ray.
  double least = std::numeric_limits<double>::infinity();
  face = -1;
  for (int f = 0; f < 4; ++f)
  {
    const std::uint32_t reference = this->Records[cell].Faces[f];
    const double* plane = this->FacePlanes[reference >> 1].data();
    double inside = plane[0] * point[0] + plane[1] * point[1] + plane[2] * point[2] + plane[3];
    if (reference & 1u)
    {
      inside = -inside;
    }
    if (inside < least || face < 0)
    {
      least = inside;
      face = f;
    }
  }
  return least;
}

//------------------------------------------------------------------------------
TetrahedralWalk::Location TetrahedralWalk::Locate(const double point[3], const double inverse[3],
  Workspace& workspace, std::uint32_t& cell) const
{
  if (this->Records.empty())
  {
    return Location::Outside;
  }
  // First a walk toward the point from where the thread's last start was,
  // across the face the point is furthest outside of (neighbouring rays start
  // in the same cell or close by); it ends at the mesh's boundary, or after
  // a few steps in a mesh where such a walk can cycle.
  if (workspace.Owner == this && workspace.StartCell < this->Records.size())
  {
    std::uint32_t current = workspace.StartCell;
    for (int step = 0; step < 64; ++step)
    {
      int face = -1;
      const double least = this->LeastInside(current, point, face);
      if (least > 0.0)
      {
        cell = current;
        workspace.StartCell = current;
        return Location::Inside;
      }
      if (least == 0.0)
      {
        return Location::Unsure; // on a face, an edge or a vertex of this cell
      }
      const std::int32_t next = this->Records[current].Neighbours[face];
      if (next < 0)
      {
        break;
      }
      current = static_cast<std::uint32_t>(next);
    }
  }
  // Else every cell whose box holds the point (a ray of length 0).
  std::size_t holding = 0;
  bool touching = false;
  this->CellHierarchy.Traverse(point, inverse, 0.0, 0.0, [&](std::uint32_t c) {
    int face = -1;
    const double least = this->LeastInside(c, point, face);
    if (least > 0.0)
    {
      ++holding;
      cell = c;
    }
    else if (least == 0.0)
    {
      touching = true;
    }
  });
  if (touching || holding > 1)
  {
    return Location::Unsure;
  }
  if (holding == 0)
  {
    return Location::Outside;
  }
  workspace.Owner = this;
  workspace.StartCell = cell;
  return Location::Inside;
}

//------------------------------------------------------------------------------
std::size_t TetrahedralWalk::GetMemoryBytes() const
{
  return this->FacePlanes.capacity() * sizeof(this->FacePlanes[0]) +
    this->Records.capacity() * sizeof(this->Records[0]) +
    this->Boundary.capacity() * sizeof(this->Boundary[0]) +
    this->Sources.capacity() * sizeof(this->Sources[0]) + this->BoundaryHierarchy.GetMemoryBytes() + this->CellHierarchy.GetMemoryBytes();
}
}
