#include "sptTransferFunctionNodes.h"

#include "sptOpticalModel.h"
#include "sptPiecewiseLinearSampling.h"

#include "vtkColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spt
{
namespace
{
/// VTK's own test for a linear interval (vtkPiecewiseFunction::GetTable,
/// vtkColorTransferFunction::GetTable): sharpness below 0.01 interpolates
/// linearly in the position remapped by the midpoint, linear only at 0.5.
bool IsLinearInterval(double midpoint, double sharpness)
{
  return midpoint == 0.5 && sharpness < 0.01;
}

/// Where an interval's shape may kink (its midpoint: the remapping of the
/// position changes slope there) or jump (a sharpness above 0.99: VTK's
/// switch, located to the double). Node i of n describes [x_i, x_{i+1}].
void AddIntervalBreakpoints(const ChannelFunction& f, int channels, double x0, double x1,
  double midpoint, double sharpness, bool logScale, std::vector<double>& breakpoints)
{
  if (!(x1 > x0) || IsLinearInterval(midpoint, sharpness))
  {
    return;
  }
  if (sharpness > 0.99)
  {
    breakpoints.push_back(LocateJump(f, channels, x0, x1));
    return;
  }
  // VTK keeps the midpoint away from the ends.
  const double m = std::min(std::max(midpoint, 0.00001), 0.99999);
  const double kink = logScale && x0 > 0.0
    ? std::pow(10.0, std::log10(x0) + m * (std::log10(x1) - std::log10(x0)))
    : x0 + m * (x1 - x0);
  if (kink > x0 && kink < x1)
  {
    breakpoints.push_back(kink);
  }
}

double ExtinctionScale(double a)
{
  return -std::log1p(-std::min(std::max(a, 0.0), MaximumUnitOpacity));
}

double UnitScale(double c)
{
  return std::min(std::max(c, 0.0), 1.0);
}

/**
 * VTK's CIEDE2000 interpolation builds a helper path on every GetTable call
 * (about 0.1 s each): one call per sampled scalar would take minutes. For
 * that colour space alone the function is read from one GetTable call of
 * Entries entries over the nodes (spaced as VTK spaces them, logarithmically
 * on a log scale), interpolated linearly between entries: that misses a
 * smooth curve by a few 1e-8 and a midpoint's kink by at most its change of
 * slope times a quarter entry. Intervals with a sharpness above 0.99 are
 * steps, which VTK draws without the colour space: those are evaluated
 * directly (cheap there), so that the step is found to the double.
 */
class DenseTable
{
public:
  static constexpr int Entries = 65537;

  DenseTable(vtkColorTransferFunction* function, bool logScale)
  {
    if (function->GetColorSpace() != VTK_CTF_LAB_CIEDE2000 || function->GetSize() < 2)
    {
      return;
    }
    double first[6], last[6];
    function->GetNodeValue(0, first);
    function->GetNodeValue(function->GetSize() - 1, last);
    this->Log = logScale && first[0] > 0.0;
    this->Low = this->Position(first[0]);
    this->High = this->Position(last[0]);
    if (!(this->High > this->Low))
    {
      return;
    }
    for (int i = 0; i + 1 < function->GetSize(); ++i)
    {
      double node[6], next[6];
      function->GetNodeValue(i, node);
      function->GetNodeValue(i + 1, next);
      if (node[5] > 0.99)
      {
        this->Steps.push_back({ node[0], next[0] });
      }
    }
    this->Table.resize(3 * Entries);
    function->GetTable(first[0], last[0], Entries, this->Table.data());
  }

  /// False where the function is to be evaluated directly.
  bool Evaluate(double s, double* rgb) const
  {
    if (this->Table.empty())
    {
      return false;
    }
    for (const auto& step : this->Steps)
    {
      if (s >= step[0] && s <= step[1])
      {
        return false;
      }
    }
    const double x = (this->Position(s) - this->Low) / (this->High - this->Low) * (Entries - 1);
    if (!(x >= 0.0 && x <= Entries - 1))
    {
      return false; // outside the nodes: clamping and range colours, directly
    }
    const int i = std::min(static_cast<int>(x), Entries - 2);
    const double w = x - i;
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = (1.0 - w) * this->Table[3 * i + c] + w * this->Table[3 * (i + 1) + c];
    }
    return true;
  }

private:
  double Position(double s) const { return this->Log ? std::log10(s) : s; }

  std::vector<double> Table;
  std::vector<std::array<double, 2>> Steps;
  double Low = 0.0, High = 0.0;
  bool Log = false;
};

/// Whether every node's scalar and values are finite (VTK's functions take NaN).
template <typename Function>
bool AllNodesFinite(Function* function, int width)
{
  for (int i = 0; i < function->GetSize(); ++i)
  {
    double node[6];
    function->GetNodeValue(i, node);
    for (int k = 0; k < width - 2; ++k)
    {
      if (!std::isfinite(node[k]))
      {
        return false;
      }
    }
  }
  return true;
}

void Record(const PiecewiseLinearNodes& nodes, NodeReading& reading)
{
  reading.Sampled = true;
  reading.LargestDeviation = nodes.LargestDeviation;
  reading.WithinTolerance = nodes.WithinTolerance;
  reading.Nodes = nodes.Scalars.size();
}
}

