/**
 * @file sptRayIntegral.h
 * @brief The exact emission-absorption integral along one ray through any
 *        number of overlapping volumes (docs/model.md section 1).
 *
 * The ray is given as segments, one per cell crossed, each with the scalar
 * linear in t between its ends and the volume it belongs to. The integral is
 * split at every segment end and at every transfer-function breakpoint
 * crossing, so that on each piece every volume's opacity and colour are
 * linear in t; there the optical depth is exact in closed form
 * (meanExtinctionOfLinearOpacity) and the emitted colour
 * sum_m c_m sigma_m exp(-tau) is integrated with adaptive Gauss-Kronrod
 * (7/15 points) to the tolerance, shared out over the pieces by their weight.
 */
#ifndef sptRayIntegral_h
#define sptRayIntegral_h

#include "sptRenderingReferenceModule.h" // For export macro
#include "sptShading.h"

#include <array>
#include <cmath>
#include <vector>

namespace spt
{
class TransferFunction;

/// How a volume's segments are shaded (docs/model.md section 8): the
/// coefficients and the unit headlight direction, in the rays' axes.
struct SegmentShading
{
  ShadingCoefficients Coefficients;
  std::array<double, 3> Light = { 0.0, 0.0, 1.0 };
};

/// A ray's crossing of one cell: the scalar goes linearly from SFront at
/// TFront to SBack at TBack. Shaded segments (Shading not null) carry the
/// scalar's gradient at both ends (linear in between: equal ends for cell
/// normals); ExtinctionScale is the gradient-opacity multiplier.
struct RaySegment
{
  double TFront, TBack;
  double SFront, SBack;
  int Volume;
  double ExtinctionScale = 1.0;
  const SegmentShading* Shading = nullptr;
  std::array<double, 3> GradientFront = { 0.0, 0.0, 0.0 };
  std::array<double, 3> GradientBack = { 0.0, 0.0, 0.0 };
};

/**
 * Gives segment its cell's shading: the gradient-opacity multiplier of the
 * cell's gradient (world axes) and, when shaded (not null), the shading with
 * that gradient at both ends (cell normals).
 */
inline void ShadeSegmentByCell(const VolumeShading& volume, const SegmentShading* shaded,
  const double gradient[3], RaySegment& segment)
{
  if (volume.GradientOpacity)
  {
    segment.ExtinctionScale = volume.GradientOpacityMultiplier.Evaluate(std::sqrt(
      gradient[0] * gradient[0] + gradient[1] * gradient[1] + gradient[2] * gradient[2]));
  }
  if (shaded)
  {
    segment.Shading = shaded;
    segment.GradientFront = { gradient[0], gradient[1], gradient[2] };
    segment.GradientBack = segment.GradientFront;
  }
}

struct RayIntegral
{
  std::array<double, 3> Color = { 0.0, 0.0, 0.0 }; ///< emitted colour reaching the eye
  double Transmittance = 1.0;                       ///< exp(-tau) over the whole ray
};

/**
 * Integrates the segments over [tStart, tEnd] (segments are clipped to it).
 * transferFunctions[m] belongs to volume m. tolerance is the absolute error
 * allowed per colour channel. The segment list is reordered.
 */
SPTRENDERINGREFERENCE_EXPORT RayIntegral IntegrateRay(std::vector<RaySegment>& segments,
  const std::vector<const TransferFunction*>& transferFunctions, double tStart, double tEnd,
  double tolerance);

/// An RGB value that the quadrature can add and scale.
struct Vector3 : std::array<double, 3>
{
};
inline Vector3 operator+(const Vector3& a, const Vector3& b)
{
  return { { { a[0] + b[0], a[1] + b[1], a[2] + b[2] } } };
}
inline Vector3 operator*(double s, const Vector3& a)
{
  return { { { s * a[0], s * a[1], s * a[2] } } };
}

/// Gauss-Kronrod 7/15 on [a, b] with bisection until the estimated error
/// (largest component) is below tolerance; f returns double or Vector3.
/// Exposed for its unit test.
template <typename Function>
auto IntegrateAdaptively(const Function& f, double a, double b, double tolerance, int depth = 0)
  -> decltype(f(a));
}

#include "sptRayIntegral.txx"

#endif
