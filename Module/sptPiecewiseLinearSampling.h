/**
 * @file sptPiecewiseLinearSampling.h
 * @brief Adaptive sampling of a function of the scalar into piecewise-linear
 *        nodes whose interpolant deviates from it by at most a tolerance per
 *        channel (docs/model.md section 2, "Transfer functions that are not
 *        linear").
 *
 * The transfer functions that VTK interpolates in another colour space than
 * RGB, or with a midpoint or sharpness other than 0.5 / 0, are not linear
 * between their nodes; the exact integrals (sptTransferFunction.h) need
 * linear pieces. The sampler bisects each interval between the given
 * breakpoints until the chord through the ends of every piece is within the
 * tolerance of the function at test points inside it. Jumps are found to the
 * double: a jump between adjacent doubles b- < b becomes two nodes, one at
 * b- with the value on the left and one at b with the value on the right, so
 * that positions stay strictly increasing and no scalar lies between them.
 *
 * Pure code: the function is any callable; sptTransferFunctionNodes.h feeds
 * it VTK's functions.
 */
#ifndef sptPiecewiseLinearSampling_h
#define sptPiecewiseLinearSampling_h

#include "sptStochasticModelModule.h" // For export macro

#include <cstddef>
#include <functional>
#include <vector>

namespace spt
{
/// values[0 .. channels) of the function at scalar s.
using ChannelFunction = std::function<void(double s, double* values)>;

/// The scale on which a channel's deviation is measured (e.g. opacity a as
/// the extinction -ln(1 - a)); the identity when empty.
using DeviationScale = std::function<double(double value)>;

struct PiecewiseLinearNodes
{
  int Channels = 1;
  std::vector<double> Scalars; ///< strictly increasing
  std::vector<double> Values;  ///< Scalars.size() x Channels
  /// The largest deviation measured at the test points of the accepted pieces.
  double LargestDeviation = 0.0;
  /// False when MaximumNodes stopped the refinement before the tolerance was met.
  bool WithinTolerance = true;
  /// Number of function evaluations it took.
  std::size_t Evaluations = 0;
};

struct PiecewiseLinearSampling
{
  /// The bound on |scale(chord) - scale(f)| per channel.
  double Tolerance = 1.0 / 1024.0;
  /**
   * A piece is accepted when the deviation at its TestPoints evenly spaced
   * interior points is at most Acceptance x Tolerance: the margin covers what
   * lies between the test points (the deviation of a smooth function from its
   * chord is nearly a parabola, largest near the middle, which is tested).
   */
  double Acceptance = 0.75;
  int TestPoints = 7;
  /// Bisection stops once this many nodes are out; the pieces still open
  /// then end with one node each (at most one per level of bisection).
  std::size_t MaximumNodes = std::size_t(1) << 16;
};

/**
 * Samples f on [breakpoints.front(), breakpoints.back()] (sorted; f may have
 * a kink anywhere, a jump only at a breakpoint or next to one). Every
 * breakpoint is a node; between breakpoints the intervals are bisected until
 * each piece's chord is within the tolerance. With one breakpoint (or all
 * equal) the result is that one node.
 */
SPTSTOCHASTICMODEL_EXPORT PiecewiseLinearNodes SamplePiecewiseLinear(const ChannelFunction& f,
  int channels, const std::vector<double>& breakpoints, const DeviationScale& scale,
  const PiecewiseLinearSampling& options = PiecewiseLinearSampling());

/**
 * Where a function that takes one value left of some scalar and another at
 * and right of it switches, on [low, high] (f(low) the left value, f(high)
 * the right one): the smallest double b in (low, high] whose value is nearer
 * the right value, by bisection to adjacent doubles.
 */
SPTSTOCHASTICMODEL_EXPORT double LocateJump(
  const ChannelFunction& f, int channels, double low, double high);

/// Linear interpolation of the nodes at s (the end values outside them), per channel.
SPTSTOCHASTICMODEL_EXPORT void InterpolateNodes(
  const PiecewiseLinearNodes& nodes, double s, double* values);
}

#endif
