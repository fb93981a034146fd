/**
 * @file sptTetrahedronCells.h
 * @brief Tetrahedra made ready for exact rays, one path for every CPU ray
 *        caster (vtkStochasticReferenceRenderer, spt::ExactScene): inward
 *        face planes with the fill rule for rays in a face, the scalar as a
 *        linear function, and the clipping of a ray to a cell.
 *
 * A cell is the intersection of its four inward half-spaces n.x + d >= 0, so
 * a ray crosses it on [max entry, min exit] of the four planes. Each face's
 * plane is computed from its vertices in global-id order, so the two cells
 * that share the face get bitwise opposite planes: a ray crossing the face
 * leaves one cell at exactly the t where it enters the other, and a ray lying
 * in the face belongs to exactly one of them (the one its canonical normal
 * points into), as a rasterizer's fill rule decides.
 */
#ifndef sptTetrahedronCells_h
#define sptTetrahedronCells_h

#include "sptRenderingReferenceModule.h" // For export macro

#include "vtkType.h"

#include <array>
#include <limits>
#include <vector>

namespace spt
{
using Vec3 = std::array<double, 3>;

inline Vec3 Subtract(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

/// Face f of a tetrahedron (v0, v1, v2, v3) is the one opposite vertex f:
/// its three vertices, then the opposite one.
constexpr int TetrahedronFaces[4][4] = { { 1, 2, 3, 0 }, { 0, 3, 2, 1 }, { 0, 1, 3, 2 },
  { 0, 2, 1, 3 } };

/// One tetrahedron ready for rays.
struct PreparedTetrahedron
{
  /// (n, d) per face f (opposite vertex f): n.x + d >= 0 inside.
  std::array<double, 16> Planes;
  /// Vertex 0, the scalar there, the scalar's gradient.
  std::array<double, 7> Field;
  /// Bit f: face f's canonical normal (global-id order) points inside.
  unsigned char CanonicalInward;
};

/**
 * Prepares the tetrahedron with vertices p (already placed where the rays
 * are), global point ids ids (the fill rule's order) and vertex scalars s.
 * False, leaving cell undefined, when it holds no medium: repeated or
 * coplanar vertices (spt::TetrahedronHasVolume), or a face whose plane
 * passes through the opposite vertex in rounding.
 */
SPTRENDERINGREFERENCE_EXPORT bool PrepareTetrahedron(
  const Vec3 p[4], const vtkIdType ids[4], const double s[4], PreparedTetrahedron& cell);

/// Where a ray crosses a cell: t in (TIn, TOut), and the face each end lies
/// on (-1: the end is the ray's own tMin or tMax, not a face).
struct CellCrossing
{
  double TIn, TOut;
  int EntryFace, ExitFace;
};

/**
 * The clip of a ray, t in [tMin, tMax], to the four inward half-spaces of a
 * cell: faceAt(f, inside, rate) gives face f's inward plane at the ray's
 * origin (inside) and its rate of change along the ray (rate), and returns
 * whether the face's canonical normal points inside (the fill rule for a ray
 * in the face). True on a positive length; false otherwise, with TIn infinite
 * when the ray lies outside a face it is parallel to.
 */
template <typename FaceAt>
inline bool ClipRayToFaces(const FaceAt& faceAt, double tMin, double tMax, CellCrossing& crossing)
{
  crossing.TIn = tMin;
  crossing.TOut = tMax;
  crossing.EntryFace = crossing.ExitFace = -1;
  for (int f = 0; f < 4; ++f)
  {
    double inside, rate;
    const bool canonicalInward = faceAt(f, inside, rate);
    if (rate > 0.0)
    {
      const double t = -inside / rate;
      if (t > crossing.TIn)
      {
        crossing.TIn = t;
        crossing.EntryFace = f;
      }
    }
    else if (rate < 0.0)
    {
      const double t = -inside / rate;
      if (t < crossing.TOut)
      {
        crossing.TOut = t;
        crossing.ExitFace = f;
      }
    }
    else if (inside < 0.0 || (inside == 0.0 && !canonicalInward))
    {
      crossing.TIn = std::numeric_limits<double>::infinity(); // nowhere, not even touching
      return false; // parallel outside, or in the face but not ours
    }
  }
  return crossing.TOut > crossing.TIn;
}

/**
 * Clips origin + t * direction, t in [tMin, tMax], to cell. True when the ray
 * crosses it on a positive length (crossing.TOut > crossing.TIn). A ray
 * parallel to a face crosses only if it lies on the inner side, or in the face
 * with the face's canonical normal pointing inside.
 */
inline bool ClipRayToTetrahedron(const PreparedTetrahedron& cell, const double origin[3],
  const double direction[3], double tMin, double tMax, CellCrossing& crossing)
{
  return ClipRayToFaces(
    [&](int f, double& inside, double& rate) {
      const double* plane = &cell.Planes[4 * f];
      inside = plane[0] * origin[0] + plane[1] * origin[1] + plane[2] * origin[2] + plane[3];
      rate = plane[0] * direction[0] + plane[1] * direction[1] + plane[2] * direction[2];
      return (cell.CanonicalInward & (1u << f)) != 0;
    },
    tMin, tMax, crossing);
}

/// The cell's scalar at origin + t * direction.
inline double ScalarAlongRay(
  const PreparedTetrahedron& cell, const double origin[3], const double direction[3], double t)
{
  const std::array<double, 7>& field = cell.Field;
  double s = field[3];
  for (int i = 0; i < 3; ++i)
  {
    s += field[4 + i] * (origin[i] + t * direction[i] - field[i]);
  }
  return s;
}

struct TetrahedralMesh;

/**
 * Prepares every tetrahedron of mesh with a medium: each vertex through
 * place(const double* point) -> Vec3 (the caller's transform and origin).
 * cells[i] is mesh tetrahedron source[i]; boxes[i] its axis-aligned bounds
 * (xmin, xmax, ymin, ymax, zmin, zmax) where the rays are. Cleared first.
 */
template <typename Place>
void PrepareTetrahedronCells(const TetrahedralMesh& mesh, const Place& place,
  std::vector<PreparedTetrahedron>& cells, std::vector<vtkIdType>& source,
  std::vector<std::array<double, 6>>& boxes);
}

#include "sptTetrahedralMesh.h"

#include <algorithm>

namespace spt
{
template <typename Place>
void PrepareTetrahedronCells(const TetrahedralMesh& mesh, const Place& place,
  std::vector<PreparedTetrahedron>& cells, std::vector<vtkIdType>& source,
  std::vector<std::array<double, 6>>& boxes)
{
  const vtkIdType count = mesh.GetNumberOfTetrahedra();
  cells.clear();
  source.clear();
  boxes.clear();
  cells.reserve(count);
  source.reserve(count);
  boxes.reserve(count);
  for (vtkIdType t = 0; t < count; ++t)
  {
    Vec3 p[4];
    double s[4];
    const vtkIdType* ids = &mesh.Tetrahedra[4 * t];
    for (int v = 0; v < 4; ++v)
    {
      p[v] = place(&mesh.Points[3 * ids[v]]);
      s[v] = mesh.CellScalars ? mesh.Scalars[t] : mesh.Scalars[ids[v]];
    }
    PreparedTetrahedron cell;
    if (!PrepareTetrahedron(p, ids, s, cell))
    {
      continue;
    }
    std::array<double, 6> box;
    for (int axis = 0; axis < 3; ++axis)
    {
      box[2 * axis] = std::min({ p[0][axis], p[1][axis], p[2][axis], p[3][axis] });
      box[2 * axis + 1] = std::max({ p[0][axis], p[1][axis], p[2][axis], p[3][axis] });
    }
    cells.push_back(cell);
    source.push_back(t);
    boxes.push_back(box);
  }
}
}

#endif
