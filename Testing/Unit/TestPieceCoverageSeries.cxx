// The coverage integral of a linear piece by series at the Gauss nodes
// (sptPieceCoverageSeries.h) against the closed-form depth and against a
// composite Gauss rule with the nodes computed directly.
#include "sptDisjointRayIntegral.h"
#include "sptOpticalModel.h"
#include "sptPieceCoverageSeries.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

namespace
{
/// A random piece: length 1e-4..1, opacity from flat to steep, 1 / u 0.1..10.
spt::LinearPiece RandomPiece(std::mt19937& random)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  spt::LinearPiece piece;
  piece.Length = std::pow(10.0, -4.0 + 4.0 * unit(random));
  piece.Opacity0 = std::min(unit(random) * unit(random), spt::MaximumUnitOpacity);
  const double pick = unit(random);
  piece.Opacity1 = std::min(pick < 0.4 ? piece.Opacity0 * (1.0 + 0.1 * (unit(random) - 0.5))
      : pick < 0.5                     ? piece.Opacity0
                                       : unit(random),
    spt::MaximumUnitOpacity);
  piece.InverseUnitDistance = std::pow(10.0, -1.0 + 2.0 * unit(random));
  piece.Color0 = piece.Color1 = { 0.0, 0.0, 0.0 };
  return piece;
}

/// J by 4-point Gauss on 64 sub-intervals with the closed-form depth at each
/// node: its error is 64^-8 of the single rule's bound, far below the tolerances here.
double CompositeCoverage(const spt::LinearPiece& piece)
{
  auto coverage = [&piece](double x) { return -std::expm1(-spt::PieceOpticalDepthTo(piece, x)); };
  const double nodes[2] = { 0.339981043584856264802665759103244687,
    0.861136311594052575223946488892809505 };
  const double weights[2] = { 0.652145154862546142626936050778000593,
    0.347854845137453857373063949221999407 };
  const double step = piece.Length / 64;
  double sum = 0.0;
  for (int k = 0; k < 64; ++k)
  {
    const double centre = (k + 0.5) * step;
    for (int n = 0; n < 2; ++n)
    {
      sum += 0.5 * step * weights[n] *
        (coverage(centre - 0.5 * step * nodes[n]) + coverage(centre + 0.5 * step * nodes[n]));
    }
  }
  return sum;
}
}

TEST(PieceCoverageSeries, DepthSeriesStaysWithinItsProvenBound)
{
  // tau_K(x) against the closed form at eleven points of each piece, K = 0..8.
  std::mt19937 random(31);
  double worstRatio = 0.0;
  int bounded = 0;
  for (int i = 0; i < 2000; ++i)
  {
    const spt::LinearPiece piece = RandomPiece(random);
    const double tau = spt::PieceOpticalDepthTo(piece, piece.Length);
    for (int terms = 0; terms <= 8; ++terms)
    {
      const double bound = spt::PieceDepthSeriesBound(piece, terms);
      if (!std::isfinite(bound))
      {
        continue;
      }
      ++bounded;
      for (int j = 0; j <= 10; ++j)
      {
        const double x = piece.Length * j / 10.0;
        const double error =
          std::abs(spt::PieceDepthBySeries(piece, tau, terms, x) - spt::PieceOpticalDepthTo(piece, x));
        // The closed form's own rounding: (G(a) - G(a0)) / (a - a0), |G| <= 1,
        // loses 2^-52 / |a - a0| where a - a0 is small (1e-3 (1 - a) and up).
        const double spread = std::abs(piece.Opacity1 - piece.Opacity0) * j / 10.0;
        const double closedForm = spread > 0.0
          ? 4.5e-16 * x * piece.InverseUnitDistance / std::max(spread, 1e-3 * (1.0 - piece.Opacity0))
          : 0.0;
        EXPECT_LE(error, bound + closedForm + 1e-14 * tau) << "piece " << i << ", " << terms << " terms";
        if (bound > 1e-10 * tau)
        {
          worstRatio = std::max(worstRatio, error / bound);
        }
      }
    }
  }
  EXPECT_GT(bounded, 10000);
  // The bound is not vacuous: somewhere the truncation comes near it.
  EXPECT_GT(worstRatio, 0.05);
  std::cout << "largest depth error / bound " << worstRatio << "\n";
}

