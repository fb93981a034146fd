// Rays whose segments overlap in places (sptDisjointRayIntegral.h,
// spt::IntegrateSegments: pieces where they do not, the general mixture over
// each overlapping stretch) against the mixture over the whole ray.
#include "sptDisjointRayIntegral.h"
#include "sptLinearTransferTable.h"
#include "sptRayIntegral.h"
#include "sptTransferFunction.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

TEST(MixedRayIntegral, OverlappingStretchesAgreeWithTheMixtureOverTheWholeRay)
{
  // 300 rays: a chain of abutting cells of volume 0 (as a walk gives them)
  // and, over part of it, a second chain of volume 1 (another mesh that
  // overlaps there), through two random transfer functions; tolerance 1e-6.
  std::mt19937 random(47);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  spt::TransferFunction tfs[2];
  for (spt::TransferFunction& tf : tfs)
  {
    std::vector<std::array<double, 2>> opacity;
    std::vector<std::array<double, 4>> color;
    for (int n = 0; n <= 5; ++n)
    {
      opacity.push_back({ n / 5.0, n == 1 ? 0.0 : 0.6 * unit(random) });
      color.push_back({ n / 5.0, unit(random), unit(random), unit(random) });
    }
    std::string error;
    ASSERT_TRUE(tf.Build(opacity, color, 0.1 + unit(random), true, error)) << error;
  }
  spt::LinearTransferTable tables[2];
  tables[0].Build(tfs[0]);
  tables[1].Build(tfs[1]);
  const std::vector<const spt::TransferFunction*> transfers = { &tfs[0], &tfs[1] };
  const std::vector<const spt::LinearTransferTable*> pointers = { &tables[0], &tables[1] };
  const double tolerance = 1e-6;
  double largest = 0.0;
  int overlapping = 0;
  std::vector<spt::RaySegment> cluster;
  for (int r = 0; r < 300; ++r)
  {
    std::vector<spt::RaySegment> segments;
    auto chain = [&](int volume, double from, double to) {
      double t = from, s = unit(random);
      while (t < to)
      {
        const double length = std::min(to - t, 0.005 + 0.05 * unit(random));
        const double next = unit(random);
        segments.push_back({ t, t + length, s, next, volume });
        t += length;
        s = next;
      }
    };
    const double length = 0.5 + unit(random);
    chain(0, 0.0, length);
    if (unit(random) < 0.8)
    {
      const double from = length * unit(random);
      chain(1, from, std::min(length * 1.2, from + 0.5 * length * unit(random)));
      ++overlapping;
    }
    const double tEnd = length * (0.6 + 0.6 * unit(random));
    std::vector<spt::RaySegment> copy = segments;
    const spt::RayIntegral mixed =
      spt::IntegrateSegments(segments, pointers, transfers, tEnd, tolerance, cluster);
    const spt::RayIntegral whole = spt::IntegrateRay(copy, transfers, 0.0, tEnd, 1e-10);
    largest = std::max(largest, std::abs(mixed.Transmittance - whole.Transmittance));
    for (int c = 0; c < 3; ++c)
    {
      largest = std::max(largest, std::abs(mixed.Color[c] - whole.Color[c]));
    }
  }
  EXPECT_GT(overlapping, 200);
  EXPECT_LT(largest, tolerance);
  std::cout << "largest difference over 300 rays: " << largest << "\n";
}

TEST(MixedRayIntegral, DisjointRaysEqualTheDisjointIntegral)
{
  // Without overlap it is the piece-by-piece integral, bit for bit.
  spt::TransferFunction tf;
  std::string error;
  ASSERT_TRUE(tf.Build({ { 0.0, 0.1 }, { 1.0, 0.7 } }, { { 0.0, 1, 0, 0 }, { 1.0, 0, 0, 1 } },
    0.5, true, error));
  spt::LinearTransferTable table;
  table.Build(tf);
  std::vector<spt::RaySegment> segments = { { 0.0, 0.3, 0.2, 0.9, 0 }, { 0.3, 0.5, 0.9, 0.1, 0 },
    { 0.7, 1.0, 0.5, 0.5, 0 } };
  std::vector<spt::RaySegment> copy = segments, cluster;
  const spt::RayIntegral mixed = spt::IntegrateSegments(segments, { &table }, { &tf }, 2.0, 1e-6, cluster);
  spt::RayIntegral disjoint;
  ASSERT_TRUE(spt::IntegrateDisjointSegments(copy, { &table }, 2.0, 1e-6, disjoint));
  EXPECT_EQ(mixed.Transmittance, disjoint.Transmittance);
  EXPECT_EQ(mixed.Color, disjoint.Color);
  EXPECT_LT(mixed.Transmittance, 0.9); // something was integrated
}
