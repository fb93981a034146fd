#include "sptTransferFunction.h"

#include "sptOpticalModel.h"
#include "sptTransferFunctionNodes.h"

#include "vtkColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace spt
{
namespace
{
bool AllFinite(const std::vector<double>& values)
{
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

double ClampOpacity(double a)
{
  return std::min(std::max(a, 0.0), MaximumUnitOpacity);
}
}

//------------------------------------------------------------------------------
bool TransferFunction::Build(
  vtkVolumeProperty* property, std::string& error, std::string& warning)
{
  error.clear();
  warning.clear();
  if (!property)
  {
    error = "no volume property";
    return false;
  }
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  if (!opacity || opacity->GetSize() == 0)
  {
    error = "the volume property's scalar opacity function has no nodes";
    return false;
  }
  // Functions that are not linear between their nodes (colour spaces, midpoints,
  // sharpness, log scales) are sampled as VTK evaluates them
  // (sptTransferFunctionNodes.h); linear ones give their own nodes.
  NodeReading opacityReading, colorReading;
  const std::vector<std::array<double, 2>> opacityNodes =
    ReadPiecewiseNodes(opacity, true, opacityReading);
  double lowest = 1.0, highest = 0.0;
  for (const auto& node : opacityNodes)
  {
    lowest = std::min(lowest, node[1]);
    highest = std::max(highest, node[1]);
  }
  // vtkVolumeProperty makes this function itself when none was set: opacity
  // 1 over [0, 1024], an opaque volume nobody asked for.
  if (opacityNodes.size() == 2 && opacityNodes[0][0] == 0.0 && opacityNodes[0][1] == 1.0 &&
    opacityNodes[1][0] == 1024.0 && opacityNodes[1][1] == 1.0)
  {
    warning += "the volume property has no scalar opacity function of its own; VTK's default "
               "(opacity 1 over [0, 1024]) is used and the volume renders opaque. ";
  }
  if (lowest < 0.0 || highest > 1.0)
  {
    std::ostringstream message;
    message << "scalar opacity values outside [0, 1] (from " << lowest << " to " << highest
            << ") are clamped to [0, 1]. ";
    warning += message.str();
  }

  std::vector<std::array<double, 4>> colorNodes;
  bool colorClamping = true;
  if (property->GetColorChannels(0) == 1)
  {
    vtkPiecewiseFunction* gray = property->GetGrayTransferFunction(0);
    for (const auto& node : ReadPiecewiseNodes(gray, false, colorReading))
    {
      colorNodes.push_back({ node[0], node[1], node[1], node[1] });
    }
    colorClamping = gray ? gray->GetClamping() != 0 : true;
  }
  else
  {
    vtkColorTransferFunction* rgb = property->GetRGBTransferFunction(0);
    colorNodes = ReadColorNodes(rgb, colorReading);
    colorClamping = rgb ? rgb->GetClamping() != 0 : true;
  }
  if (colorNodes.empty())
  {
    colorNodes.push_back({ opacityNodes.front()[0], 1.0, 1.0, 1.0 });
  }
  for (const NodeReading* reading : { &opacityReading, &colorReading })
  {
    if (!reading->WithinTolerance)
    {
      std::ostringstream message;
      message << "a transfer function that is not linear between its nodes was sampled into "
              << reading->Nodes << " nodes and still deviates by " << reading->LargestDeviation
              << " (over its tolerance) from VTK's; it is drawn as sampled. ";
      warning += message.str();
    }
  }
  if (!this->Build(opacityNodes, colorNodes, property->GetScalarOpacityUnitDistance(0),
        opacity->GetClamping() != 0, error))
  {
    return false;
  }
  this->ColorClamping = colorClamping;
  return true;
}

//------------------------------------------------------------------------------
bool TransferFunction::Build(const std::vector<std::array<double, 2>>& opacityNodes,
  const std::vector<std::array<double, 4>>& colorNodes, double unitDistance, bool clamping,
  std::string& error)
{
  if (opacityNodes.empty())
  {
    error = "the opacity transfer function has no nodes";
    return false;
  }
  if (!(unitDistance > 0.0) || !std::isfinite(unitDistance))
  {
    std::ostringstream message;
    message << "the scalar opacity unit distance must be positive and finite (got "
            << unitDistance << ")";
    error = message.str();
    return false;
  }
  auto opacitySorted = opacityNodes;
  std::stable_sort(opacitySorted.begin(), opacitySorted.end(),
    [](const std::array<double, 2>& a, const std::array<double, 2>& b) { return a[0] < b[0]; });
  auto colorSorted = colorNodes;
  std::stable_sort(colorSorted.begin(), colorSorted.end(),
    [](const std::array<double, 4>& a, const std::array<double, 4>& b) { return a[0] < b[0]; });

  this->OpacityScalars.clear();
  this->OpacityValues.clear();
  for (const auto& node : opacitySorted)
  {
    this->OpacityScalars.push_back(node[0]);
    this->OpacityValues.push_back(node[1]);
  }
  this->ColorScalars.clear();
  for (auto& channel : this->ColorValues)
  {
    channel.clear();
  }
  for (const auto& node : colorSorted)
  {
    this->ColorScalars.push_back(node[0]);
    for (int c = 0; c < 3; ++c)
    {
      this->ColorValues[c].push_back(std::min(std::max(node[c + 1], 0.0), 1.0));
    }
  }
  if (!AllFinite(this->OpacityScalars) || !AllFinite(this->OpacityValues) ||
    !AllFinite(this->ColorScalars) || !AllFinite(this->ColorValues[0]) ||
    !AllFinite(this->ColorValues[1]) || !AllFinite(this->ColorValues[2]))
  {
    error = "a transfer-function node is not a finite number";
    return false;
  }
  this->UnitDistance = unitDistance;
  this->OpacityClamping = clamping;
  this->ColorClamping = clamping;
  this->FinishBuild();
  return true;
}

//------------------------------------------------------------------------------
void TransferFunction::FinishBuild()
{
  std::vector<double> kinks = this->OpacityScalars;
  kinks.insert(kinks.end(), this->ColorScalars.begin(), this->ColorScalars.end());
  // Where the linear opacity crosses 0 or the clamp 1 - 1e-6, the clamped
  // opacity has a kink inside the segment.
  for (size_t i = 0; i + 1 < this->OpacityScalars.size(); ++i)
  {
    const double a0 = this->OpacityValues[i], a1 = this->OpacityValues[i + 1];
    for (double limit : { 0.0, MaximumUnitOpacity })
    {
      if ((a0 - limit) * (a1 - limit) < 0.0)
      {
        const double w = (limit - a0) / (a1 - a0);
        kinks.push_back(this->OpacityScalars[i] +
          w * (this->OpacityScalars[i + 1] - this->OpacityScalars[i]));
      }
    }
  }
  std::sort(kinks.begin(), kinks.end());
  kinks.erase(std::unique(kinks.begin(), kinks.end()), kinks.end());
  this->Kinks = kinks;

  this->CumulativeAtKinks.assign(kinks.size(), 0.0);
  for (size_t j = 0; j + 1 < kinks.size(); ++j)
  {
    // Between kinks the clamped opacity is linear: the mean is exact.
    const double length = kinks[j + 1] - kinks[j];
    // Evaluate just inside the interval so that a step at a node (two nodes
    // at one scalar) takes the value of this side.
    const double a0 = this->Opacity(kinks[j] + 1e-12 * length);
    const double a1 = this->Opacity(kinks[j + 1] - 1e-12 * length);
    this->CumulativeAtKinks[j + 1] = this->CumulativeAtKinks[j] +
      length / this->UnitDistance * meanExtinctionOfLinearOpacity(a0, a1);
  }
  this->CumulativeColorAtKinks.assign(kinks.size(), Color{ 0.0, 0.0, 0.0 });
  for (size_t j = 0; j + 1 < kinks.size(); ++j)
  {
    const Color piece = this->ColorIntegralFrom(j, kinks[j + 1]);
    for (int c = 0; c < 3; ++c)
    {
      this->CumulativeColorAtKinks[j + 1][c] = this->CumulativeColorAtKinks[j][c] + piece[c];
    }
  }
}

//------------------------------------------------------------------------------
TransferFunction::Color TransferFunction::ColorIntegralFrom(size_t j, double s) const
{
  // c and a are linear on [k_j, s] (inside one piece): integral of
  // c sigma = length / u * (c0 M0 + (c1 - c0) M1), M0 the mean of -ln(1 - a)
  // and M1 its mean weighted by the fraction along the piece.
  const std::vector<double>& k = this->Kinks;
  const double length = s - k[j];
  const double inside = k[j] + 1e-12 * (k[j + 1] - k[j]);
  const double endInside = s - 1e-12 * (k[j + 1] - k[j]);
  const double a0 = this->Opacity(inside), a1 = this->Opacity(std::max(endInside, inside));
  const Color c0 = this->ColorAt(inside), c1 = this->ColorAt(std::max(endInside, inside));
  const double m0 = meanExtinctionOfLinearOpacity(a0, a1);
  const double m1 = fractionWeightedExtinctionOfLinearOpacity(a0, a1);
  Color integral;
  for (int c = 0; c < 3; ++c)
  {
    integral[c] = length / this->UnitDistance * (c0[c] * m0 + (c1[c] - c0[c]) * m1);
  }
  return integral;
}

//------------------------------------------------------------------------------
double TransferFunction::Interpolate(
  const std::vector<double>& x, const std::vector<double>& y, double s, bool clamp)
{
  if (s < x.front())
  {
    return clamp ? y.front() : 0.0;
  }
  if (s > x.back())
  {
    return clamp ? y.back() : 0.0;
  }
  // The last node at or below s; for repeated scalars (a step) this is the
  // right-hand value, as vtkPiecewiseFunction does.
  const size_t i = std::upper_bound(x.begin(), x.end(), s) - x.begin() - 1;
  if (i + 1 >= x.size())
  {
    return y.back();
  }
  const double w = (s - x[i]) / (x[i + 1] - x[i]);
  return y[i] + w * (y[i + 1] - y[i]);
}

//------------------------------------------------------------------------------
double TransferFunction::Opacity(double s) const
{
  return ClampOpacity(Interpolate(this->OpacityScalars, this->OpacityValues, s,
    this->OpacityClamping));
}

//------------------------------------------------------------------------------
double TransferFunction::Extinction(double s) const
{
  return extinctionFromOpacity(this->Opacity(s), this->UnitDistance);
}

//------------------------------------------------------------------------------
TransferFunction::Color TransferFunction::ColorAt(double s) const
{
  Color color;
  for (int c = 0; c < 3; ++c)
  {
    color[c] = Interpolate(this->ColorScalars, this->ColorValues[c], s, this->ColorClamping);
  }
  return color;
}

//------------------------------------------------------------------------------
double TransferFunction::CumulativeExtinction(double s) const
{
  const std::vector<double>& k = this->Kinks;
  if (s <= k.front())
  {
    return (s - k.front()) * this->Extinction(s); // constant below the first kink
  }
  if (s >= k.back())
  {
    return this->CumulativeAtKinks.back() + (s - k.back()) * this->Extinction(s);
  }
  const size_t j = std::upper_bound(k.begin(), k.end(), s) - k.begin() - 1;
  const double length = s - k[j];
  const double a0 = this->Opacity(k[j] + 1e-12 * (k[j + 1] - k[j]));
  return this->CumulativeAtKinks[j] +
    length / this->UnitDistance * meanExtinctionOfLinearOpacity(a0, this->Opacity(s));
}

//------------------------------------------------------------------------------
TransferFunction::Color TransferFunction::CumulativeColor(double s) const
{
  const std::vector<double>& k = this->Kinks;
  if (s <= k.front() || s >= k.back())
  {
    // Constant outside the breakpoints (as CumulativeExtinction).
    const bool below = s <= k.front();
    const double sigma = this->Extinction(s);
    const Color color = this->ColorAt(s);
    Color g = below ? Color{ 0.0, 0.0, 0.0 } : this->CumulativeColorAtKinks.back();
    for (int c = 0; c < 3; ++c)
    {
      g[c] += (s - (below ? k.front() : k.back())) * sigma * color[c];
    }
    return g;
  }
  const size_t j = std::upper_bound(k.begin(), k.end(), s) - k.begin() - 1;
  Color g = this->CumulativeColorAtKinks[j];
  if (s > k[j])
  {
    const Color piece = this->ColorIntegralFrom(j, s);
    for (int c = 0; c < 3; ++c)
    {
      g[c] += piece[c];
    }
  }
  return g;
}

//------------------------------------------------------------------------------
bool TransferFunction::IsTransparentOn(double s0, double s1) const
{
  const double low = std::min(s0, s1), high = std::max(s0, s1);
  if (this->Opacity(low) > 0.0 || this->Opacity(high) > 0.0)
  {
    return false;
  }
  for (double kink : this->Kinks)
  {
    if (kink > low && kink < high && this->Opacity(kink) > 0.0)
    {
      return false;
    }
  }
  // A step up at a node inside the range has opacity > 0 just after it.
  for (size_t i = 0; i + 1 < this->OpacityScalars.size(); ++i)
  {
    const double s = this->OpacityScalars[i];
    if (s >= low && s < high && std::max(this->OpacityValues[i], this->OpacityValues[i + 1]) > 0.0)
    {
      return false;
    }
  }
  return true;
}
}
