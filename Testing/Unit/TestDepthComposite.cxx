// Depth compositing across ranks (Module/sptDepthComposite.h): the key
// orders particles by depth with ties to the lower rank, the winners' colours
// add up to the nearest particle's, and the frame agreement catches every
// disagreement the ranks could have before their collectives.
#include "sptDepthComposite.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace
{
std::vector<long long> Gather(const std::vector<spt::FrameTerms>& ranks)
{
  std::vector<long long> all(ranks.size() * spt::FrameTerms::Size);
  for (std::size_t r = 0; r < ranks.size(); ++r)
  {
    ranks[r].Pack(all.data() + r * spt::FrameTerms::Size);
  }
  return all;
}

spt::FrameTerms Terms(long long cells, long long x0, long long x1)
{
  spt::FrameTerms t;
  t.Width = 64;
  t.Height = 48;
  t.Seed = 3;
  t.Estimator = 3;
  t.Compositing = 1;
  t.Repetitions = 16;
  t.Keep = 1;
  t.Accumulated = 32;
  t.Region[0] = x0;
  t.Region[1] = 2;
  t.Region[2] = x1;
  t.Region[3] = 40;
  t.DrawnCells = cells;
  return t;
}
}

TEST(DepthComposite, KeysOrderAsDepthsThenRanks)
{
  EXPECT_LT(spt::particleKey(0.25f, 7), spt::particleKey(0.5f, 0));
  EXPECT_LT(spt::particleKey(0.5f, 1), spt::particleKey(0.5f, 2)); // a tie: the lower rank
  EXPECT_LT(spt::particleKey(0.999999f, 3), spt::particleKey(1.0f, 0)); // no particle is last
  EXPECT_LT(spt::particleKey(0.0f, 1), spt::particleKey(1e-30f, 0));
  EXPECT_EQ(spt::keyRank(spt::particleKey(0.3f, 5)), 5);
  EXPECT_EQ(spt::particleKey(-0.0f, 2), spt::particleKey(0.0f, 2));
  std::mt19937 random(1);
  std::uniform_real_distribution<float> depth(0.0f, 1.0f);
  for (int i = 0; i < 10000; ++i)
  {
    const float a = depth(random), b = depth(random);
    EXPECT_EQ(a < b, spt::particleKey(a, 1) < spt::particleKey(b, 0)) << a << " " << b;
  }
}

// Three ranks' particles over many pixels: the MIN of the keys, then every
// rank's colours where it won, summed, give each pixel its nearest particle.
TEST(DepthComposite, WinnersSumToTheNearestParticle)
{
  const int ranks = 3;
  const std::size_t pixels = 500;
  std::mt19937 random(2);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<std::vector<float>> colour(ranks, std::vector<float>(4 * pixels));
  std::vector<std::vector<float>> depth(ranks, std::vector<float>(pixels));
  for (int r = 0; r < ranks; ++r)
  {
    for (std::size_t p = 0; p < pixels; ++p)
    {
      const bool particle = unit(random) < 0.6f;
      depth[r][p] = particle ? unit(random) : 1.0f;
      for (int c = 0; c < 3; ++c)
      {
        colour[r][4 * p + c] = particle ? unit(random) : 0.0f;
      }
      colour[r][4 * p + 3] = particle ? 1.0f : 0.0f;
    }
  }
  depth[2][7] = depth[1][7] = 0.125f; // a tie goes to rank 1
  colour[1][4 * 7 + 3] = colour[2][4 * 7 + 3] = 1.0f;
  std::vector<spt::DepthKey> reduced(pixels, ~0ULL);
  for (int r = 0; r < ranks; ++r)
  {
    for (std::size_t p = 0; p < pixels; ++p)
    {
      reduced[p] = std::min(reduced[p], spt::particleKey(depth[r][p], r));
    }
  }
  std::vector<float> sum(4 * pixels, 0.0f);
  for (int r = 0; r < ranks; ++r)
  {
    spt::addWinningParticles(colour[r].data(), reduced.data(), r, pixels, sum.data());
  }
  for (std::size_t p = 0; p < pixels; ++p)
  {
    int nearest = 0;
    for (int r = 1; r < ranks; ++r)
    {
      nearest = depth[r][p] < depth[nearest][p] ? r : nearest;
    }
    for (int c = 0; c < 4; ++c)
    {
      EXPECT_EQ(sum[4 * p + c], colour[nearest][4 * p + c]) << "pixel " << p;
    }
  }
  EXPECT_EQ(spt::keyRank(reduced[7]), 1);
}