//------------------------------------------------------------------------------
bool IsLinearBetweenNodes(vtkPiecewiseFunction* function)
{
  if (!function || function->GetUseLogScale())
  {
    return function == nullptr;
  }
  // The last node's midpoint and sharpness describe no interval.
  for (int i = 0; i + 1 < function->GetSize(); ++i)
  {
    double node[4];
    function->GetNodeValue(i, node);
    if (!IsLinearInterval(node[2], node[3]))
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool IsLinearBetweenNodes(vtkColorTransferFunction* function)
{
  if (!function || function->GetColorSpace() != VTK_CTF_RGB ||
    function->GetScale() != VTK_CTF_LINEAR)
  {
    return function == nullptr;
  }
  for (int i = 0; i + 1 < function->GetSize(); ++i)
  {
    double node[6];
    function->GetNodeValue(i, node);
    if (!IsLinearInterval(node[4], node[5]))
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
std::vector<std::array<double, 2>> ReadPiecewiseNodes(
  vtkPiecewiseFunction* function, bool asOpacity, NodeReading& reading, double tolerance)
{
  reading = NodeReading();
  std::vector<std::array<double, 2>> nodes;
  if (!function || function->GetSize() == 0)
  {
    return nodes;
  }
  // Non-finite nodes are kept as they are, for TransferFunction::Build to refuse.
  if (IsLinearBetweenNodes(function) || !AllNodesFinite(function, 4))
  {
    for (int i = 0; i < function->GetSize(); ++i)
    {
      double node[4];
      function->GetNodeValue(i, node);
      nodes.push_back({ node[0], node[1] });
    }
    reading.Nodes = nodes.size();
    return nodes;
  }
  const ChannelFunction f = [function](double s, double* value) {
    *value = function->GetValue(s);
  };
  std::vector<double> breakpoints;
  for (int i = 0; i < function->GetSize(); ++i)
  {
    double node[4], next[4];
    function->GetNodeValue(i, node);
    breakpoints.push_back(node[0]);
    if (i + 1 < function->GetSize())
    {
      function->GetNodeValue(i + 1, next);
      AddIntervalBreakpoints(
        f, 1, node[0], next[0], node[2], node[3], function->GetUseLogScale(), breakpoints);
    }
  }
  PiecewiseLinearSampling options;
  options.Tolerance = tolerance;
  const PiecewiseLinearNodes sampled =
    SamplePiecewiseLinear(f, 1, breakpoints, asOpacity ? ExtinctionScale : UnitScale, options);
  for (std::size_t i = 0; i < sampled.Scalars.size(); ++i)
  {
    nodes.push_back({ sampled.Scalars[i], sampled.Values[i] });
  }
  Record(sampled, reading);
  return nodes;
}

//------------------------------------------------------------------------------
std::vector<std::array<double, 4>> ReadColorNodes(
  vtkColorTransferFunction* function, NodeReading& reading, double tolerance)
{
  reading = NodeReading();
  std::vector<std::array<double, 4>> nodes;
  if (!function || function->GetSize() == 0)
  {
    return nodes;
  }
  if (IsLinearBetweenNodes(function) || !AllNodesFinite(function, 6))
  {
    for (int i = 0; i < function->GetSize(); ++i)
    {
      double node[6];
      function->GetNodeValue(i, node);
      nodes.push_back({ node[0], node[1], node[2], node[3] });
    }
    reading.Nodes = nodes.size();
  }
  else
  {
    // GetTable, not the virtual GetColor: it is what VTK's volume mappers
    // sample (vtkDiscretizableColorTransferFunction's GetColor would give its
    // discrete lookup table, which they do not apply; GetColor of a plain
    // colour function is this call).
    const bool logScale = function->GetScale() == VTK_CTF_LOG10;
    const DenseTable dense(function, logScale);
    const ChannelFunction f = [function, &dense](double s, double* rgb) {
      if (!dense.Evaluate(s, rgb))
      {
        function->GetTable(s, s, 1, rgb);
      }
    };
    std::vector<double> breakpoints;
    for (int i = 0; i < function->GetSize(); ++i)
    {
      double node[6], next[6];
      function->GetNodeValue(i, node);
      breakpoints.push_back(node[0]);
      if (i + 1 < function->GetSize())
      {
        function->GetNodeValue(i + 1, next);
        AddIntervalBreakpoints(f, 3, node[0], next[0], node[4], node[5], logScale, breakpoints);
      }
    }
    PiecewiseLinearSampling options;
    options.Tolerance = tolerance;
    if (function->GetColorSpace() == VTK_CTF_LAB_CIEDE2000)
    {
      // VTK rounds this colour space's colours to 8 bits (its path is a
      // lookup table of unsigned chars): a staircase of 1/255 steps, which
      // no line follows closer than half a step. Following each step would
      // take thousands of nodes; the bound there is one step.
      options.Tolerance = std::max(tolerance, 1.0 / 255.0);
    }
    const PiecewiseLinearNodes sampled =
      SamplePiecewiseLinear(f, 3, breakpoints, UnitScale, options);
    for (std::size_t i = 0; i < sampled.Scalars.size(); ++i)
    {
      const double* rgb = &sampled.Values[3 * i];
      nodes.push_back({ sampled.Scalars[i], rgb[0], rgb[1], rgb[2] });
    }
    Record(sampled, reading);
  }
  if (function->GetClamping())
  {
    const double inf = std::numeric_limits<double>::infinity();
    if (function->GetUseBelowRangeColor())
    {
      const double* below = function->GetBelowRangeColor();
      nodes.insert(nodes.begin(),
        { std::nextafter(nodes.front()[0], -inf), below[0], below[1], below[2] });
    }
    if (function->GetUseAboveRangeColor())
    {
      const double* above = function->GetAboveRangeColor();
      nodes.push_back({ std::nextafter(nodes.back()[0], inf), above[0], above[1], above[2] });
    }
  }
  return nodes;
}
}
