#include "sptDisjointRayIntegral.h"

#include "sptOpticalModel.h"
#include "sptTransferFunction.h"

#include <algorithm>
#include <cmath>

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
double PieceCoverageIntegral(const LinearPiece& piece, double tolerance)
{
  // 1 - exp rather than expm1: J is wanted to an absolute tolerance, and exp is cheaper.
  auto coverage = [&piece](double x) { return 1.0 - std::exp(-PieceOpticalDepthTo(piece, x)); };
  return IntegrateAdaptively37(coverage, 0.0, piece.Length, std::max(tolerance, 1e-300));
}

//------------------------------------------------------------------------------
std::array<double, 3> PieceEmission(const LinearPiece& piece, double tolerance)
{
  const double coverage = -std::expm1(-PieceOpticalDepthTo(piece, piece.Length));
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
  const double integral = PieceCoverageIntegral(piece, tolerance / steepest);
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

  RayIntegral ray;
  std::vector<double> cuts; // this segment's piece ends, in t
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
    if (tf.IsTransparentOn(s0, s1))
    {
      continue;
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
      piece.InverseUnitDistance = 1.0 / tf.GetUnitDistance();
      for (int c = 0; c < 3; ++c)
      {
        piece.Color0[c] = 1.5 * cA[c] - 0.5 * cB[c];
        piece.Color1[c] = 1.5 * cB[c] - 0.5 * cA[c];
      }
      const double tau = PieceOpticalDepthTo(piece, pieceLength);
      // The piece's share of the tolerance: its weight in the pixel, as
      // spt::IntegrateRay shares it out.
      const double weight = -std::expm1(-tau);
      const std::array<double, 3> emitted =
        PieceEmission(piece, std::max(tolerance * weight, 1e-16));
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
