#include "sptDisjointRayIntegral.h"

#include "sptOpticalModel.h"
#include "sptTransferFunction.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spt
{
//------------------------------------------------------------------------------
double PieceOpticalDepthTo(const LinearPiece& piece, double x)
{
  if (!(x > 0.0))
  {
    return 0.0;
  }
  const double opacity =
    piece.Opacity0 + (piece.Opacity1 - piece.Opacity0) * std::min(1.0, x / piece.Length);
  return x * piece.InverseUnitDistance *
    meanExtinctionOfLinearOpacity(
      piece.Opacity0, std::min(std::max(opacity, 0.0), MaximumUnitOpacity));
}

//------------------------------------------------------------------------------
double PieceGaussErrorBound(const LinearPiece& piece, double tau)
{
  // f(x) = 1 - exp(-tau(x)) on [0, L], h = L / 2, x0 = h. a(x) is linear;
  // with t0 = 1 - a(x0) and da = |a1 - a0|, on the complex disc
  // |z - x0| <= rho h, q = rho da / (2 t0) < 1:
  //   1 - a(z) = t0 (1 - zeta), |zeta| <= q, so f is analytic there and
  //   |sigma(z)| <= (-ln t0 - ln(1 - q)) / u <= (a0m / t0 + q / (1 - q)) / u
  //   (-ln(1 - x) <= x / (1 - x)); |tau(z)| <= tau(x0) + rho h max |sigma|
  //   <= tau + rho h max |sigma| =: Z, and |f(z)| <= exp(Z) - 1 =: M.
  // Cauchy: the Taylor coefficients about x0 are at most M / (rho h)^k; the
  // n-point Gauss rule integrates degree 2n - 1 exactly, odd powers vanish in
  // both, and for even k both the integral and the rule of y^k lie in
  // [0, 2 h^(k+1)], so the error is at most
  //   sum_{j >= n} M (rho h)^(-2j) 2 h^(2j+1) = L M rho^(-2n) / (1 - rho^-2).
  const double da = std::abs(piece.Opacity1 - piece.Opacity0);
  const double middle = 0.5 * (piece.Opacity0 + piece.Opacity1);
  const double t0 = 1.0 - middle;
  const double rho = da > 0.0 ? std::min(8.0, t0 / da) : 8.0; // q <= 1/2
  if (!(rho > 1.5) || !(tau >= 0.0))
  {
    return std::numeric_limits<double>::infinity();
  }
  const double q = rho * da / (2.0 * t0);
  const double sigma = (middle / t0 + q / (1.0 - q)) * piece.InverseUnitDistance;
  const double z = tau + rho * 0.5 * piece.Length * sigma;
  if (!(z <= 1.0))
  {
    return std::numeric_limits<double>::infinity();
  }
  const double m = z + z * z; // exp(z) - 1 <= z + z^2 for z <= 1
  const double rho2 = rho * rho, rho8 = rho2 * rho2 * rho2 * rho2;
  return piece.Length * m / (rho8 * (1.0 - 1.0 / rho2));
}

//------------------------------------------------------------------------------
double PieceCoverageByGauss(const LinearPiece& piece)
{
  // Gauss-Legendre, 4 points on [-1, 1].
  static const double nodes[2] = { 0.339981043584856264802665759103244687,
    0.861136311594052575223946488892809505 };
  static const double weights[2] = { 0.652145154862546142626936050778000593,
    0.347854845137453857373063949221999407 };
  const double half = 0.5 * piece.Length;
  double sum = 0.0;
  for (int i = 0; i < 2; ++i)
  {
    const double low = half * (1.0 - nodes[i]), high = half * (1.0 + nodes[i]);
    sum += weights[i] *
      (-std::expm1(-PieceOpticalDepthTo(piece, low)) - std::expm1(-PieceOpticalDepthTo(piece, high)));
  }
  return half * sum;
}

//------------------------------------------------------------------------------
double PieceCoverageIntegral(const LinearPiece& piece, double tolerance, double tau)
{
  // The fixed rule where its proven bound is within the tolerance (thin
  // pieces, most of them); adaptive Gauss-Kronrod elsewhere.
  if (PieceGaussErrorBound(piece, tau) <= tolerance)
  {
    return PieceCoverageByGauss(piece);
  }
  // 1 - exp rather than expm1: J is wanted to an absolute tolerance, and exp is cheaper.
  auto coverage = [&piece](double x) { return 1.0 - std::exp(-PieceOpticalDepthTo(piece, x)); };
  return IntegrateAdaptively37(coverage, 0.0, piece.Length, std::max(tolerance, 1e-300));
}

//------------------------------------------------------------------------------
double PieceCoverageIntegral(const LinearPiece& piece, double tolerance)
{
  return PieceCoverageIntegral(piece, tolerance, PieceOpticalDepthTo(piece, piece.Length));
}

//------------------------------------------------------------------------------
std::array<double, 3> PieceEmission(const LinearPiece& piece, double tolerance)
{
  return PieceEmission(piece, tolerance, PieceOpticalDepthTo(piece, piece.Length));
}

//------------------------------------------------------------------------------
std::array<double, 3> PieceEmission(const LinearPiece& piece, double tolerance, double tau)
{
  const double coverage = -std::expm1(-tau);
  std::array<double, 3> slope;
  double steepest = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    slope[c] = (piece.Color1[c] - piece.Color0[c]) / piece.Length;
    steepest = std::max(steepest, std::abs(slope[c]));
  }
  std::array<double, 3> emission;
  if (!(steepest > 0.0))
  {
    for (int c = 0; c < 3; ++c)
    {
      emission[c] = piece.Color0[c] * coverage; // exact: c (1 - exp(-tau))
    }
    return emission;
  }
  // E = c(L) F(L) - c' J: the error of J counts |c'| times.
  const double integral = PieceCoverageIntegral(piece, tolerance / steepest, tau);
  for (int c = 0; c < 3; ++c)
  {
    emission[c] = piece.Color1[c] * coverage - slope[c] * integral;
  }
  return emission;
}