TEST(PieceCoverageSeries, CoverageWithinTheToleranceItWasGiven)
{
  // Tolerances from 1e-3 to 1e-9 of L tau (the share the ray integral gives
  // a piece is of that size): wherever the series path accepts, its error is
  // within the tolerance; it accepts wherever the rule's own bound fits
  // (thin pieces), and most thin pieces at the mapper's relative 1e-5.
  std::mt19937 random(37);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int accepted = 0, ruleFits = 0, thin = 0, thinAccepted = 0;
  double worstRatio = 0.0;
  for (int i = 0; i < 4000; ++i)
  {
    const spt::LinearPiece piece = RandomPiece(random);
    const double tau = spt::PieceOpticalDepthTo(piece, piece.Length);
    const double relative = std::pow(10.0, -3.0 - 6.0 * unit(random));
    const double tolerance = relative * piece.Length * tau;
    const double bound = spt::PieceGaussErrorBound(piece, tau);
    ruleFits += bound <= tolerance ? 1 : 0;
    double coverage = -1.0;
    spt::PieceSeriesOrders orders;
    const bool ok = spt::PieceCoverageBySeries(piece, tau, bound, tolerance, coverage, &orders);
    if (tau < 0.01 && relative >= 1e-5)
    {
      ++thin;
      thinAccepted += ok ? 1 : 0;
    }
    if (!ok)
    {
      EXPECT_EQ(coverage, -1.0); // left alone
      continue;
    }
    ++accepted;
    EXPECT_LE(orders.DepthTerms, 12);
    EXPECT_LE(orders.TaylorDegree, 12);
    const double error = std::abs(coverage - CompositeCoverage(piece));
    EXPECT_LE(error, tolerance) << "piece " << i << ": " << orders.DepthTerms << " terms, degree "
                                << orders.TaylorDegree;
    worstRatio = std::max(worstRatio, error / tolerance);
  }
  EXPECT_GT(accepted, 1000);
  EXPECT_GE(accepted, ruleFits * 0.95) << "of " << ruleFits;
  EXPECT_GT(thinAccepted, thin / 2) << thinAccepted << " of " << thin;
  std::cout << accepted << " pieces by series; largest error / tolerance " << worstRatio << "\n";
}

TEST(PieceCoverageSeries, OrdersGrowAsTheToleranceTightens)
{
  // The orders are the smallest that fit: a tight tolerance takes more terms
  // of both series than a loose one, and both results are within theirs.
  spt::LinearPiece piece = { 0.05, 0.3, 0.35, 2.0, { 0, 0, 0 }, { 0, 0, 0 } };
  const double tau = spt::PieceOpticalDepthTo(piece, piece.Length);
  const double bound = spt::PieceGaussErrorBound(piece, tau);
  spt::PieceSeriesOrders tight, loose;
  double a = 0.0, b = 0.0;
  ASSERT_TRUE(spt::PieceCoverageBySeries(piece, tau, bound, 1e-8, a, &tight));
  ASSERT_TRUE(spt::PieceCoverageBySeries(piece, tau, bound, 1e-5, b, &loose));
  EXPECT_GT(tight.TaylorDegree, loose.TaylorDegree);
  EXPECT_GT(tight.DepthTerms, loose.DepthTerms);
  const double exact = CompositeCoverage(piece);
  EXPECT_LE(std::abs(a - exact), 1e-8);
  EXPECT_LE(std::abs(b - exact), 1e-5);
  // Constant opacity: the depth is linear, no term of r is needed.
  piece.Opacity1 = piece.Opacity0;
  const double flatTau = spt::PieceOpticalDepthTo(piece, piece.Length);
  spt::PieceSeriesOrders flat;
  ASSERT_TRUE(spt::PieceCoverageBySeries(
    piece, flatTau, spt::PieceGaussErrorBound(piece, flatTau), 1e-8, a, &flat));
  EXPECT_LE(std::abs(a - CompositeCoverage(piece)), 1e-8);
  EXPECT_EQ(flat.DepthTerms, 0);
}
