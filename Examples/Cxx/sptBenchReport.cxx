#include "sptBenchReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

namespace spt
{
namespace
{
std::string Format(const char* format, double value)
{
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

/// "-" for values a row does not have (negative).
std::string Optional(const char* format, double value)
{
  return value >= 0.0 ? Format(format, value) : std::string("-");
}

std::string RepetitionText(const BenchRow& row)
{
  return row.Repetitions > 0 ? std::to_string(row.Repetitions) : "-";
}

/// Rows measured at several cell counts belong to one curve when this matches.
std::string CurveKey(const BenchRow& row)
{
  return row.Method + "|" + row.Depth + "|" + row.Estimator + "|" + RepetitionText(row) + "|" +
    std::to_string(row.Volumes);
}
}

//------------------------------------------------------------------------------
void PrintBenchTable(const std::vector<BenchRow>& rows)
{
  std::printf("| method | depth | estimator | LR | volumes | cells | median ms | min ms | max ms | "
              "RMSE | PSNR dB | RMSE overlap | x raster | GPU B/cell | host B/cell | "
              "resample ms | note |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const BenchRow& row : rows)
  {
    std::printf("| %s | %s | %s | %s | %d | %lld | %.1f | %.1f | %.1f | %s | %s | %s | %s | %s | "
                "%s | %s | %s |\n",
      row.Method.c_str(), row.Depth.c_str(), row.Estimator.c_str(), RepetitionText(row).c_str(),
      row.Volumes,
      static_cast<long long>(row.Cells), row.Median, row.Min, row.Max,
      Optional("%.5f", row.RMSE).c_str(), Optional("%.2f", row.PSNR).c_str(),
      Optional("%.5f", row.OverlapRMSE).c_str(), Optional("%.2f", row.RasterRatio).c_str(),
      Optional("%.1f", row.GPUBytesPerCell).c_str(), Optional("%.1f", row.HostBytesPerCell).c_str(),
      Optional("%.1f", row.PrepareMilliseconds).c_str(), row.Note.c_str());
  }
}

//------------------------------------------------------------------------------
bool WriteBenchCsv(const std::vector<BenchRow>& rows, const std::string& path)
{
  std::ofstream csv(path);
  csv << "method,depth,estimator,lr,volumes,level,cells,median_ms,min_ms,max_ms,rmse,psnr_db,rmse_overlap,"
         "x_raster,gpu_bytes_per_cell,host_bytes_per_cell,resample_ms,note\n";
  auto optional = [](double value) { return value >= 0.0 ? std::to_string(value) : ""; };
  for (const BenchRow& row : rows)
  {
    csv << row.Method << "," << row.Depth << "," << row.Estimator << "," << RepetitionText(row)
        << "," << row.Volumes
        << "," << row.Level << "," << row.Cells << "," << row.Median << "," << row.Min << ","
        << row.Max << "," << optional(row.RMSE) << "," << optional(row.PSNR) << ","
        << optional(row.OverlapRMSE) << "," << optional(row.RasterRatio) << ","
        << optional(row.GPUBytesPerCell) << "," << optional(row.HostBytesPerCell) << ","
        << optional(row.PrepareMilliseconds) << ",\""
        << row.Note << "\"\n";
  }
  return static_cast<bool>(csv);
}

//------------------------------------------------------------------------------
bool ReadBenchCsv(const std::string& path, std::vector<BenchRow>& rows)
{
  std::ifstream csv(path);
  std::string line;
  if (!std::getline(csv, line))
  {
    return false;
  }
  rows.clear();
  while (std::getline(csv, line))
  {
    std::vector<std::string> fields;
    std::size_t start = 0;
    // The note (last, quoted) may hold commas: the first 17 fields do not.
    while (fields.size() < 17)
    {
      const std::size_t comma = line.find(',', start);
      fields.push_back(line.substr(start, comma == std::string::npos ? comma : comma - start));
      if (comma == std::string::npos)
      {
        break;
      }
      start = comma + 1;
    }
    if (fields.size() < 17)
    {
      return false;
    }
    // Estimator (third) is read here; the fields after it as before it came.
    const std::string estimator = fields[2];
    fields.erase(fields.begin() + 2);
    auto number = [](const std::string& text) { return text.empty() ? -1.0 : std::stod(text); };
    BenchRow row;
    row.Method = fields[0];
    row.Depth = fields[1];
    row.Estimator = estimator;
    row.Repetitions = fields[2] == "-" ? 0 : std::stoi(fields[2]);
    row.Volumes = std::stoi(fields[3]);
    row.Level = std::stoi(fields[4]);
    row.Cells = std::stoll(fields[5]);
    row.Median = number(fields[6]);
    row.Min = number(fields[7]);
    row.Max = number(fields[8]);
    row.RMSE = number(fields[9]);
    row.PSNR = number(fields[10]);
    row.OverlapRMSE = number(fields[11]);
    row.RasterRatio = number(fields[12]);
    row.GPUBytesPerCell = number(fields[13]);
    row.HostBytesPerCell = number(fields[14]);
    row.PrepareMilliseconds = number(fields[15]);
    const std::string note = line.substr(start);
    row.Note = note.size() >= 2 ? note.substr(1, note.size() - 2) : "";
    rows.push_back(row);
  }
  return !rows.empty();
}

//------------------------------------------------------------------------------
double FitCostExponent(const std::vector<double>& cells, const std::vector<double>& milliseconds)
{
  const std::size_t n = std::min(cells.size(), milliseconds.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    mx += std::log(cells[i]) / n;
    my += std::log(milliseconds[i]) / n;
  }
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double dx = std::log(cells[i]) - mx;
    sxx += dx * dx;
    sxy += dx * (std::log(milliseconds[i]) - my);
  }
  // Two points: exactly log(t2 / t1) / log(c2 / c1).
  return sxx > 1e-12 ? sxy / sxx : std::numeric_limits<double>::quiet_NaN();
}

//------------------------------------------------------------------------------
void PrintCostExponents(const std::vector<BenchRow>& rows)
{
  std::vector<std::string> keys;
  for (const BenchRow& row : rows)
  {
    if (std::find(keys.begin(), keys.end(), CurveKey(row)) == keys.end())
    {
      keys.push_back(CurveKey(row));
    }
  }
  bool header = false;
  for (const std::string& key : keys)
  {
    std::vector<double> cells, milliseconds;
    const BenchRow* first = nullptr;
    std::string cellText, timeText;
    for (const BenchRow& row : rows)
    {
      if (CurveKey(row) == key && row.Cells > 0 && row.Median > 0.0)
      {
        first = first ? first : &row;
        cells.push_back(static_cast<double>(row.Cells));
        milliseconds.push_back(row.Median);
        cellText += (cellText.empty() ? "" : " / ") + std::to_string(row.Cells);
        timeText += (timeText.empty() ? "" : " / ") + Format("%.1f", row.Median);
      }
    }
    const double exponent = FitCostExponent(cells, milliseconds);
    if (!first || std::isnan(exponent))
    {
      continue;
    }
    if (!header)
    {
      std::printf("\nframe time against cell count, fitted exponent (t ~ cells^e, least "
                  "squares in log-log; for two counts log(t2/t1) / log(c2/c1)):\n\n"
                  "| method | depth | LR | cells | median ms | exponent |\n"
                  "|---|---|---|---|---|---|\n");
      header = true;
    }
    std::printf("| %s | %s | %s | %s | %s | %.3f |\n", first->Method.c_str(),
      first->Depth.c_str(), RepetitionText(*first).c_str(), cellText.c_str(), timeText.c_str(),
      exponent);
  }
}

//------------------------------------------------------------------------------
namespace
{
/// y at x on the polyline (xs increasing) in log-log; extended past the ends
/// along the nearest segment (extrapolated set).
double InterpolateLogLog(
  const std::vector<double>& xs, const std::vector<double>& ys, double x, bool& extrapolated)
{
  const std::size_t n = xs.size();
  std::size_t i = 0;
  while (i + 2 < n && x > xs[i + 1])
  {
    ++i;
  }
  extrapolated = x < xs.front() || x > xs.back();
  const double u = (std::log(x) - std::log(xs[i])) / (std::log(xs[i + 1]) - std::log(xs[i]));
  return std::exp(std::log(ys[i]) + u * (std::log(ys[i + 1]) - std::log(ys[i])));
}
}

void PrintCurveAgainstPoints(const std::vector<BenchRow>& rows)
{
  bool header = false;
  std::vector<std::string> done;
  for (const BenchRow& curveRow : rows)
  {
    const std::string key = curveRow.Depth + "|" + curveRow.Estimator + "|" +
      std::to_string(curveRow.Volumes) + "|" + std::to_string(curveRow.Cells);
    if (curveRow.Method != "spt" || std::find(done.begin(), done.end(), key) != done.end())
    {
      continue;
    }
    done.push_back(key);
    // The curve: this depth mode's rows over LR, by time.
    std::vector<const BenchRow*> curve;
    for (const BenchRow& row : rows)
    {
      if (row.Method == "spt" && row.Depth == curveRow.Depth &&
        row.Estimator == curveRow.Estimator && row.Volumes == curveRow.Volumes &&
        row.Cells == curveRow.Cells && row.RMSE > 0.0)
      {
        curve.push_back(&row);
      }
    }
    std::sort(curve.begin(), curve.end(),
      [](const BenchRow* a, const BenchRow* b) { return a->Median < b->Median; });
    if (curve.size() < 2)
    {
      continue;
    }
    std::vector<double> times, errors;
    for (const BenchRow* row : curve)
    {
      times.push_back(row->Median);
      errors.push_back(row->RMSE);
    }
    // Time at an error: the same polyline read the other way (errors fall as time grows).
    std::vector<double> errorsUp(errors.rbegin(), errors.rend());
    std::vector<double> timesDown(times.rbegin(), times.rend());
    for (const BenchRow& point : rows)
    {
      if (point.Method.compare(0, 3, "vtk") != 0 || point.RMSE <= 0.0 ||
        point.Volumes != curveRow.Volumes || point.Cells != curveRow.Cells)
      {
        continue;
      }
      if (!header)
      {
        std::printf("\nspt curve against each other method's point (log-log interpolation over "
                    "LR; * = beyond the LRs measured):\n\n"
                    "| spt depth | spt estimator | method | its ms | its RMSE | spt RMSE at its "
                    "time | error ratio spt / it | spt ms to its RMSE | time ratio spt / it | "
                    "spt curve below |\n|---|---|---|---|---|---|---|---|---|---|\n");
        header = true;
      }
      bool outsideTime, outsideError;
      const double errorAtTime = InterpolateLogLog(times, errors, point.Median, outsideTime);
      const double timeAtError =
        InterpolateLogLog(errorsUp, timesDown, point.RMSE, outsideError);
      std::printf("| %s | %s | %s | %.1f | %.5f | %.5f%s | %.2f | %.1f%s | %.2f | %s |\n",
        curveRow.Depth.c_str(), curveRow.Estimator.c_str(), point.Method.c_str(), point.Median, point.RMSE, errorAtTime,
        outsideTime ? "*" : "", errorAtTime / point.RMSE, timeAtError, outsideError ? "*" : "",
        timeAtError / point.Median, timeAtError <= point.Median ? "yes" : "no");
    }
  }
}

//------------------------------------------------------------------------------
void PrintEstimatorComparison(const std::vector<BenchRow>& rows)
{
  bool header = false;
  for (const BenchRow& row : rows)
  {
    if (row.Method != "spt" || row.Estimator == "plain" || row.Estimator == "-" || row.RMSE <= 0.0)
    {
      continue;
    }
    auto samePlace = [&row](const BenchRow& other) {
      return other.Method == "spt" && other.Estimator == "plain" && other.Depth == row.Depth &&
        other.Volumes == row.Volumes && other.Cells == row.Cells && other.RMSE > 0.0;
    };
    const BenchRow* plain = nullptr;
    std::vector<const BenchRow*> curve; // plain's rows over time
    for (const BenchRow& other : rows)
    {
      if (samePlace(other))
      {
        curve.push_back(&other);
        plain = other.Repetitions == row.Repetitions ? &other : plain;
      }
    }
    if (!plain)
    {
      continue;
    }
    std::sort(curve.begin(), curve.end(),
      [](const BenchRow* a, const BenchRow* b) { return a->Median < b->Median; });
    std::string atTime = "-";
    if (curve.size() >= 2)
    {
      std::vector<double> times, errors;
      for (const BenchRow* point : curve)
      {
        times.push_back(point->Median);
        errors.push_back(point->RMSE);
      }
      bool outside = false;
      const double plainAtTime = InterpolateLogLog(times, errors, row.Median, outside);
      atTime = Format("%.3f", row.RMSE / plainAtTime) + (outside ? "*" : "");
    }
    if (!header)
    {
      std::printf("\nestimators against plain (same depth mode, LR, volumes and cells; at the "
                  "same time: plain's curve over time, log-log; * = beyond its times):\n\n"
                  "| estimator | depth | LR | RMSE | plain RMSE | RMSE ratio, same LR | "
                  "RMSE overlap ratio, same LR | time ratio, same LR | RMSE ratio, same time "
                  "|\n|---|---|---|---|---|---|---|---|---|\n");
      header = true;
    }
    const std::string overlap = row.OverlapRMSE > 0.0 && plain->OverlapRMSE > 0.0
      ? Format("%.3f", row.OverlapRMSE / plain->OverlapRMSE)
      : std::string("-");
    std::printf("| %s | %s | %d | %.5f | %.5f | %.3f | %s | %.2f | %s |\n", row.Estimator.c_str(),
      row.Depth.c_str(), row.Repetitions, row.RMSE, plain->RMSE, row.RMSE / plain->RMSE,
      overlap.c_str(), row.Median / plain->Median, atTime.c_str());
  }
}

//------------------------------------------------------------------------------
std::vector<PlotSeries> BenchPlotSeries(const std::vector<BenchRow>& rows)
{
  bool split = false, refined = false, estimators = false;
  std::string firstEstimator;
  for (const BenchRow& row : rows)
  {
    split = split || row.Volumes != rows.front().Volumes;
    refined = refined || row.Level != rows.front().Level;
    if (row.Method == "spt")
    {
      firstEstimator = firstEstimator.empty() ? row.Estimator : firstEstimator;
      estimators = estimators || row.Estimator != firstEstimator;
    }
  }
  std::vector<PlotSeries> series;
  for (const BenchRow& row : rows)
  {
    if (row.RMSE < 0.0)
    {
      continue; // no error to plot
    }
    std::string name = row.Method;
    if (row.Method == "spt")
    {
      name += " " + row.Depth;
      if (estimators)
      {
        name += " " + row.Estimator;
      }
    }
    if (split)
    {
      name += " (" + std::to_string(row.Volumes) + " volumes)";
    }
    if (refined)
    {
      name += " (" + std::to_string(row.Cells) + " cells)";
    }
    auto found = std::find_if(series.begin(), series.end(),
      [&](const PlotSeries& one) { return one.Name == name; });
    if (found == series.end())
    {
      series.push_back({ name, {}, {} });
      found = series.end() - 1;
    }
    found->Milliseconds.push_back(row.Median);
    found->Errors.push_back(row.RMSE);
  }
  return series;
}
}
