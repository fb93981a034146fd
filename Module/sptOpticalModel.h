/**
 * @file sptOpticalModel.h
 * @brief The optical model of docs/model.md as small pure functions.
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
/// make the extinction infinite (docs/model.md section 2).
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

/**
 * The optical depth of one crossing of a translucent surface of opacity a:
 * -ln(1 - a), so that its transmittance is 1 - a (a clamped as above: a = 1,
 * an opaque surface, is a depth of 13.8, transmittance 1e-6). The exact-
 * coverage pass adds it to the volumes' optical depth along the ray.
 */
template <typename Real>
inline Real surfaceOpticalDepth(Real opacity)
{
  return extinctionFromOpacity(opacity, Real(1));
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
 * linearly from sFront to sBack (docs/model.md section 3). cumulativeFront/Back are
 * the cumulative extinction S at the two scalars, sigmaMiddle the extinction
 * at the middle scalar (sFront + sBack) / 2. When |ds| is below switchWidth
 * (a scalar width: the mapper uses one table entry, LimitSwitchWidth) the
 * difference quotient has lost its digits and the limit L * sigma takes over;
 * taken at the middle, the limit agrees with the quotient to O(ds^2), so the
 * switch is continuous to that order.
 */
template <typename Real>
inline Real segmentOpticalDepth(Real length, Real sFront, Real sBack, Real cumulativeFront,
  Real cumulativeBack, Real sigmaMiddle, Real switchWidth)
{
  const Real ds = sBack - sFront;
  if (std::abs(ds) <= switchWidth)
  {
    return length * sigmaMiddle;
  }
  return length * std::max((cumulativeBack - cumulativeFront) / ds, Real(0));
}

/**
 * Mean of -ln(1 - a) over a in [a0, a1] (either order): the extinction, in
 * units of 1/u, averaged over a piece where the transfer-function opacity is
 * linear. Multiplied by the piece's length / u it is the piece's exact optical
 * depth. Closed form (G(a1) - G(a0)) / (a1 - a0) with G(a) = (1 - a)(ln(1 - a) - 1);
 * for nearly equal ends, where that quotient cancels, the midpoint rule with
 * its second-order correction (exact to relative 1e-16 there). Both ends must
 * already be clamped to [0, MaximumUnitOpacity].
 */
template <typename Real>
inline Real meanExtinctionOfLinearOpacity(Real a0, Real a1)
{
  const Real width = std::abs(a1 - a0);
  const Real middle = Real(0.5) * (a0 + a1);
  const Real transparency = Real(1) - middle; // 1 - a at the middle, >= 1e-6
  if (width < Real(1e-3) * transparency)
  {
    const Real relative = width / transparency;
    return -std::log1p(-middle) + relative * relative / Real(24);
  }
  auto antiderivative = [](Real a) {
    const Real t = Real(1) - a;
    return t * (std::log(t) - Real(1));
  };
  return (antiderivative(a1) - antiderivative(a0)) / (a1 - a0);
}

/**
 * Integral over w in [0, 1] of w * (-ln(1 - a(w))), a(w) = a0 + (a1 - a0) w
 * (the order matters): with meanExtinctionOfLinearOpacity, the integral of
 * a linear colour times the extinction of a linear opacity over a piece,
 * c0 M0 + (c1 - c0) M1 (the cumulative colour tables of the track-length
 * estimator). Written as M0 / 2 + N, N = integral of (w - 1/2) g(a(w)): N's
 * closed form (H(x1) - H(x0)) / da^2 - M0 / 2 with x = 1 - a and
 * H(x) = x0 (x ln x - x) - x^2 ln x / 2 + x^2 / 4, or, for nearly equal ends
 * where that cancels, N's odd Taylor terms about the middle
 * r / 12 + r^3 / 240 + r^5 / 2240 + r^7 / 16128, r = da / x (below r = 0.05,
 * where they are exact to 1e-16 and the closed form to 1e-13).
 * Both ends must already be clamped to [0, MaximumUnitOpacity].
 */
template <typename Real>
inline Real fractionWeightedExtinctionOfLinearOpacity(Real a0, Real a1)
{
  const Real da = a1 - a0;
  const Real middle = Real(0.5) * (a0 + a1);
  const Real transparency = Real(1) - middle;
  const Real m0 = meanExtinctionOfLinearOpacity(a0, a1);
  if (std::abs(da) < Real(0.05) * transparency)
  {
    const Real r = da / transparency;
    const Real r2 = r * r;
    return Real(0.5) * m0 +
      r * (Real(1) / Real(12) +
            r2 * (Real(1) / Real(240) + r2 * (Real(1) / Real(2240) + r2 / Real(16128))));
  }
  const Real x0 = Real(1) - a0, x1 = Real(1) - a1;
  auto antiderivative = [x0](Real x) {
    const Real logX = std::log(x);
    return x0 * (x * logX - x) - Real(0.5) * x * x * logX + Real(0.25) * x * x;
  };
  return (antiderivative(x1) - antiderivative(x0)) / (da * da);
}

/// The exponential variate tau* = -ln(1 - u) of a uniform u in [0, 1).
template <typename Real>
inline Real exponentialSample(Real u)
{
  return -std::log1p(-u);
}

} // namespace spt

#endif
