#include "sptPiecewiseLinearSampling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spt
{
namespace
{
class Sampler
{
public:
  Sampler(const ChannelFunction& f, int channels, const DeviationScale& scale,
    const PiecewiseLinearSampling& options, PiecewiseLinearNodes& out)
    : F(f)
    , Channels(channels)
    , Scale(scale)
    , Options(options)
    , Out(out)
  {
  }

  std::vector<double> Evaluate(double s)
  {
    std::vector<double> values(this->Channels);
    this->F(s, values.data());
    ++this->Out.Evaluations;
    return values;
  }

  double Measured(double value) const { return this->Scale ? this->Scale(value) : value; }

  /// The largest channel deviation between two values, on the measured scale.
  double Deviation(const double* a, const double* b) const
  {
    double largest = 0.0;
    for (int c = 0; c < this->Channels; ++c)
    {
      largest = std::max(largest, std::abs(this->Measured(a[c]) - this->Measured(b[c])));
    }
    return largest;
  }

  void Push(double s, const std::vector<double>& values)
  {
    this->Out.Scalars.push_back(s);
    this->Out.Values.insert(this->Out.Values.end(), values.begin(), values.end());
  }

  /// Nodes on (a, b] for the piece from (a, fa) to (b, fb), bisected until within tolerance.
  void Refine(double a, const std::vector<double>& fa, double b, const std::vector<double>& fb)
  {
    const int points = std::max(this->Options.TestPoints, 1);
    const int middle = (points + 1) / 2; // the test point nearest the middle
    double worst = 0.0;
    std::vector<double> chord(this->Channels), atMiddle;
    for (int k = 1; k <= points; ++k)
    {
      const double w = double(k) / (points + 1);
      const double t = a + w * (b - a);
      const std::vector<double> exact = this->Evaluate(t);
      for (int c = 0; c < this->Channels; ++c)
      {
        chord[c] = fa[c] + w * (fb[c] - fa[c]);
      }
      worst = std::max(worst, this->Deviation(chord.data(), exact.data()));
      if (k == middle)
      {
        atMiddle = exact;
      }
    }
    const double m = a + 0.5 * (b - a);
    const bool splittable = m > a && m < b;
    const bool full = this->Out.Scalars.size() + 2 > this->Options.MaximumNodes;
    if (worst <= this->Options.Acceptance * this->Options.Tolerance || !splittable || full)
    {
      if (full && worst > this->Options.Tolerance)
      {
        this->Out.WithinTolerance = false;
      }
      this->Out.LargestDeviation = std::max(this->Out.LargestDeviation, worst);
      this->Push(b, fb);
      return;
    }
    // The middle test point is the midpoint when TestPoints is odd.
    const std::vector<double> fm = points % 2 == 1 ? atMiddle : this->Evaluate(m);
    this->Refine(a, fa, m, fm);
    this->Refine(m, fm, b, fb);
  }

  /// Nodes on (a, b]; a's node is already out. A jump just after a or just
  /// before b (between adjacent doubles) gets its own node.
  void Interval(double a, std::vector<double> fa, double b)
  {
    const double inf = std::numeric_limits<double>::infinity();
    const double afterA = std::nextafter(a, inf);
    if (afterA < b)
    {
      std::vector<double> next = this->Evaluate(afterA);
      if (this->Deviation(fa.data(), next.data()) > this->Options.Tolerance)
      {
        this->Push(afterA, next);
        a = afterA;
        fa.swap(next);
      }
    }
    const std::vector<double> fb = this->Evaluate(b);
    const double beforeB = std::nextafter(b, -inf);
    if (beforeB > a)
    {
      const std::vector<double> before = this->Evaluate(beforeB);
      if (this->Deviation(before.data(), fb.data()) > this->Options.Tolerance)
      {
        this->Refine(a, fa, beforeB, before);
        this->Push(b, fb);
        return;
      }
    }
    this->Refine(a, fa, b, fb);
  }

private:
  const ChannelFunction& F;
  const int Channels;
  const DeviationScale& Scale;
  const PiecewiseLinearSampling& Options;
  PiecewiseLinearNodes& Out;
};
}

//------------------------------------------------------------------------------
PiecewiseLinearNodes SamplePiecewiseLinear(const ChannelFunction& f, int channels,
  const std::vector<double>& breakpoints, const DeviationScale& scale,
  const PiecewiseLinearSampling& options)
{
  PiecewiseLinearNodes out;
  out.Channels = channels;
  std::vector<double> points = breakpoints;
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.empty() || channels < 1)
  {
    return out;
  }
  Sampler sampler(f, channels, scale, options, out);
  sampler.Push(points.front(), sampler.Evaluate(points.front()));
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
  {
    const std::vector<double> start(out.Values.end() - channels, out.Values.end());
    sampler.Interval(out.Scalars.back(), start, points[i + 1]);
  }
  return out;
}

//------------------------------------------------------------------------------
double LocateJump(const ChannelFunction& f, int channels, double low, double high)
{
  std::vector<double> left(channels), right(channels), value(channels);
  f(low, left.data());
  f(high, right.data());
  auto nearerRight = [&](double s) {
    f(s, value.data());
    double toLeft = 0.0, toRight = 0.0;
    for (int c = 0; c < channels; ++c)
    {
      toLeft += (value[c] - left[c]) * (value[c] - left[c]);
      toRight += (value[c] - right[c]) * (value[c] - right[c]);
    }
    return toRight < toLeft;
  };
  // Invariant: low is on the left, high on the right.
  while (true)
  {
    const double middle = low + 0.5 * (high - low);
    if (!(middle > low && middle < high))
    {
      return high;
    }
    (nearerRight(middle) ? high : low) = middle;
  }
}

//------------------------------------------------------------------------------
void InterpolateNodes(const PiecewiseLinearNodes& nodes, double s, double* values)
{
  const std::vector<double>& x = nodes.Scalars;
  const int n = nodes.Channels;
  if (x.empty())
  {
    std::fill(values, values + n, 0.0);
    return;
  }
  const std::size_t upper = std::upper_bound(x.begin(), x.end(), s) - x.begin();
  if (upper == 0 || upper == x.size())
  {
    const std::size_t i = upper == 0 ? 0 : x.size() - 1;
    std::copy(nodes.Values.begin() + n * i, nodes.Values.begin() + n * (i + 1), values);
    return;
  }
  const std::size_t i = upper - 1;
  const double w = (s - x[i]) / (x[i + 1] - x[i]);
  for (int c = 0; c < n; ++c)
  {
    const double y0 = nodes.Values[n * i + c], y1 = nodes.Values[n * (i + 1) + c];
    values[c] = y0 + w * (y1 - y0);
  }
}
}
