#include "sptSurfaceCrossings.h"

#include "sptTetrahedronCells.h" // Vec3, Cross, Dot, Subtract

#include <algorithm>
#include <cmath>

namespace spt
{
//------------------------------------------------------------------------------
double IntersectTriangle(const TriangleVertices& tri, const std::array<double, 3>& o,
  const std::array<double, 3>& d, double* uOut, double* vOut)
{
  const Vec3 e1 = Subtract(tri[1], tri[0]), e2 = Subtract(tri[2], tri[0]);
  const Vec3 p = Cross(d, e2);
  const double det = Dot(e1, p);
  if (std::abs(det) < 1e-300)
  {
    return -1.0;
  }
  const double inverse = 1.0 / det;
  const Vec3 s = Subtract(o, tri[0]);
  const double u = Dot(s, p) * inverse;
  if (u < 0.0 || u > 1.0)
  {
    return -1.0;
  }
  const Vec3 q = Cross(s, e1);
  const double v = Dot(d, q) * inverse;
  if (v < 0.0 || u + v > 1.0)
  {
    return -1.0;
  }
  if (uOut && vOut)
  {
    *uOut = u;
    *vOut = v;
  }
  return Dot(e2, q) * inverse;
}

//------------------------------------------------------------------------------
void MergeSurfaceCrossings(std::vector<SurfaceCrossing>& crossings, double mergeDistance)
{
  std::sort(crossings.begin(), crossings.end(),
    [](const SurfaceCrossing& a, const SurfaceCrossing& b) { return a.T < b.T; });
  std::vector<SurfaceCrossing> merged;
  merged.reserve(crossings.size());
  for (const SurfaceCrossing& crossing : crossings)
  {
    // The same surface again, within rounding of an earlier crossing of it.
    const bool repeat = std::any_of(merged.rbegin(), merged.rend(), [&](const SurfaceCrossing& m) {
      return m.Surface == crossing.Surface && crossing.T - m.T <= mergeDistance;
    });
    if (!repeat)
    {
      merged.push_back(crossing);
    }
  }
  crossings.swap(merged);
}

//------------------------------------------------------------------------------
RayIntegral IntegrateRayWithSurfaces(const std::vector<RaySegment>& segments,
  const std::vector<SurfaceCrossing>& crossings,
  const std::vector<const TransferFunction*>& transferFunctions, double tStart, double tEnd,
  double tolerance)
{
  RayIntegral result;
  std::vector<RaySegment> piece;
  double from = tStart;
  // The volumes over [from, to), then (when it is a crossing) the surface at to.
  auto addVolumes = [&](double to) {
    if (!(to > from))
    {
      return;
    }
    piece = segments; // IntegrateRay clips and reorders its list
    const RayIntegral part = IntegrateRay(piece, transferFunctions, from, to, tolerance);
    for (int c = 0; c < 3; ++c)
    {
      result.Color[c] += result.Transmittance * part.Color[c];
    }
    result.Transmittance *= part.Transmittance;
    from = to;
  };
  for (const SurfaceCrossing& crossing : crossings)
  {
    if (crossing.T < tStart || crossing.T >= tEnd)
    {
      continue;
    }
    addVolumes(crossing.T);
    for (int c = 0; c < 3; ++c)
    {
      result.Color[c] += result.Transmittance * crossing.Opacity * crossing.Color[c];
    }
    result.Transmittance *= 1.0 - crossing.Opacity;
  }
  addVolumes(tEnd);
  return result;
}
}
