#include "sptTransferFunctionTable.h"

#include "sptOpticalModel.h"
#include "sptTransferFunction.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spt
{
TransferFunctionTable BuildTransferFunctionTable(
  const TransferFunction& tf, double low, double high, int size)
{
  TransferFunctionTable table;
  table.Size = std::max(size, 2);
  if (!(high > low))
  {
    const double pad = std::max(1e-6 * std::abs(low), 1e-12);
    low -= pad;
    high += pad;
  }
  table.ScalarMin = low;
  table.ScalarMax = high;
  table.Extinction.assign(4 * table.Size, 0.0f);
  table.Color.assign(4 * table.Size, 1.0f);
  const double origin = tf.CumulativeExtinction(low);
  std::vector<double> cumulative(table.Size);
  for (int i = 0; i < table.Size; ++i)
  {
    cumulative[i] = tf.CumulativeExtinction(table.ScalarAt(i)) - origin;
  }
  for (int i = 0; i < table.Size; ++i)
  {
    const double s = table.ScalarAt(i);
    // S in two floats (high part, and the rest) and the step to the next
    // entry: where sigma is small next to S (a faint range after an opaque
    // one), S's float steps are a few ulps or none, and differences of S
    // must be formed from these (TableCumulativeDifference).
    const float high = static_cast<float>(cumulative[i]);
    table.Extinction[4 * i + 0] = high;
    table.Extinction[4 * i + 2] = static_cast<float>(cumulative[i] - double(high));
    table.Extinction[4 * i + 3] =
      i + 1 < table.Size ? static_cast<float>(cumulative[i + 1] - cumulative[i]) : 0.0f;
    table.Extinction[4 * i + 1] = static_cast<float>(tf.Extinction(s));
    const TransferFunction::Color color = tf.ColorAt(s);
    for (int c = 0; c < 3; ++c)
    {
      table.Color[4 * i + c] = static_cast<float>(color[c]);
    }
  }
  // Rounding to float must not make S decrease: the shader's inverse relies on it.
  for (int i = 1; i < table.Size; ++i)
  {
    table.Extinction[4 * i] = std::max(table.Extinction[4 * i], table.Extinction[4 * (i - 1)]);
  }
  BuildInverseGuide(table);
  return table;
}

//------------------------------------------------------------------------------
int TableGuideCell(const TransferFunctionTable& table, float target)
{
  // In float, as the shader: the guide below is built for exactly this.
  const float cell = std::floor(target * table.GuideScale);
  // NaN (an infinite target times the zero scale of an all-transparent
  // table) goes to cell 0, as any target below the table does; casting it
  // to int would be undefined (UBSan found it).
  if (!(cell >= 0.0f))
  {
    return 0;
  }
  return static_cast<int>(std::min(cell, static_cast<float>(table.Size - 1)));
}

//------------------------------------------------------------------------------
void BuildInverseGuide(TransferFunctionTable& table)
{
  // Per cell j, every float target T whose computed cell is j lies in
  // [lowest(j), highest(j)], the smallest and largest such floats (the
  // computed cell is monotone in T). The search for T ends at the first
  // entry with S >= T (upwards) or S > T (downwards), both monotone in T,
  // so it ends in [first S >= lowest(j), first S > highest(j)]: the guide's
  // range, exact whatever float rounds (no margin needed).
  const int size = table.Size;
  std::vector<float> cumulative(size);
  for (int i = 0; i < size; ++i)
  {
    cumulative[i] = table.Extinction[4 * i];
  }
  const double top = cumulative[size - 1];
  const float scale = static_cast<float>(size / top);
  table.GuideScale = top > 0.0 && std::isfinite(scale) ? scale : 0.0f;
  table.Guide.assign(2 * size, 0.0f);
  // lowest[j]: the smallest float target whose cell is >= j (j >= 1).
  std::vector<float> lowest(size + 1, std::numeric_limits<float>::infinity());
  if (table.GuideScale > 0.0f)
  {
    for (int j = 1; j < size; ++j)
    {
      float t = static_cast<float>(j / double(table.GuideScale));
      while (TableGuideCell(table, t) >= j)
      {
        t = std::nextafter(t, -std::numeric_limits<float>::infinity());
      }
      while (TableGuideCell(table, t) < j)
      {
        t = std::nextafter(t, std::numeric_limits<float>::infinity());
      }
      lowest[j] = t;
    }
  }
  for (int j = 0; j < size; ++j)
  {
    // Cell 0 holds every target below lowest[1], the last every one above.
    const int first = j == 0
      ? 0
      : static_cast<int>(std::lower_bound(cumulative.begin(), cumulative.end(), lowest[j]) -
          cumulative.begin());
    int last = size; // past every entry: "none"
    if (j + 1 < size && table.GuideScale > 0.0f)
    {
      const float highest = std::nextafter(lowest[j + 1], -std::numeric_limits<float>::infinity());
      last = static_cast<int>(
        std::upper_bound(cumulative.begin(), cumulative.end(), highest) - cumulative.begin());
    }
    table.Guide[2 * j] = static_cast<float>(first);
    table.Guide[2 * j + 1] = static_cast<float>(last);
  }
}
}

