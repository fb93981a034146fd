/**
 * @file sptClipping.h
 * @brief Clipping planes as the model sees them: half-spaces that keep
 *        (x - origin) . normal >= 0 in world coordinates, and the part of a
 *        ray segment [tIn, tOut] that they keep. What
 *        sptStochasticTetrahedraFS.glsl's SPT_CLIP_PLANES computes (in
 *        sptClipPlanes.glsl, with selects for the branches: the same results),
 *        and what the reference and the exact mapper apply in double.
 *
 * The convention is VTK's (vtkAbstractMapper::SetClippingPlanes, a
 * vtkPlaneCollection of vtkPlane): vtkOpenGLGPUVolumeRayCastMapper drops a
 * sample where dot(normal, origin - x) > 0, so it keeps the side the normal
 * points to, the plane itself included; VTK's polygonal mappers keep
 * gl_ClipDistance = dot(normal, x) - dot(normal, origin) >= 0, the same side.
 * As VTK's volume mappers, at most 6 planes.
 *
 * The kept part of a line is an intersection of half-lines, so one interval
 * (possibly empty): a segment keeps one piece, exact in closed form. The
 * scalar being linear along the segment, the piece's end scalars are the
 * linear interpolation at the clipped ends, and every estimator integrates
 * the piece exactly as it did the whole segment (the tables do not change).
 */
#ifndef sptClipping_h
#define sptClipping_h

#include "sptStochasticModelModule.h" // For export macro

#include <string>
#include <vector>

class vtkPlaneCollection;

namespace spt
{
/// VTK's volume mappers take up to 6 clipping planes.
constexpr int MaximumClipPlanes = 6;

/// A kept half-space: Normal . x + Offset >= 0, Normal of unit length.
struct HalfSpace
{
  double Normal[3] = { 0.0, 0.0, 1.0 };
  double Offset = 0.0;
};

/**
 * The half-space a vtkPlane keeps (origin, normal of any non-zero length).
 * False, with a sentence in error, for a zero, NaN or infinite normal or a
 * non-finite origin.
 */
SPTSTOCHASTICMODEL_EXPORT bool MakeHalfSpace(
  const double origin[3], const double normal[3], HalfSpace& plane, std::string& error);

/**
 * The half-spaces of a mapper's clipping planes (vtkAbstractMapper's
 * vtkPlaneCollection, world coordinates; nullptr or empty: none). False, with
 * a sentence in error naming the plane, for more than MaximumClipPlanes
 * planes or a bad plane (MakeHalfSpace); planes is then empty.
 */
SPTSTOCHASTICMODEL_EXPORT bool HalfSpacesFromPlanes(
  vtkPlaneCollection* collection, std::vector<HalfSpace>& planes, std::string& error);

/**
 * The same half-space in the coordinates y = M x of a 4 x 4 row-major affine
 * matrix M, given M's inverse (row-major): the plane's row vector times the
 * inverse, normalised again (so a non-rigid M is handled too).
 */
SPTSTOCHASTICMODEL_EXPORT HalfSpace TransformHalfSpace(
  const HalfSpace& plane, const double inverse[16]);

/// The same half-space for points relative to origin (y = x - origin).
SPTSTOCHASTICMODEL_EXPORT HalfSpace TranslateHalfSpace(
  const HalfSpace& plane, const double origin[3]);

/**
 * Clips [tIn, tOut] of the ray base + t direction to the half-spaces, in
 * place: each plane with (Normal . direction) > 0 raises tIn to its
 * crossing, one with < 0 lowers tOut; a ray parallel to a plane keeps all or
 * nothing by the side base lies on. Returns whether anything is left
 * (tOut > tIn); the interval is then the exact kept piece.
 */
template <typename Real>
inline bool ClipSegmentToHalfSpaces(const HalfSpace* planes, int count, const Real base[3],
  const Real direction[3], Real& tIn, Real& tOut)
{
  for (int k = 0; k < count; ++k)
  {
    const HalfSpace& p = planes[k];
    const Real at = Real(p.Normal[0]) * base[0] + Real(p.Normal[1]) * base[1] +
      Real(p.Normal[2]) * base[2] + Real(p.Offset);
    const Real rate = Real(p.Normal[0]) * direction[0] + Real(p.Normal[1]) * direction[1] +
      Real(p.Normal[2]) * direction[2];
    if (rate > Real(0))
    {
      tIn = tIn > -at / rate ? tIn : -at / rate;
    }
    else if (rate < Real(0))
    {
      tOut = tOut < -at / rate ? tOut : -at / rate;
    }
    else if (at < Real(0))
    {
      return false; // parallel, on the clipped side
    }
  }
  return tOut > tIn;
}

/// A clipped segment: its kept interval and the scalar at both ends.
struct ClippedSegment
{
  double TIn, TOut;
  double SIn, SOut;
};

/**
 * Clips a segment with the scalar linear from sIn at tIn to sOut at tOut:
 * false when nothing is kept; else the kept piece, with the scalar
 * interpolated at its ends (unchanged at an end that was not clipped).
 */
SPTSTOCHASTICMODEL_EXPORT bool ClipScalarSegment(const std::vector<HalfSpace>& planes,
  const double base[3], const double direction[3], double tIn, double tOut, double sIn,
  double sOut, ClippedSegment& clipped);
}

#endif
