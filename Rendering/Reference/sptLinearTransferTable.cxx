#include "sptLinearTransferTable.h"

#include "sptTransferFunction.h"

#include <cmath>

namespace spt
{
//------------------------------------------------------------------------------
void LinearTransferTable::Build(const TransferFunction& transfer)
{
  this->Kinks = transfer.Breakpoints();
  this->InverseUnitDistance = 1.0 / transfer.GetUnitDistance();
  const std::vector<double>& kinks = this->Kinks;
  const std::size_t count = kinks.size();
  this->Intervals.assign(count + 1, Interval());
  this->AnyTransparent = false;
  for (std::size_t i = 0; i <= count; ++i)
  {
    Interval& interval = this->Intervals[i];
    // Two samples inside the interval (a step at either end takes this
    // side's value); outside the breakpoints both are constant.
    double s1, s2;
    if (count == 0)
    {
      s1 = s2 = 0.0;
    }
    else if (i == 0 || i == count)
    {
      const double edge = i == 0 ? kinks.front() : kinks.back();
      const double away = std::max(1.0, std::abs(edge));
      s1 = s2 = i == 0 ? edge - away : edge + away;
    }
    else
    {
      const double width = kinks[i] - kinks[i - 1];
      s1 = kinks[i - 1] + 0.25 * width;
      s2 = kinks[i - 1] + 0.75 * width;
    }
    const double a1 = transfer.Opacity(s1), a2 = transfer.Opacity(s2);
    const TransferFunction::Color c1 = transfer.ColorAt(s1), c2 = transfer.ColorAt(s2);
    interval.Middle = 0.5 * (s1 + s2);
    interval.Opacity = 0.5 * (a1 + a2);
    interval.OpacitySlope = s2 > s1 ? (a2 - a1) / (s2 - s1) : 0.0;
    for (int c = 0; c < 3; ++c)
    {
      interval.Color[c] = 0.5 * (c1[c] + c2[c]);
      interval.ColorSlope[c] = s2 > s1 ? (c2[c] - c1[c]) / (s2 - s1) : 0.0;
    }
    interval.Transparent = a1 <= 0.0 && a2 <= 0.0; // linear and >= 0: zero throughout
    interval.OpacityAtStart = i > 0 ? transfer.Opacity(kinks[i - 1]) : a1;
    this->AnyTransparent = this->AnyTransparent || interval.Transparent;
  }
}

//------------------------------------------------------------------------------
bool LinearTransferTable::PositiveAt(double s, std::size_t i) const
{
  // Inside an interval a linear a >= 0 vanishes at a point only if it
  // vanishes on the whole interval; at its breakpoint, the function's own value.
  if (i > 0 && s == this->Kinks[i - 1])
  {
    return this->Intervals[i].OpacityAtStart > 0.0;
  }
  return !this->Intervals[i].Transparent;
}

//------------------------------------------------------------------------------
bool LinearTransferTable::IsTransparentOn(double s0, double s1) const
{
  if (!this->AnyTransparent)
  {
    return false;
  }
  const double low = std::min(s0, s1), high = std::max(s0, s1);
  const std::size_t first = this->Locate(low), last = this->Locate(high);
  if (this->PositiveAt(low, first) || this->PositiveAt(high, last))
  {
    return false;
  }
  // The intervals whose inside meets (low, high): from low's up to the one
  // below high (high's own when high is no breakpoint).
  const std::size_t below =
    last > 0 && high == this->Kinks[last - 1] ? last - 1 : last;
  for (std::size_t i = first; low < high && i <= below; ++i)
  {
    if (!this->Intervals[i].Transparent)
    {
      return false;
    }
  }
  return true;
}
}
