/**
 * @file sptBenchReport.h
 * @brief What spt-bench prints and writes: the Markdown table, the CSV, the
 *        cost exponent over cell counts (--subdivide), and the plot's series.
 */
#ifndef sptBenchReport_h
#define sptBenchReport_h

#include "sptBenchMethods.h"
#include "sptBenchPlot.h"

#include <string>
#include <vector>

namespace spt
{
/// The Markdown table of rows on stdout.
void PrintBenchTable(const std::vector<BenchRow>& rows);

/// The rows as CSV; false when path cannot be written.
bool WriteBenchCsv(const std::vector<BenchRow>& rows, const std::string& path);

/// Rows back from WriteBenchCsv's file (to redraw a plot without measuring
/// again); false when path cannot be read or has no rows.
bool ReadBenchCsv(const std::string& path, std::vector<BenchRow>& rows);

/**
 * Least-squares slope of log(median frame time) against log(cell count):
 * t ~ cells^exponent. NaN with fewer than two distinct cell counts.
 */
double FitCostExponent(const std::vector<double>& cells, const std::vector<double>& milliseconds);

/// For each method (depth, LR, volumes) measured at several cell counts, the
/// cell counts, times and fitted exponent, on stdout; nothing if none.
void PrintCostExponents(const std::vector<BenchRow>& rows);

/**
 * For each spt depth-mode curve over LR (same volumes and cells) and each
 * other method's point: the spt error at that point's time and the spt time
 * at that point's error (log-log interpolation between LRs; beyond the
 * measured LRs the last segment is extended and marked), as ratios. The
 * curve is below the point when it reaches the point's error in at most the
 * point's time.
 */
void PrintCurveAgainstPoints(const std::vector<BenchRow>& rows);

/**
 * For each spt row of an estimator other than plain: its RMSE (whole image
 * and overlap) as a ratio to plain's at the same depth mode, LR, volumes and
 * cells, its time as a ratio to plain's at the same LR, and its RMSE as a
 * ratio to plain's at the same time (plain's curve over time, log-log
 * interpolated; * = beyond plain's measured times). Nothing without plain rows.
 */
void PrintEstimatorComparison(const std::vector<BenchRow>& rows);

/// One series per SPT depth mode (and split, and level) over LR; one point per other row.
std::vector<PlotSeries> BenchPlotSeries(const std::vector<BenchRow>& rows);
}

#endif
