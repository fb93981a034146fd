/**
 * @file sptLinearTransferTable.h
 * @brief A transfer function as one linear opacity and colour per interval
 *        between its breakpoints: what the exact ray integral looks up once
 *        per piece, instead of interpolating the nodes at every sample.
 *
 * Between two breakpoints (spt::TransferFunction::Breakpoints) the clamped
 * opacity and the colour are linear in s, so each interval's pair of linear
 * functions, read from two samples inside it, is the function there (up to
 * rounding). Interval i lies between breakpoints i-1 and i; interval 0 is
 * below the first and the last above the last breakpoint, where both are
 * constant. A breakpoint belongs to the interval on its right, as
 * TransferFunction reads a step (two nodes at one scalar).
 */
#ifndef sptLinearTransferTable_h
#define sptLinearTransferTable_h

#include "sptRenderingReferenceModule.h" // For export macro

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace spt
{
class TransferFunction;

class SPTRENDERINGREFERENCE_EXPORT LinearTransferTable
{
public:
  /// a(s) = Opacity + OpacitySlope (s - Middle) (clamp it), likewise c(s).
  struct Interval
  {
    double Middle = 0.0;
    double Opacity = 0.0, OpacitySlope = 0.0;
    std::array<double, 3> Color = { { 0.0, 0.0, 0.0 } }, ColorSlope = { { 0.0, 0.0, 0.0 } };
    double OpacityAtStart = 0.0; ///< TransferFunction::Opacity at the breakpoint below, exactly
    bool Transparent = true;     ///< a == 0 inside the interval
  };

  void Build(const TransferFunction& transfer);

  /// The interval that holds s (a breakpoint: the one on its right).
  std::size_t Locate(double s) const
  {
    return static_cast<std::size_t>(
      std::upper_bound(this->Kinks.begin(), this->Kinks.end(), s) - this->Kinks.begin());
  }
  const Interval& operator[](std::size_t i) const { return this->Intervals[i]; }
  const std::vector<double>& Breakpoints() const { return this->Kinks; }
  double GetInverseUnitDistance() const { return this->InverseUnitDistance; }

  /// TransferFunction::IsTransparentOn, from the table: a(s) == 0 on all of [s0, s1].
  bool IsTransparentOn(double s0, double s1) const;

private:
  /// Whether a(s) > 0 at s, s in interval i.
  bool PositiveAt(double s, std::size_t i) const;

  std::vector<double> Kinks;
  std::vector<Interval> Intervals; // Kinks.size() + 1
  double InverseUnitDistance = 1.0;
  bool AnyTransparent = false;
};
}

#endif
