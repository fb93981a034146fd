// Adaptive Gauss-Kronrod quadrature (template part of sptRayIntegral.h).
#include <algorithm>
#include <cmath>

namespace spt
{
namespace detail
{
// Kronrod 15-point abscissae on [-1, 1] (x[1], x[3], x[5] are Gauss 7 nodes, with 0)
// and weights: QUADPACK's values.
constexpr double KronrodNodes[8] = { 0.991455371120812639206854697526329,
  0.949107912342758524526189684047851, 0.864864423359769072789712788640926,
  0.741531185599394439863864773280788, 0.586087235467691130294144845693013,
  0.405845151377397166906606412076961, 0.207784955007898467600689403773245, 0.0 };
constexpr double KronrodWeights[8] = { 0.022935322010529224963732008058970,
  0.063092092629978553290700663189204, 0.104790010322250183839876322541518,
  0.140653259715525918745189590510238, 0.169004726639267902826583426598550,
  0.190350578064785409913256402421014, 0.204432940075298892414161999234649,
  0.209482141084727828012999174891714 };
constexpr double GaussWeights[4] = { 0.129484966168869693270611432679082,
  0.279705391489276667901467771423780, 0.381830050505118944950369775488975,
  0.417959183673469387755102040816327 };
constexpr int MaximumDepth = 50;

inline double MaximumMagnitude(double value)
{
  return std::abs(value);
}

inline double MaximumMagnitude(const Vector3& value)
{
  return std::max({ std::abs(value[0]), std::abs(value[1]), std::abs(value[2]) });
}
}

template <typename Function>
auto IntegrateAdaptively(const Function& f, double a, double b, double tolerance, int depth)
  -> decltype(f(a))
{
  using Value = decltype(f(a));
  const double center = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  const Value fCenter = f(center);
  Value kronrod = detail::KronrodWeights[7] * fCenter;
  Value gauss = detail::GaussWeights[3] * fCenter;
  for (int i = 0; i < 7; ++i)
  {
    const double dx = half * detail::KronrodNodes[i];
    const Value sum = f(center - dx) + f(center + dx);
    kronrod = kronrod + detail::KronrodWeights[i] * sum;
    if (i % 2 == 1)
    {
      gauss = gauss + detail::GaussWeights[i / 2] * sum;
    }
  }
  kronrod = half * kronrod;
  gauss = half * gauss;
  // |K15 - G7| over-estimates the error of K15: the result is conservative.
  const double error = detail::MaximumMagnitude(kronrod + (-1.0) * gauss);
  if (error <= tolerance || depth >= detail::MaximumDepth || !(half > 0.0))
  {
    return kronrod;
  }
  return IntegrateAdaptively(f, a, center, 0.5 * tolerance, depth + 1) +
    IntegrateAdaptively(f, center, b, 0.5 * tolerance, depth + 1);
}
}