//------------------------------------------------------------------------------
bool IntegrateDisjointSegments(std::vector<RaySegment>& segments,
  const std::vector<const TransferFunction*>& transferFunctions, double tEnd, double tolerance,
  RayIntegral& result)
{
  std::sort(segments.begin(), segments.end(),
    [](const RaySegment& a, const RaySegment& b) { return a.TFront < b.TFront; });
  const double slack = 1e-9 * tEnd;
  for (std::size_t i = 1; i < segments.size(); ++i)
  {
    if (segments[i].TFront < segments[i - 1].TBack - slack)
    {
      return false;
    }
  }

  // Shading keeps the colour linear on a piece only with one normal per
  // segment (cell normals) and where the clamp at 1 cannot bind: otherwise
  // spt::IntegrateRay integrates the shaded colour as it varies.
  for (const RaySegment& segment : segments)
  {
    if (segment.Shading &&
      (segment.GradientFront != segment.GradientBack ||
        ShadingMayClamp(ComputeShadingFactors(segment.Shading->Coefficients,
          segment.GradientFront.data(), segment.Shading->Light.data()))))
    {
      return false;
    }
  }

  RayIntegral ray;
  thread_local std::vector<double> cuts; // this segment's piece ends, in t (no allocation per ray)
  for (const RaySegment& segment : segments)
  {
    const double t0 = std::max(segment.TFront, 0.0), t1 = std::min(segment.TBack, tEnd);
    if (!(t1 > t0))
    {
      continue;
    }
    const TransferFunction& tf = *transferFunctions[segment.Volume];
    const double length = segment.TBack - segment.TFront;
    auto scalarAt = [&](double t) {
      return length > 0.0
        ? segment.SFront + (t - segment.TFront) / length * (segment.SBack - segment.SFront)
        : segment.SFront;
    };
    const double s0 = scalarAt(t0), s1 = scalarAt(t1);
    if (!(segment.ExtinctionScale > 0.0) || tf.IsTransparentOn(s0, s1))
    {
      continue;
    }
    ShadingFactors shading; // the identity when unshaded
    if (segment.Shading)
    {
      shading = ComputeShadingFactors(
        segment.Shading->Coefficients, segment.GradientFront.data(), segment.Shading->Light.data());
    }
    // Pieces between the breakpoints the scalar crosses: opacity and colour
    // are linear on each.
    cuts.clear();
    cuts.push_back(t0);
    if (s1 != s0)
    {
      const double low = std::min(s0, s1), high = std::max(s0, s1);
      for (double kink : tf.Breakpoints())
      {
        if (kink > low && kink < high)
        {
          cuts.push_back(t0 + (kink - s0) / (s1 - s0) * (t1 - t0));
        }
      }
      std::sort(cuts.begin() + 1, cuts.end());
    }
    cuts.push_back(t1);
    for (std::size_t p = 0; p + 1 < cuts.size(); ++p)
    {
      const double pieceLength = cuts[p + 1] - cuts[p];
      if (!(pieceLength > 0.0))
      {
        continue;
      }
      // Sampled inside the piece (at 1/4 and 3/4) so that a step at a node
      // takes this side's value, then extended to the ends (as spt::IntegrateRay).
      const double sA = scalarAt(cuts[p] + 0.25 * pieceLength);
      const double sB = scalarAt(cuts[p] + 0.75 * pieceLength);
      const double aA = tf.Opacity(sA), aB = tf.Opacity(sB);
      if (aA <= 0.0 && aB <= 0.0)
      {
        continue;
      }
      const TransferFunction::Color cA = tf.ColorAt(sA), cB = tf.ColorAt(sB);
      LinearPiece piece;
      piece.Length = pieceLength;
      piece.Opacity0 = std::min(std::max(1.5 * aA - 0.5 * aB, 0.0), MaximumUnitOpacity);
      piece.Opacity1 = std::min(std::max(1.5 * aB - 0.5 * aA, 0.0), MaximumUnitOpacity);
      piece.InverseUnitDistance = segment.ExtinctionScale / tf.GetUnitDistance();
      for (int c = 0; c < 3; ++c)
      {
        piece.Color0[c] = shading.Scale * (1.5 * cA[c] - 0.5 * cB[c]) + shading.Offset;
        piece.Color1[c] = shading.Scale * (1.5 * cB[c] - 0.5 * cA[c]) + shading.Offset;
      }
      const double tau = PieceOpticalDepthTo(piece, pieceLength);
      // The piece's share of the tolerance: its weight in the pixel, as
      // spt::IntegrateRay shares it out.
      const double weight = -std::expm1(-tau);
      const std::array<double, 3> emitted =
        PieceEmission(piece, std::max(tolerance * weight, 1e-16), tau);
      for (int c = 0; c < 3; ++c)
      {
        ray.Color[c] += ray.Transmittance * emitted[c];
      }
      ray.Transmittance *= std::exp(-tau);
    }
    if (ray.Transmittance < 1e-3 * tolerance)
    {
      break; // what lies behind adds less than the tolerance
    }
  }
  result = ray;
  return true;
}
}