TEST(DepthComposite, AgreementUnionOffsetsAndMinimum)
{
  std::vector<spt::FrameTerms> ranks = { Terms(100, 10, 30), Terms(0, 0, 0), Terms(50, 5, 20) };
  ranks[2].Repetitions = 8; // its time budget allows fewer
  const std::vector<long long> all = Gather(ranks);
  const spt::FrameAgreement a0 = spt::AgreeOnFrame(all, 3, 0);
  ASSERT_TRUE(a0.Agreed) << a0.Error;
  EXPECT_EQ(a0.Repetitions, 8);
  EXPECT_TRUE(a0.Keep);
  EXPECT_EQ(a0.Region[0], 5); // the empty rank's region is left out
  EXPECT_EQ(a0.Region[1], 2);
  EXPECT_EQ(a0.Region[2], 30);
  EXPECT_EQ(a0.Region[3], 40);
  EXPECT_EQ(a0.CellOffset, 0);
  EXPECT_EQ(spt::AgreeOnFrame(all, 3, 1).CellOffset, 100);
  EXPECT_EQ(spt::AgreeOnFrame(all, 3, 2).CellOffset, 100);
  EXPECT_EQ(a0.TotalCells, 150);

  // One rank restarts its ensemble: every rank does.
  ranks[1].Keep = 0;
  EXPECT_FALSE(spt::AgreeOnFrame(Gather(ranks), 3, 0).Keep);
  ranks[1].Keep = 1;
  ranks[1].Accumulated = 16;
  EXPECT_FALSE(spt::AgreeOnFrame(Gather(ranks), 3, 0).Keep);

  // Every rank empty: an empty region, still agreed.
  const std::vector<spt::FrameTerms> empty = { Terms(0, 0, 0), Terms(0, 0, 0) };
  const spt::FrameAgreement none = spt::AgreeOnFrame(Gather(empty), 2, 1);
  EXPECT_TRUE(none.Agreed);
  EXPECT_EQ(none.Region[2], 0);
}

TEST(DepthComposite, DisagreementsAreNamed)
{
  std::vector<spt::FrameTerms> ranks = { Terms(10, 0, 8), Terms(10, 0, 8) };
  ranks[1].Width = 80;
  spt::FrameAgreement a = spt::AgreeOnFrame(Gather(ranks), 2, 0);
  EXPECT_FALSE(a.Agreed);
  EXPECT_NE(a.Error.find("image size (64 x 48 on rank 0, 80 x 48 on rank 1)"), std::string::npos)
    << a.Error;

  ranks[1] = Terms(10, 0, 8);
  ranks[1].Seed = 4;
  a = spt::AgreeOnFrame(Gather(ranks), 2, 1);
  EXPECT_FALSE(a.Agreed);
  EXPECT_NE(a.Error.find("seed"), std::string::npos) << a.Error;

  for (long long spt::FrameTerms::*field : { &spt::FrameTerms::Estimator,
         &spt::FrameTerms::DepthMode, &spt::FrameTerms::Compositing, &spt::FrameTerms::NearBits,
         &spt::FrameTerms::FarBits })
  {
    ranks[1] = Terms(10, 0, 8);
    ranks[1].*field += 1;
    EXPECT_FALSE(spt::AgreeOnFrame(Gather(ranks), 2, 0).Agreed);
  }

  std::vector<spt::FrameTerms> three = { Terms(1, 0, 8), Terms(1, 0, 8), Terms(1, 0, 8) };
  three[2].Failed = 1;
  a = spt::AgreeOnFrame(Gather(three), 3, 0);
  EXPECT_FALSE(a.Agreed);
  EXPECT_NE(a.Error.find("rank 2 could not render"), std::string::npos) << a.Error;
  three[0].Failed = 1;
  a = spt::AgreeOnFrame(Gather(three), 3, 1);
  EXPECT_NE(a.Error.find("ranks 0, 2 could not render"), std::string::npos) << a.Error;

  // A short gather (a rank that sent nothing) is an error, not a read past the end.
  EXPECT_FALSE(spt::AgreeOnFrame(std::vector<long long>(spt::FrameTerms::Size), 2, 0).Agreed);
}
