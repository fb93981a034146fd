/**
 * @file sptSurfaceCrossings.h
 * @brief Translucent surfaces on the exact ray integral.
 *
 * A surface of opacity a and colour c crossed at t, with transmittance T so
 * far, adds T a c to the pixel and leaves T (1 - a) behind it (docs/scene-format.md
 * section 3, "surfaces"). Between two crossings the volumes' integral is the ordinary
 * one (sptRayIntegral.h), so the ray is integrated piece by piece, in order:
 * the one place where surfaces need a sort, which is why the reference, not
 * the stochastic path, is where it lives.
 */
#ifndef sptSurfaceCrossings_h
#define sptSurfaceCrossings_h

#include "sptRayIntegral.h"
#include "sptRenderingReferenceModule.h" // For export macro

#include <array>
#include <vector>

namespace spt
{
/// A triangle's three vertices (as Vec3 in sptTetrahedronCells.h).
using TriangleVertices = std::array<std::array<double, 3>, 3>;

/**
 * The nearest two-sided hit of the ray o + t d with a triangle
 * (Moller-Trumbore), or -1 where it misses; the hit's barycentric coordinates
 * of vertices 1 and 2 in *u and *v if given.
 */
SPTRENDERINGREFERENCE_EXPORT double IntersectTriangle(const TriangleVertices& triangle,
  const std::array<double, 3>& o, const std::array<double, 3>& d, double* u = nullptr,
  double* v = nullptr);

/// A ray's crossing of one translucent surface (0 <= Opacity < 1).
struct SurfaceCrossing
{
  double T;                    ///< ray parameter of the crossing
  double Opacity;              ///< fraction absorbed there
  std::array<double, 3> Color; ///< colour there (linear RGB)
  int Surface;                 ///< which surface (crossings of one surface merge, below)
};

/**
 * Sorts crossings by T and merges the crossings of one surface that lie
 * within mergeDistance of each other into one: a ray through an edge or a
 * vertex shared by several triangles of a mesh crosses that surface once,
 * not once per triangle (a rasterizer's fill rule gives the same). Distinct
 * surfaces at the same depth stay distinct (they are two layers).
 */
SPTRENDERINGREFERENCE_EXPORT void MergeSurfaceCrossings(
  std::vector<SurfaceCrossing>& crossings, double mergeDistance);

/**
 * The ray integral of IntegrateRay over [tStart, tEnd] with the crossings in
 * it (sorted and merged as by MergeSurfaceCrossings) composited in order:
 * volumes from tStart to the first crossing, the crossing, volumes to the
 * next, and so on. Transmittance is that of volumes and surfaces together.
 * With no crossing it is exactly IntegrateRay.
 */
SPTRENDERINGREFERENCE_EXPORT RayIntegral IntegrateRayWithSurfaces(
  const std::vector<RaySegment>& segments, const std::vector<SurfaceCrossing>& crossings,
  const std::vector<const TransferFunction*>& transferFunctions, double tStart, double tEnd,
  double tolerance);
}

#endif
