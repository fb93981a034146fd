// Adaptive Gauss-Kronrod 3/7 (template part of sptDisjointRayIntegral.h).
#include <cmath>

namespace spt
{
namespace detail
{
// Kronrod 7-point extension of Gauss 3 on [-1, 1]: nodes (0 and +-), weights.
constexpr double Kronrod7Nodes[3] = { 0.960491268708020283423507092629080,
  0.774596669241483377035853079956480, 0.434243749346802558002071502844628 };
constexpr double Kronrod7Weights[4] = { 0.104656226026467265193823857192073,
  0.268488089868333440728572280852428, 0.401397414775962222905051818618432,
  0.450916538658474142345110087045571 }; // last: the centre
constexpr double Gauss3Weights[2] = { 5.0 / 9.0, 8.0 / 9.0 }; // +-sqrt(3/5), centre
constexpr int MaximumDepth37 = 40;
}

template <typename Function>
double IntegrateAdaptively37(const Function& f, double a, double b, double tolerance, int depth)
{
  const double center = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  const double fCenter = f(center);
  double kronrod = detail::Kronrod7Weights[3] * fCenter;
  double gauss = detail::Gauss3Weights[1] * fCenter;
  for (int i = 0; i < 3; ++i)
  {
    const double dx = half * detail::Kronrod7Nodes[i];
    const double sum = f(center - dx) + f(center + dx);
    kronrod += detail::Kronrod7Weights[i] * sum;
    if (i == 1)
    {
      gauss += detail::Gauss3Weights[0] * sum;
    }
  }
  kronrod *= half;
  gauss *= half;
  // |K7 - G3| over-estimates the error of K7: the result is conservative.
  if (std::abs(kronrod - gauss) <= tolerance || depth >= detail::MaximumDepth37 || !(half > 0.0))
  {
    return kronrod;
  }
  return IntegrateAdaptively37(f, a, center, 0.5 * tolerance, depth + 1) +
    IntegrateAdaptively37(f, center, b, 0.5 * tolerance, depth + 1);
}
}
