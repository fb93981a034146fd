// The exact integral along rays of disjoint segments (sptDisjointRayIntegral.h,
// what vtkExactTetrahedraMapper integrates most rays with) against closed forms
// and against the general mixture spt::IntegrateRay on random rays.
#include "sptDisjointRayIntegral.h"
#include "sptRayIntegral.h"
#include "sptOpticalModel.h"
#include "sptTransferFunction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

TEST(DisjointRayIntegral, GaussKronrod37IsExactForPolynomialsAndConverges)
{
  // K7 over G3 is exact to degree 11; adaptively it converges on a steep exponential.
  auto x11 = [](double x) { return std::pow(x, 11) - 3.0 * x * x; };
  EXPECT_NEAR(spt::IntegrateAdaptively37(x11, 0.0, 1.0, 1e-1), 1.0 / 12.0 - 1.0, 1e-14);
  auto e = [](double x) { return std::exp(-50.0 * x); };
  EXPECT_NEAR(
    spt::IntegrateAdaptively37(e, 0.0, 1.0, 1e-12), (1.0 - std::exp(-50.0)) / 50.0, 1e-12);
}

TEST(DisjointRayIntegral, ConstantPieceIsTheClosedForm)
{
  // a constant, c constant: E = c (1 - (1 - a)^(L / u)).
  const spt::LinearPiece piece = { 2.5, 0.3, 0.3, 1.0 / 0.7, { 0.2, 0.5, 1.0 }, { 0.2, 0.5, 1.0 } };
  const double alpha = 1.0 - std::pow(1.0 - 0.3, 2.5 / 0.7);
  EXPECT_NEAR(-std::expm1(-spt::PieceOpticalDepthTo(piece, 2.5)), alpha, 1e-14);
  const std::array<double, 3> emission = spt::PieceEmission(piece, 1e-12);
  EXPECT_NEAR(emission[0], 0.2 * alpha, 1e-14);
  EXPECT_NEAR(emission[2], 1.0 * alpha, 1e-14);
}

TEST(DisjointRayIntegral, LinearColourByPartsMatchesDirectQuadrature)
{
  // E = integral c(x) sigma exp(-sigma x): constant sigma, closed form
  // c0 (1 - T) + c' (1 - T (1 + sigma L)) / sigma.
  const double a = 0.6, u = 0.5, length = 1.7;
  const double sigma = -std::log1p(-a) / u;
  const spt::LinearPiece piece = { length, a, a, 1.0 / u, { 0.1, 1.0, 0.0 }, { 0.9, 0.0, 0.0 } };
  const double transmittance = std::exp(-sigma * length);
  const std::array<double, 3> emission = spt::PieceEmission(piece, 1e-12);
  for (int c = 0; c < 2; ++c)
  {
    const double slope = (piece.Color1[c] - piece.Color0[c]) / length;
    const double expected = piece.Color0[c] * (1.0 - transmittance) +
      slope * (1.0 - transmittance * (1.0 + sigma * length)) / sigma;
    EXPECT_NEAR(emission[c], expected, 1e-11) << "channel " << c;
  }
}

TEST(DisjointRayIntegral, OverlappingSegmentsAreLeftToTheMixture)
{
  spt::TransferFunction tf;
  std::string error;
  ASSERT_TRUE(tf.Build({ { 0.0, 0.5 }, { 1.0, 0.5 } }, { { 0.0, 1, 1, 1 }, { 1.0, 1, 1, 1 } }, 1.0,
    true, error));
  std::vector<const spt::TransferFunction*> tfs = { &tf, &tf };
  std::vector<spt::RaySegment> segments = { { 1.0, 2.0, 0.5, 0.5, 0 }, { 1.5, 2.5, 0.5, 0.5, 1 } };
  spt::RayIntegral result;
  result.Transmittance = -1.0;
  EXPECT_FALSE(spt::IntegrateDisjointSegments(segments, tfs, 10.0, 1e-6, result));
  EXPECT_EQ(result.Transmittance, -1.0); // left alone
}

