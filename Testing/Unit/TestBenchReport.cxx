// Unit tests of spt-bench's report (Examples/Cxx/sptBenchReport): the cost
// exponent over cell counts and the CSV round trip the plots are redrawn from.
#include "sptBenchReport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

TEST(BenchReport, CostExponentOfAPowerLaw)
{
  // t = 3 c^0.75 exactly: the least-squares slope is 0.75 for any counts.
  const std::vector<double> cells = { 187395.0, 1499160.0, 11993280.0 };
  std::vector<double> milliseconds;
  for (double c : cells)
  {
    milliseconds.push_back(3.0 * std::pow(c, 0.75));
  }
  EXPECT_NEAR(spt::FitCostExponent(cells, milliseconds), 0.75, 1e-12);
}

TEST(BenchReport, CostExponentOfTwoCountsIsTheLogRatio)
{
  const double exponent = spt::FitCostExponent({ 1000.0, 8000.0 }, { 100.0, 370.0 });
  EXPECT_NEAR(exponent, std::log(3.7) / std::log(8.0), 1e-12);
}

TEST(BenchReport, CostExponentNeedsTwoCellCounts)
{
  EXPECT_TRUE(std::isnan(spt::FitCostExponent({ 1000.0 }, { 5.0 })));
  EXPECT_TRUE(std::isnan(spt::FitCostExponent({ 1000.0, 1000.0 }, { 5.0, 6.0 })));
}

TEST(BenchReport, CsvRoundTrip)
{
  spt::BenchRow stochastic;
  stochastic.Method = "spt";
  stochastic.Depth = "Sampled";
  stochastic.Estimator = "stratified-coverage";
  stochastic.Repetitions = 16;
  stochastic.Volumes = 2;
  stochastic.Level = 1;
  stochastic.Cells = 1499160;
  stochastic.Median = 2937.25;
  stochastic.Min = 2891.0;
  stochastic.Max = 3092.5;
  stochastic.RMSE = 0.125;
  stochastic.PSNR = 18.06;
  stochastic.OverlapRMSE = 0.25;
  stochastic.RasterRatio = 5.5;
  stochastic.GPUBytesPerCell = 116.0;
  stochastic.HostBytesPerCell = 51.75;
  spt::BenchRow resample;
  resample.Method = "vtk-resample";
  resample.Median = 265.5;
  resample.RMSE = 0.0065;
  resample.PrepareMilliseconds = 4628.75;
  resample.Note = "128x128x128 image, step 0.02254, outside = sentinel";
  const std::string path = testing::TempDir() + "spt-bench-rows.csv";
  ASSERT_TRUE(spt::WriteBenchCsv({ stochastic, resample }, path));
  std::vector<spt::BenchRow> rows;
  ASSERT_TRUE(spt::ReadBenchCsv(path, rows));
  std::remove(path.c_str());
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].Method, "spt");
  EXPECT_EQ(rows[0].Depth, "Sampled");
  EXPECT_EQ(rows[0].Estimator, "stratified-coverage");
  EXPECT_EQ(rows[1].Estimator, "-");
  EXPECT_EQ(rows[0].Repetitions, 16);
  EXPECT_EQ(rows[0].Volumes, 2);
  EXPECT_EQ(rows[0].Level, 1);
  EXPECT_EQ(rows[0].Cells, 1499160);
  EXPECT_DOUBLE_EQ(rows[0].Median, 2937.25);
  EXPECT_DOUBLE_EQ(rows[0].OverlapRMSE, 0.25);
  EXPECT_DOUBLE_EQ(rows[0].HostBytesPerCell, 51.75);
  EXPECT_LT(rows[0].PrepareMilliseconds, 0.0); // not a vtk-resample row
  EXPECT_EQ(rows[1].Repetitions, 0);
  EXPECT_LT(rows[1].OverlapRMSE, 0.0);
  EXPECT_DOUBLE_EQ(rows[1].PrepareMilliseconds, 4628.75);
  EXPECT_EQ(rows[1].Note, resample.Note); // commas inside the quoted note survive
}
