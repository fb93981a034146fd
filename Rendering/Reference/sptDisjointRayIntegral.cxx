#include "sptDisjointRayIntegral.h"

#include "sptLinearTransferTable.h"
#include "sptOpticalModel.h"
#include "sptPieceCoverageSeries.h"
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
  // pieces, most of them), its nodes from series where their remainders fit
  // too (no exp or log: sptPieceCoverageSeries.h); adaptive Gauss-Kronrod elsewhere.
  const double bound = PieceGaussErrorBound(piece, tau);
  if (bound <= tolerance)
  {
    double coverage;
    return PieceCoverageBySeries(piece, tau, bound, tolerance, coverage)
      ? coverage
      : PieceCoverageByGauss(piece);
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

namespace
{
/// PieceEmission, given also coverage = 1 - exp(-tau).
std::array<double, 3> EmissionWithCoverage(
  const LinearPiece& piece, double tolerance, double tau, double coverage)
{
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
}

//------------------------------------------------------------------------------
std::array<double, 3> PieceEmission(const LinearPiece& piece, double tolerance, double tau)
{
  return EmissionWithCoverage(piece, tolerance, tau, -std::expm1(-tau));
}

//------------------------------------------------------------------------------
bool IntegrateDisjointSegments(std::vector<RaySegment>& segments,
  const std::vector<const TransferFunction*>& transferFunctions, double tEnd, double tolerance,
  RayIntegral& result)
{
  std::vector<LinearTransferTable> tables(transferFunctions.size());
  std::vector<const LinearTransferTable*> pointers(transferFunctions.size(), nullptr);
  for (std::size_t m = 0; m < transferFunctions.size(); ++m)
  {
    if (transferFunctions[m])
    {
      tables[m].Build(*transferFunctions[m]);
      pointers[m] = &tables[m];
    }
  }
  return IntegrateDisjointSegments(segments, pointers, tEnd, tolerance, result);
}

namespace
{
/**
 * Calls visit(piece) for each piece of segment, clipped to [0, tEnd], in ray
 * order: split where the scalar crosses the table's breakpoints, so that on
 * each the opacity and colour are one interval's linear functions. Pieces
 * without medium are left out.
 */
template <typename Visit>
void ForEachPiece(
  const RaySegment& segment, const LinearTransferTable& table, double tEnd, Visit&& visit)
{
  const double t0 = std::max(segment.TFront, 0.0), t1 = std::min(segment.TBack, tEnd);
  if (!(t1 > t0))
  {
    return;
  }
  const double length = segment.TBack - segment.TFront;
  auto scalarAt = [&](double t) {
    return length > 0.0
      ? segment.SFront + (t - segment.TFront) / length * (segment.SBack - segment.SFront)
      : segment.SFront;
  };
  const double s0 = scalarAt(t0), s1 = scalarAt(t1);
  // Breakpoints strictly inside (low, high): [inside, beyond).
  const std::vector<double>& kinks = table.Breakpoints();
  const bool rising = s1 > s0;
  std::size_t inside = table.Locate(std::min(s0, s1)), beyond = inside;
  if (s1 != s0)
  {
    beyond = static_cast<std::size_t>(
      std::lower_bound(kinks.begin() + inside, kinks.end(), std::max(s0, s1)) - kinks.begin());
  }
  const std::size_t pieces = beyond - inside + 1;
  double tStart = t0, sStart = s0;
  for (std::size_t p = 0; p < pieces; ++p)
  {
    const bool last = p + 1 == pieces;
    const std::size_t index = rising ? inside + p : beyond - p;
    const double sEnd = last ? s1 : (rising ? kinks[index] : kinks[index - 1]);
    const double tEndOfPiece = last ? t1 : t0 + (sEnd - s0) / (s1 - s0) * (t1 - t0);
    const double pieceLength = tEndOfPiece - tStart;
    const LinearTransferTable::Interval& interval = table[index];
    const double sFrom = sStart;
    tStart = tEndOfPiece;
    sStart = sEnd;
    if (interval.Transparent || !(pieceLength > 0.0))
    {
      continue;
    }
    LinearPiece piece;
    piece.Length = pieceLength;
    piece.Opacity0 = std::min(
      std::max(interval.Opacity + interval.OpacitySlope * (sFrom - interval.Middle), 0.0),
      MaximumUnitOpacity);
    piece.Opacity1 = std::min(
      std::max(interval.Opacity + interval.OpacitySlope * (sEnd - interval.Middle), 0.0),
      MaximumUnitOpacity);
    if (piece.Opacity0 <= 0.0 && piece.Opacity1 <= 0.0)
    {
      continue;
    }
    piece.InverseUnitDistance = table.GetInverseUnitDistance();
    for (int c = 0; c < 3; ++c)
    {
      piece.Color0[c] = interval.Color[c] + interval.ColorSlope[c] * (sFrom - interval.Middle);
      piece.Color1[c] = interval.Color[c] + interval.ColorSlope[c] * (sEnd - interval.Middle);
    }
    visit(piece);
  }
}

/// Adds segment (one medium, nothing else there) behind what ray holds.
void AccumulateSegment(const RaySegment& segment, const LinearTransferTable& table, double tEnd,
  double tolerance, RayIntegral& ray)
{
  ForEachPiece(segment, table, tEnd, [&](const LinearPiece& piece) {
    const double tau = PieceOpticalDepthTo(piece, piece.Length);
    // The piece's share of the tolerance: its weight in the pixel, as
    // spt::IntegrateRay shares it out.
    const double weight = -std::expm1(-tau);
    const std::array<double, 3> emitted =
      EmissionWithCoverage(piece, std::max(tolerance * weight, 1e-16), tau, weight);
    for (int c = 0; c < 3; ++c)
    {
      ray.Color[c] += ray.Transmittance * emitted[c];
    }
    // exp(-tau) from the coverage where that keeps its relative precision.
    ray.Transmittance *= tau < 1.0 ? 1.0 - weight : std::exp(-tau);
  });
}

void SortByFront(std::vector<RaySegment>& segments)
{
  auto front = [](const RaySegment& a, const RaySegment& b) { return a.TFront < b.TFront; };
  if (!std::is_sorted(segments.begin(), segments.end(), front)) // a walk gives them in order
  {
    std::sort(segments.begin(), segments.end(), front);
  }
}
}

//------------------------------------------------------------------------------
bool IntegrateDisjointSegments(std::vector<RaySegment>& segments,
  const std::vector<const LinearTransferTable*>& tables, double tEnd, double tolerance,
  RayIntegral& result)
{
  SortByFront(segments);
  const double slack = 1e-9 * tEnd;
  for (std::size_t i = 1; i < segments.size(); ++i)
  {
    if (segments[i].TFront < segments[i - 1].TBack - slack)
    {
      return false;
    }
  }
  RayIntegral ray;
  for (const RaySegment& segment : segments)
  {
    AccumulateSegment(segment, *tables[segment.Volume], tEnd, tolerance, ray);
    if (ray.Transmittance < 1e-3 * tolerance)
    {
      break; // what lies behind adds less than the tolerance
    }
  }
  result = ray;
  return true;
}

//------------------------------------------------------------------------------
RayIntegral IntegrateSegments(std::vector<RaySegment>& segments,
  const std::vector<const LinearTransferTable*>& tables,
  const std::vector<const TransferFunction*>& transferFunctions, double tEnd, double tolerance,
  std::vector<RaySegment>& cluster)
{
  // Each medium's errors are at most tolerance times its weight in the
  // pixel, so they add up to at most tolerance: a piece's weight is
  // 1 - exp(-tau) of its depth, a cluster's that of the sum of its
  // segments' depths (extinctions add where they overlap), known before it
  // is integrated.
  SortByFront(segments);
  const double slack = 1e-9 * tEnd;
  RayIntegral ray;
  for (std::size_t i = 0; i < segments.size();)
  {
    // The cluster from i: every later segment that starts before the ones
    // so far end.
    std::size_t j = i + 1;
    double back = segments[i].TBack;
    while (j < segments.size() && segments[j].TFront < back - slack)
    {
      back = std::max(back, segments[j].TBack);
      ++j;
    }
    if (j == i + 1)
    {
      AccumulateSegment(segments[i], *tables[segments[i].Volume], tEnd, tolerance, ray);
    }
    else
    {
      double tau = 0.0;
      for (std::size_t k = i; k < j; ++k)
      {
        ForEachPiece(segments[k], *tables[segments[k].Volume], tEnd,
          [&tau](const LinearPiece& piece) { tau += PieceOpticalDepthTo(piece, piece.Length); });
      }
      const double front = std::max(segments[i].TFront, 0.0), end = std::min(back, tEnd);
      if (tau > 0.0 && end > front)
      {
        cluster.assign(segments.begin() + i, segments.begin() + j);
        const RayIntegral part = IntegrateRay(cluster, transferFunctions, front, end,
          std::max(tolerance * -std::expm1(-tau), 1e-16));
        for (int c = 0; c < 3; ++c)
        {
          ray.Color[c] += ray.Transmittance * part.Color[c];
        }
        ray.Transmittance *= part.Transmittance;
      }
    }
    if (ray.Transmittance < 1e-3 * tolerance)
    {
      break; // what lies behind adds less than the tolerance
    }
    i = j;
  }
  return ray;
}
}
