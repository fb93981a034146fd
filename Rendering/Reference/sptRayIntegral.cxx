#include "sptRayIntegral.h"

#include "sptOpticalModel.h"
#include "sptTransferFunction.h"

#include <algorithm>
#include <cmath>

namespace spt
{
namespace
{
/// One volume on one piece of the ray, where opacity and colour are linear in
/// x = t - start of the piece.
struct LinearMedium
{
  double OpacityStart, OpacitySlope; // a(x) = OpacityStart + OpacitySlope * x
  double InverseUnitDistance; // with the segment's gradient-opacity multiplier
  Vector3 ColorStart, ColorSlope;
  const SegmentShading* Shading = nullptr; // unshaded when null
  Vector3 GradientStart{}, GradientSlope{};
  bool ConstantShading = false; // one normal on the piece (cell normals): Factors
  ShadingFactors Factors;

  double OpacityAt(double x) const
  {
    return std::min(std::max(this->OpacityStart + this->OpacitySlope * x, 0.0),
      MaximumUnitOpacity);
  }
  double ExtinctionAt(double x) const
  {
    return -std::log1p(-this->OpacityAt(x)) * this->InverseUnitDistance;
  }
  /// Optical depth over [0, x]: exact, the opacity being linear there.
  double OpticalDepthTo(double x) const
  {
    return x * this->InverseUnitDistance *
      meanExtinctionOfLinearOpacity(this->OpacityStart, this->OpacityAt(x));
  }
  Vector3 ColorAt(double x) const
  {
    Vector3 color = this->ColorStart + x * this->ColorSlope;
    if (this->Shading)
    {
      const Vector3 gradient = this->GradientStart + x * this->GradientSlope;
      const ShadingFactors factors = this->ConstantShading
        ? this->Factors
        : ComputeShadingFactors(
            this->Shading->Coefficients, gradient.data(), this->Shading->Light.data());
      for (double& channel : color)
      {
        channel = ShadeChannel(channel, factors);
      }
    }
    return color;
  }
  /// Whether the colour is constant on the piece.
  bool UniformColor() const
  {
    const bool flatGradient = !this->Shading ||
      (this->GradientSlope[0] == 0.0 && this->GradientSlope[1] == 0.0 &&
        this->GradientSlope[2] == 0.0);
    return flatGradient && this->ColorSlope[0] == 0.0 && this->ColorSlope[1] == 0.0 &&
      this->ColorSlope[2] == 0.0;
  }
};

double OpticalDepthTo(const std::vector<LinearMedium>& media, double x)
{
  double tau = 0.0;
  for (const LinearMedium& medium : media)
  {
    tau += medium.OpticalDepthTo(x);
  }
  return tau;
}

/// The x in [0, length] where the optical depth reaches target (tau is
/// monotone in x), by bisection to the last bit.
double PositionOfOpticalDepth(const std::vector<LinearMedium>& media, double target, double length)
{
  double low = 0.0, high = length;
  for (int iteration = 0; iteration < 80 && high - low > 1e-15 * length; ++iteration)
  {
    const double middle = 0.5 * (low + high);
    (OpticalDepthTo(media, middle) < target ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

/**
 * Emitted colour of one piece, relative to the transmittance at its start:
 * integral over [0, length] of sum_m c_m sigma_m exp(-tau(x)) dx. The piece
 * is cut where tau reaches 1, 2, 3, ... so that exp(-tau) never falls by more
 * than e on a sub-interval (a stiff medium would otherwise hide its whole
 * contribution between the quadrature nodes); beyond tau = cutoff the rest
 * is below the tolerance and left out.
 */
Vector3 EmissionOfPiece(
  const std::vector<LinearMedium>& media, double length, double tauTotal, double tolerance)
{
  auto emission = [&media](double x) {
    Vector3 sum{};
    double tau = 0.0;
    for (const LinearMedium& medium : media)
    {
      sum = sum + medium.ExtinctionAt(x) * medium.ColorAt(x);
      tau += medium.OpticalDepthTo(x);
    }
    return std::exp(-tau) * sum;
  };
  const double cutoff = std::max(1.0, -std::log(tolerance * 1e-2));
  Vector3 total{};
  double start = 0.0;
  double reached = 0.0;
  while (start < length)
  {
    double end = length;
    if (tauTotal - reached > 1.0)
    {
      if (reached >= cutoff)
      {
        break;
      }
      end = PositionOfOpticalDepth(media, reached + 1.0, length);
      reached += 1.0;
    }
    else
    {
      reached = tauTotal;
    }
    // The sub-interval weighs at most exp(-(reached - 1)) - exp(-reached).
    const double weight = std::max(std::exp(-(reached - 1.0)) - std::exp(-reached), 1e-300);
    total = total + IntegrateAdaptively(emission, start, end, std::max(tolerance * weight, 1e-16));
    start = end;
  }
  return total;
}

double Interpolate(const RaySegment& segment, double t)
{
  const double length = segment.TBack - segment.TFront;
  if (!(length > 0.0))
  {
    return segment.SFront;
  }
  return segment.SFront + (t - segment.TFront) / length * (segment.SBack - segment.SFront);
}

/// The segment's gradient at t (linear between its ends).
Vector3 GradientAt(const RaySegment& segment, double t)
{
  const double length = segment.TBack - segment.TFront;
  const double f = length > 0.0 ? (t - segment.TFront) / length : 0.0;
  Vector3 g;
  for (int i = 0; i < 3; ++i)
  {
    g[i] = segment.GradientFront[i] + f * (segment.GradientBack[i] - segment.GradientFront[i]);
  }
  return g;
}
}

//------------------------------------------------------------------------------
RayIntegral IntegrateRay(std::vector<RaySegment>& segments,
  const std::vector<const TransferFunction*>& transferFunctions, double tStart, double tEnd,
  double tolerance)
{
  RayIntegral result;
  // Clip to the ray's extent and drop what cannot add anything.
  std::size_t kept = 0;
  for (const RaySegment& segment : segments)
  {
    RaySegment clipped = segment;
    clipped.TFront = std::max(segment.TFront, tStart);
    clipped.TBack = std::min(segment.TBack, tEnd);
    if (!(clipped.TBack > clipped.TFront))
    {
      continue;
    }
    clipped.SFront = Interpolate(segment, clipped.TFront);
    clipped.SBack = Interpolate(segment, clipped.TBack);
    if (segment.Shading)
    {
      const Vector3 front = GradientAt(segment, clipped.TFront);
      const Vector3 back = GradientAt(segment, clipped.TBack);
      std::copy(front.begin(), front.end(), clipped.GradientFront.begin());
      std::copy(back.begin(), back.end(), clipped.GradientBack.begin());
    }
    if (!(segment.ExtinctionScale > 0.0) ||
      transferFunctions[segment.Volume]->IsTransparentOn(clipped.SFront, clipped.SBack))
    {
      continue;
    }
    segments[kept++] = clipped;
  }
  segments.resize(kept);
  if (segments.empty())
  {
    return result;
  }

  // Every segment end and every breakpoint crossing starts a new piece.
  std::vector<double> events;
  events.reserve(4 * segments.size());
  for (const RaySegment& segment : segments)
  {
    events.push_back(segment.TFront);
    events.push_back(segment.TBack);
    const double low = std::min(segment.SFront, segment.SBack);
    const double high = std::max(segment.SFront, segment.SBack);
    if (high > low)
    {
      for (double kink : transferFunctions[segment.Volume]->Breakpoints())
      {
        if (kink > low && kink < high)
        {
          events.push_back(segment.TFront +
            (kink - segment.SFront) / (segment.SBack - segment.SFront) *
              (segment.TBack - segment.TFront));
        }
      }
    }
  }
  std::sort(events.begin(), events.end());
  events.erase(std::unique(events.begin(), events.end()), events.end());
  std::sort(segments.begin(), segments.end(),
    [](const RaySegment& a, const RaySegment& b) { return a.TFront < b.TFront; });

  std::vector<const RaySegment*> active;
  std::vector<LinearMedium> media;
  std::size_t next = 0;
  double transmittance = 1.0;
  for (std::size_t e = 0; e + 1 < events.size(); ++e)
  {
    const double t0 = events[e], t1 = events[e + 1];
    while (next < segments.size() && segments[next].TFront <= t0)
    {
      active.push_back(&segments[next++]);
    }
    active.erase(std::remove_if(active.begin(), active.end(),
                   [t0](const RaySegment* s) { return s->TBack <= t0; }),
      active.end());
    if (active.empty())
    {
      continue;
    }
    // Opacity and colour are linear on the piece; sample them inside it
    // (at 1/4 and 3/4) so that a step at a node takes this side's value.
    const double length = t1 - t0;
    media.clear();
    for (const RaySegment* segment : active)
    {
      const TransferFunction& tf = *transferFunctions[segment->Volume];
      const double sA = Interpolate(*segment, t0 + 0.25 * length);
      const double sB = Interpolate(*segment, t0 + 0.75 * length);
      const double aA = tf.Opacity(sA), aB = tf.Opacity(sB);
      if (aA <= 0.0 && aB <= 0.0)
      {
        continue;
      }
      const TransferFunction::Color cA = tf.ColorAt(sA), cB = tf.ColorAt(sB);
      LinearMedium medium;
      medium.OpacitySlope = 2.0 * (aB - aA) / length;
      medium.OpacityStart =
        std::min(std::max(aA - 0.25 * length * medium.OpacitySlope, 0.0), MaximumUnitOpacity);
      medium.InverseUnitDistance = segment->ExtinctionScale / tf.GetUnitDistance();
      for (int c = 0; c < 3; ++c)
      {
        medium.ColorSlope[c] = 2.0 * (cB[c] - cA[c]) / length;
        medium.ColorStart[c] = cA[c] - 0.25 * length * medium.ColorSlope[c];
      }
      if (segment->Shading)
      {
        // The gradient is linear along the whole segment.
        medium.Shading = segment->Shading;
        medium.GradientStart = GradientAt(*segment, t0);
        const Vector3 end = GradientAt(*segment, t1);
        for (int i = 0; i < 3; ++i)
        {
          medium.GradientSlope[i] = (end[i] - medium.GradientStart[i]) / length;
        }
        medium.ConstantShading = segment->GradientFront == segment->GradientBack;
        medium.Factors = ComputeShadingFactors(segment->Shading->Coefficients,
          medium.GradientStart.data(), segment->Shading->Light.data());
      }
      media.push_back(medium);
    }
    if (media.empty())
    {
      continue;
    }
    const double tau = OpticalDepthTo(media, length);
    const double weight = opacityFromOpticalDepth(tau);
    if (!(weight > 0.0))
    {
      continue;
    }
    Vector3 emitted;
    const bool uniform = media.size() == 1 && media[0].UniformColor();
    if (uniform)
    {
      emitted = weight * media[0].ColorAt(0.0); // exact: c (1 - exp(-tau))
    }
    else
    {
      emitted = EmissionOfPiece(media, length, tau, std::max(tolerance * weight, 1e-16));
    }
    for (int c = 0; c < 3; ++c)
    {
      result.Color[c] += transmittance * emitted[c];
    }
    transmittance *= std::exp(-tau);
    if (transmittance < 1e-3 * tolerance)
    {
      break; // what lies behind adds less than the tolerance
    }
  }
  result.Transmittance = transmittance;
  return result;
}
}
