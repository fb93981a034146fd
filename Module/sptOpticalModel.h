/**
 * @file sptOpticalModel.h
 * @brief The optical model of ../shared/docs/SPT-MODEL.md as small pure functions.
 *
 * Every renderer in this project (the CPU reference, the mapper's CPU side and,
 * line for line, its GLSL) computes optical depth, opacity and particle depth
 * through these functions, so that they agree on one model. Names follow the
 * model: sigma is extinction (1/length), tau optical depth (dimensionless).
 *
 * Templates on the floating type so that tests can run the float path the GPU
 * takes next to the double path the reference takes.
 */
#ifndef sptOpticalModel_h
#define sptOpticalModel_h

#include <algorithm>
#include <cmath>

namespace spt
{

/// Largest transfer-function opacity used in the unit conversion; a -> 1 would
/// make the extinction infinite (SPT-MODEL section 2).
constexpr double MaximumUnitOpacity = 1.0 - 1e-6;

/**
 * Extinction sigma of a transfer-function opacity a, read as VTK documents
 * ScalarOpacityUnitDistance: a is the opacity accumulated over unitDistance.
 * sigma = -ln(1 - a) / u, with a clamped to [0, 1 - 1e-6].
 */
template <typename Real>
inline Real extinctionFromOpacity(Real opacity, Real unitDistance)
{
  const Real a = std::min(std::max(opacity, Real(0)), Real(MaximumUnitOpacity));
  return -std::log1p(-a) / unitDistance;
}

/// Opacity 1 - exp(-tau) of an optical depth, without cancellation for small tau.
template <typename Real>
inline Real opacityFromOpticalDepth(Real tau)
{
  return -std::expm1(-tau);
}

/// Transmittance exp(-tau) of an optical depth.
template <typename Real>
inline Real transmittance(Real tau)
{
  return std::exp(-tau);
}

/**
 * Optical depth of one ray segment of length L across which the scalar goes
 * linearly from sFront to sBack (SPT-MODEL section 3). cumulativeFront/Back are
 * the cumulative extinction S at the two scalars, sigmaFront the extinction at
 * sFront. Below relativeSwitch the difference quotient has lost its digits and
 * the limit L * sigma(sFront) takes over; the two agree to first order there,
 * so the switch is continuous up to O(ds * sigma').
 */
template <typename Real>
inline Real segmentOpticalDepth(Real length, Real sFront, Real sBack, Real cumulativeFront,
  Real cumulativeBack, Real sigmaFront, Real relativeSwitch)
{
  const Real ds = sBack - sFront;
  const Real scale = std::max(std::abs(sFront), std::abs(sBack));
  if (std::abs(ds) <= relativeSwitch * std::max(scale, Real(1e-30)))
  {
    return length * sigmaFront;
  }
  return length * std::max((cumulativeBack - cumulativeFront) / ds, Real(0));
}

/// The exponential variate tau* = -ln(1 - u) of a uniform u in [0, 1).
template <typename Real>
inline Real exponentialSample(Real u)
{
  return -std::log1p(-u);
}

} // namespace spt

#endif