TEST(DisjointRayIntegral, RandomRaysAgreeWithTheMixture)
{
  // 400 rays of 1..40 abutting cells (random order), random scalars, through
  // two random piecewise-linear transfer functions (steps, stiff ranges, a
  // zero-opacity gap), clipped by a random far end: both integrals to 1e-8.
  std::mt19937 random(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  spt::TransferFunction tfs[2];
  for (spt::TransferFunction& tf : tfs)
  {
    std::vector<std::array<double, 2>> opacity;
    std::vector<std::array<double, 4>> color;
    for (int n = 0; n <= 6; ++n)
    {
      const double s = n / 6.0;
      const double a = n == 2 ? 0.0 : (n == 4 ? 0.999 : unit(random));
      opacity.push_back({ s, a });
      color.push_back({ s, unit(random), unit(random), unit(random) });
    }
    opacity.push_back({ 5.0 / 6.0, 0.05 }); // a step (two nodes at one scalar)
    std::sort(opacity.begin(), opacity.end(),
      [](const std::array<double, 2>& x, const std::array<double, 2>& y) { return x[0] < y[0]; });
    std::string error;
    ASSERT_TRUE(tf.Build(opacity, color, 0.05 + unit(random), true, error)) << error;
  }
  std::vector<const spt::TransferFunction*> pointers = { &tfs[0], &tfs[1] };
  double largest = 0.0;
  for (int r = 0; r < 400; ++r)
  {
    std::vector<spt::RaySegment> segments;
    const int count = 1 + static_cast<int>(unit(random) * 40);
    double t = unit(random), s = unit(random);
    for (int i = 0; i < count; ++i)
    {
      const double length = 0.01 + 0.2 * unit(random);
      const double next = unit(random);
      segments.push_back({ t, t + length, s, next, unit(random) < 0.5 ? 0 : 1 });
      t += length * (unit(random) < 0.2 ? 1.5 : 1.0); // sometimes a gap
      s = next;
    }
    std::shuffle(segments.begin(), segments.end(), random);
    const double tEnd = t * (0.5 + unit(random));
    std::vector<spt::RaySegment> copy = segments;
    spt::RayIntegral disjoint;
    ASSERT_TRUE(spt::IntegrateDisjointSegments(segments, pointers, tEnd, 1e-9, disjoint));
    const spt::RayIntegral mixture = spt::IntegrateRay(copy, pointers, 0.0, tEnd, 1e-9);
    largest = std::max(largest, std::abs(disjoint.Transmittance - mixture.Transmittance));
    for (int c = 0; c < 3; ++c)
    {
      largest = std::max(largest, std::abs(disjoint.Color[c] - mixture.Color[c]));
    }
  }
  EXPECT_LT(largest, 1e-8);
  std::cout << "largest difference over 400 rays: " << largest << "\n";
}

TEST(DisjointRayIntegral, FixedGaussRuleStaysWithinItsProvenBound)
{
  // Random pieces from very thin to thick, flat to steep opacity: wherever
  // the bound is finite, the 4-point rule's error against an adaptive
  // integral to 1e-15 is within it; thin pieces get a usable bound.
  std::mt19937 random(23);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int bounded = 0, thin = 0, thinBounded = 0;
  double worstRatio = 0.0;
  for (int i = 0; i < 4000; ++i)
  {
    spt::LinearPiece piece;
    piece.Length = std::pow(10.0, -4.0 + 4.0 * unit(random));
    piece.Opacity0 = std::min(unit(random) * unit(random), spt::MaximumUnitOpacity);
    piece.Opacity1 = std::min(
      unit(random) < 0.5 ? piece.Opacity0 * (1.0 + 0.1 * (unit(random) - 0.5)) : unit(random),
      spt::MaximumUnitOpacity);
    piece.InverseUnitDistance = std::pow(10.0, -1.0 + 2.0 * unit(random));
    piece.Color0 = piece.Color1 = { 0.0, 0.0, 0.0 };
    const double tau = spt::PieceOpticalDepthTo(piece, piece.Length);
    const double bound = spt::PieceGaussErrorBound(piece, tau);
    if (tau < 0.01)
    {
      ++thin;
      thinBounded += bound <= 1e-5 * piece.Length * tau ? 1 : 0;
    }
    if (!std::isfinite(bound))
    {
      continue;
    }
    ++bounded;
    // The reference: composite 4-point Gauss on 64 sub-intervals (error far
    // below the single rule's: the same bound with L / 64, i.e. 64^-8 of it).
    auto coverage = [&piece](double x) { return -std::expm1(-spt::PieceOpticalDepthTo(piece, x)); };
    double exact = 0.0;
    const double nodes[2] = { 0.339981043584856264802665759103244687,
      0.861136311594052575223946488892809505 };
    const double weights[2] = { 0.652145154862546142626936050778000593,
      0.347854845137453857373063949221999407 };
    const double step = piece.Length / 64;
    for (int k = 0; k < 64; ++k)
    {
      const double centre = (k + 0.5) * step;
      for (int n = 0; n < 2; ++n)
      {
        exact += 0.5 * step * weights[n] *
          (coverage(centre - 0.5 * step * nodes[n]) + coverage(centre + 0.5 * step * nodes[n]));
      }
    }
    const double error = std::abs(spt::PieceCoverageByGauss(piece) - exact);
    EXPECT_LE(error, bound + 1e-14 * exact) << "piece " << i;
    worstRatio = std::max(worstRatio, error / (bound + 1e-300));
  }
  EXPECT_GT(bounded, 1000);
  // Most thin pieces meet a relative tolerance of 1e-5 with the fixed rule.
  EXPECT_GT(thinBounded, thin / 2) << thinBounded << " of " << thin;
  std::cout << bounded << " pieces bounded; largest error / bound " << worstRatio << "\n";
}
