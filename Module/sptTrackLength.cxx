#include "sptTrackLength.h"

#include "sptTransferFunction.h"
#include "sptTransferFunctionTable.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace spt
{
namespace
{
/// Position of s in entries, clamped (sptTransferFunctionTable.cxx's Locate).
void Locate(const TransferFunctionTable& table, double s, int& index, double& fraction)
{
  const double x =
    std::min(std::max((s - table.ScalarMin) / (table.ScalarMax - table.ScalarMin), 0.0), 1.0) *
    (table.Size - 1);
  index = std::min(static_cast<int>(std::floor(x)), table.Size - 2);
  fraction = x - index;
}

double Extinction(const TransferFunctionTable& table, int i, int part)
{
  return table.Extinction[4 * i + part];
}

/// Row (0 high, 1 rest, 2 step) of G_c at entry i.
double ColorCumulative(const TransferFunctionTable& table, int row, int i, int channel)
{
  return table.ColorCumulative[4 * (row * table.Size + i) + channel];
}
}

//------------------------------------------------------------------------------
void BuildColorCumulativeTable(const TransferFunction& tf, TransferFunctionTable& table)
{
  const int size = table.Size;
  const TransferFunction::Color origin = tf.CumulativeColor(table.ScalarMin);
  std::vector<TransferFunction::Color> cumulative(size);
  for (int i = 0; i < size; ++i)
  {
    cumulative[i] = tf.CumulativeColor(table.ScalarAt(i));
    for (int c = 0; c < 3; ++c)
    {
      cumulative[i][c] -= origin[c];
    }
  }
  table.ColorCumulative.assign(3 * 4 * size, 0.0f);
  for (int c = 0; c < 3; ++c)
  {
    float previous = 0.0f;
    for (int i = 0; i < size; ++i)
    {
      // High float (never decreasing: G_c is monotone, c and sigma >= 0),
      // the rest below it, the step to the next entry: as S.
      const float high = std::max(static_cast<float>(cumulative[i][c]), previous);
      previous = high;
      table.ColorCumulative[4 * i + c] = high;
      table.ColorCumulative[4 * (size + i) + c] = static_cast<float>(cumulative[i][c] - double(high));
      table.ColorCumulative[4 * (2 * size + i) + c] =
        i + 1 < size ? static_cast<float>(cumulative[i + 1][c] - cumulative[i][c]) : 0.0f;
    }
  }
}

//------------------------------------------------------------------------------
double TableColorCumulativeDifference(
  const TransferFunctionTable& table, double a, double b, int channel)
{
  int i, j;
  double fa, fb;
  Locate(table, a, i, fa);
  Locate(table, b, j, fb);
  return ((ColorCumulative(table, 0, j, channel) - ColorCumulative(table, 0, i, channel)) +
           (ColorCumulative(table, 1, j, channel) - ColorCumulative(table, 1, i, channel))) +
    (fb * ColorCumulative(table, 2, j, channel) - fa * ColorCumulative(table, 2, i, channel));
}

//------------------------------------------------------------------------------
void TableSegmentTrack(const TransferFunctionTable& table, double length, double sFront,
  double sBack, double track[4])
{
  const double ds = sBack - sFront;
  const double middle = 0.5 * (sFront + sBack);
  // TableSegmentOpticalDepth's pair of scalars.
  double a, b;
  const bool limit = TableSegmentScalars(table, sFront, sBack, a, b);
  double cumulativeFront;
  track[3] = TableSegmentOpticalDepth(table, length, sFront, sBack, cumulativeFront);
  for (int c = 0; c < 3; ++c)
  {
    const double difference = TableColorCumulativeDifference(table, a, b, c);
    if (!limit)
    {
      track[c] = length * std::max(difference / ds, 0.0);
    }
    else if (b > a)
    {
      track[c] = length * (difference / (b - a));
    }
    else
    {
      // A middle more than half a switch width outside the table: the end
      // entry's sigma (as TableSegmentOpticalDepth) times its colour.
      const int end = middle < table.ScalarMin ? 0 : table.Size - 1;
      track[c] = length * Extinction(table, end, 1) * table.Color[4 * end + c];
    }
  }
}
}