namespace spt
{
namespace
{
/// Position of s in entries, clamped: entry index and fraction towards the next.
void Locate(const TransferFunctionTable& table, double s, int& index, double& fraction)
{
  const double x = std::min(std::max((s - table.ScalarMin) / (table.ScalarMax - table.ScalarMin), 0.0), 1.0) *
    (table.Size - 1);
  index = std::min(static_cast<int>(std::floor(x)), table.Size - 2);
  fraction = x - index;
}

double Entry(const TransferFunctionTable& table, int i, int channel)
{
  return table.Extinction[4 * i + channel];
}
}

//------------------------------------------------------------------------------
double TableCumulative(const TransferFunctionTable& table, double s)
{
  int i;
  double f;
  Locate(table, s, i, f);
  return Entry(table, i, 0) + Entry(table, i, 2) + f * Entry(table, i, 3);
}

//------------------------------------------------------------------------------
double TableCumulativeDifference(const TransferFunctionTable& table, double a, double b)
{
  int i, j;
  double fa, fb;
  Locate(table, a, i, fa);
  Locate(table, b, j, fb);
  return ((Entry(table, j, 0) - Entry(table, i, 0)) + (Entry(table, j, 2) - Entry(table, i, 2))) +
    (fb * Entry(table, j, 3) - fa * Entry(table, i, 3));
}

//------------------------------------------------------------------------------
double TableExtinction(const TransferFunctionTable& table, double s)
{
  int i;
  double f;
  Locate(table, s, i, f);
  return Entry(table, i, 1) + f * (Entry(table, i + 1, 1) - Entry(table, i, 1));
}

//------------------------------------------------------------------------------
double TableInverseCumulative(const TransferFunctionTable& table, double target, bool increasing)
{
  const int last = table.Size - 1;
  double entryScalar;
  if (increasing)
  {
    // Smallest entry i with S[i] >= target, then back along [i-1, i].
    int low = 0, high = last;
    while (low < high)
    {
      const int middle = (low + high) / 2;
      if (Entry(table, middle, 0) >= target)
      {
        high = middle;
      }
      else
      {
        low = middle + 1;
      }
    }
    if (low == 0)
    {
      return table.ScalarMin;
    }
    const double s0 = Entry(table, low - 1, 0), s1 = Entry(table, low, 0);
    const double f = s1 > s0 ? (target - s0) / (s1 - s0) : 1.0;
    entryScalar = (low - 1) + std::min(std::max(f, 0.0), 1.0);
  }
  else
  {
    // Largest entry i with S[i] <= target, then on along [i, i+1].
    int low = 0, high = last;
    while (low < high)
    {
      const int middle = (low + high + 1) / 2;
      if (Entry(table, middle, 0) <= target)
      {
        low = middle;
      }
      else
      {
        high = middle - 1;
      }
    }
    if (low == last)
    {
      return table.ScalarMax;
    }
    const double s0 = Entry(table, low, 0), s1 = Entry(table, low + 1, 0);
    const double f = s1 > s0 ? (target - s0) / (s1 - s0) : 0.0;
    entryScalar = low + std::min(std::max(f, 0.0), 1.0);
  }
  return table.ScalarMin + (table.ScalarMax - table.ScalarMin) * entryScalar / last;
}

//------------------------------------------------------------------------------
double TableGuidedInverseCumulative(
  const TransferFunctionTable& table, float target, bool increasing)
{
  const int last = table.Size - 1;
  const int cell = TableGuideCell(table, target);
  int low = static_cast<int>(table.Guide[2 * cell]);
  int high = static_cast<int>(table.Guide[2 * cell + 1]);
  // The first entry in [low, high] (high: none) with S >= target upwards, S > target downwards.
  while (low < high)
  {
    const int middle = (low + high) / 2;
    const float entry = table.Extinction[4 * middle];
    if (increasing ? entry >= target : entry > target)
    {
      high = middle;
    }
    else
    {
      low = middle + 1;
    }
  }
  // TableInverseCumulative's entry: the smallest with S >= target (the last
  // if none) upwards; the largest with S <= target (the first if none)
  // downwards, then the interval [first, first + 1] to interpolate in.
  const int first = increasing ? std::min(low, last) - 1 : std::max(low - 1, 0);
  if (increasing ? first < 0 : first == last)
  {
    return increasing ? table.ScalarMin : table.ScalarMax;
  }
  const double s0 = Entry(table, first, 0), s1 = Entry(table, first + 1, 0);
  const double f = s1 > s0 ? (target - s0) / (s1 - s0) : (increasing ? 1.0 : 0.0);
  const double entryScalar = first + std::min(std::max(f, 0.0), 1.0);
  return table.ScalarMin + (table.ScalarMax - table.ScalarMin) * entryScalar / last;
}

//------------------------------------------------------------------------------
double LimitSwitchWidth(const TransferFunctionTable& table)
{
  // One entry. The shader forms S(s_b) - S(s_f) in float: its rounding is
  // about 6e-8 * S_max, so the quotient's relative error is
  // 6e-8 * S_max / (sigma * ds). At one entry, ds = span / (Size - 1), that is
  // 2.5e-4 * sigma_mean / sigma for 4096 entries; at the former 1e-3 of an
  // entry it reached 25 % (the stability suite's near-constant sweep saw the
  // jump). Below it, the limit takes the table's S over one entry around the
  // middle scalar (TableLimitExtinction), which is the quotient itself at
  // |ds| = one entry: no jump at the switch, even for a transfer-function
  // feature narrower than an entry.
  return (table.ScalarMax - table.ScalarMin) / (table.Size - 1);
}

//------------------------------------------------------------------------------
double TableLimitExtinction(const TransferFunctionTable& table, double s)
{
  const double half = 0.5 * LimitSwitchWidth(table);
  const double low = std::max(s - half, table.ScalarMin);
  const double high = std::min(s + half, table.ScalarMax);
  if (!(high > low))
  {
    return TableExtinction(table, s);
  }
  return TableCumulativeDifference(table, low, high) / (high - low);
}

//------------------------------------------------------------------------------
bool TableSegmentScalars(
  const TransferFunctionTable& table, double sFront, double sBack, double& a, double& b)
{
  const double switchWidth = LimitSwitchWidth(table);
  const bool limit = std::abs(sBack - sFront) <= switchWidth;
  const double middle = 0.5 * (sFront + sBack);
  a = limit ? std::max(middle - 0.5 * switchWidth, table.ScalarMin) : sFront;
  b = limit ? std::min(middle + 0.5 * switchWidth, table.ScalarMax) : sBack;
  return limit;
}

//------------------------------------------------------------------------------
double TableSegmentOpticalDepth(const TransferFunctionTable& table, double length, double sFront,
  double sBack, double& cumulativeFront)
{
  const double ds = sBack - sFront;
  const double middle = 0.5 * (sFront + sBack);
  double a, b;
  const bool limit = TableSegmentScalars(table, sFront, sBack, a, b);
  int i, j;
  double fa, fb;
  Locate(table, a, i, fa);
  Locate(table, b, j, fb);
  const double difference = ((Entry(table, j, 0) - Entry(table, i, 0)) +
                              (Entry(table, j, 2) - Entry(table, i, 2))) +
    (fb * Entry(table, j, 3) - fa * Entry(table, i, 3));
  cumulativeFront = Entry(table, i, 0) + Entry(table, i, 2) + fa * Entry(table, i, 3);
  if (!limit)
  {
    return length * std::max(difference / ds, 0.0);
  }
  if (!(b > a))
  {
    // Only for a middle more than half a switch width outside the table:
    // TableExtinction there is the end entry's sigma.
    return length * Entry(table, middle < table.ScalarMin ? 0 : table.Size - 1, 1);
  }
  return length * (difference / (b - a));
}

//------------------------------------------------------------------------------
bool SampleParticleFraction(const TransferFunctionTable& table, double length, double sFront,
  double sBack, double u, double& w)
{
  const double switchWidth = LimitSwitchWidth(table);
  // The difference of S from its parts, as the shader forms it.
  double cumulativeFront;
  const double tauSegment =
    TableSegmentOpticalDepth(table, length, sFront, sBack, cumulativeFront);
  const double tauStar = exponentialSample(u);
  if (!(tauStar < tauSegment))
  {
    return false;
  }
  const double ds = sBack - sFront;
  if (std::abs(ds) <= switchWidth)
  {
    w = tauStar / tauSegment;
  }
  else
  {
    const double target = cumulativeFront + tauStar * ds / length;
    const double sStar = TableGuidedInverseCumulative(table, static_cast<float>(target), ds > 0.0);
    w = (sStar - sFront) / ds;
  }
  w = std::min(std::max(w, 0.0), 1.0);
  return true;
}
}
