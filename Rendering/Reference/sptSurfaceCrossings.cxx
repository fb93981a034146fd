#include "sptSurfaceCrossings.h"

#include <algorithm>
#include <cmath>

namespace spt
{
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
