/**
 * @file sptTransferFunction.h
 * @brief One volume's transfer function as the model reads it: piecewise-linear
 *        opacity a(s) and colour c(s), and the extinction
 *        sigma(s) = -ln(1 - a(s)) / u (docs/model.md section 2).
 *
 * Built from a vtkVolumeProperty (component 0): the nodes of its scalar-opacity
 * vtkPiecewiseFunction and of its vtkColorTransferFunction (or gray
 * vtkPiecewiseFunction), its ScalarOpacityUnitDistance, and the functions'
 * clamping (outside the nodes: the end values when clamping, else zero
 * opacity / black). A function that VTK does not interpolate linearly in RGB
 * between its nodes (another colour space, midpoint or sharpness, a log
 * scale) is sampled as VTK evaluates it into linear pieces within 1/1024
 * (sptTransferFunctionNodes.h). Both renderers and the exact mapper evaluate
 * the property through this class, so they read VTK's functions the same way.
 *
 * Breakpoints() lists every scalar where a(s) or c(s) has a kink, including
 * where a(s) crosses the clamp 1 - 1e-6: between two breakpoints the opacity
 * and colour are linear in s, which the exact integrals rely on.
 */
#ifndef sptTransferFunction_h
#define sptTransferFunction_h

#include "sptStochasticModelModule.h" // For export macro

#include <array>
#include <string>
#include <vector>

class vtkVolumeProperty;

namespace spt
{
class SPTSTOCHASTICMODEL_EXPORT TransferFunction
{
public:
  using Color = std::array<double, 3>;

  /**
   * Reads component 0 of the property. Returns false, with a message in
   * error, when the property has no opacity function or no node in it, a
   * node is not finite, or the unit distance is not positive. What is
   * drawn differently from VTK's functions (the default opacity, values
   * clamped to [0, 1], a sampling that missed its tolerance) is reported in
   * warning.
   */
  bool Build(vtkVolumeProperty* property, std::string& error, std::string& warning);

  /// Build directly from nodes ([s, a] and [s, r, g, b]), as the scene file gives them.
  bool Build(const std::vector<std::array<double, 2>>& opacityNodes,
    const std::vector<std::array<double, 4>>& colorNodes, double unitDistance, bool clamping,
    std::string& error);

  /// Opacity a(s) per unit distance, clamped to [0, MaximumUnitOpacity].
  double Opacity(double s) const;
  /// Extinction sigma(s) = -ln(1 - a(s)) / u.
  double Extinction(double s) const;
  /// Colour c(s), each channel in [0, 1].
  Color ColorAt(double s) const;
  double GetUnitDistance() const { return this->UnitDistance; }

  /// Sorted, distinct scalars where opacity or colour is not linear.
  const std::vector<double>& Breakpoints() const { return this->Kinks; }

  /// Exact cumulative extinction S(s) = integral of sigma from the first breakpoint.
  double CumulativeExtinction(double s) const;

  /**
   * Exact cumulative colour-weighted extinction G_c(s) = integral of
   * c(s') sigma(s') ds' from the first breakpoint, per channel (the track-
   * length estimator's table, sptTrackLength.h): between breakpoints c and a
   * are linear, and the integral of c times -ln(1 - a) has a closed form.
   * Outside the breakpoints both are constant, as for CumulativeExtinction.
   */
  Color CumulativeColor(double s) const;

  /// Whether a(s) == 0 on all of [s0, s1] (either order): such a range adds nothing.
  bool IsTransparentOn(double s0, double s1) const;

private:
  void FinishBuild();
  /// Integral of c sigma over [Kinks[j], s], s inside piece j.
  Color ColorIntegralFrom(size_t j, double s) const;
  static double Interpolate(const std::vector<double>& x, const std::vector<double>& y,
    double s, bool clamp);

  std::vector<double> OpacityScalars, OpacityValues;
  std::vector<double> ColorScalars;
  std::array<std::vector<double>, 3> ColorValues;
  double UnitDistance = 1.0;
  bool OpacityClamping = true;
  bool ColorClamping = true;
  std::vector<double> Kinks;
  std::vector<double> CumulativeAtKinks; // S at each breakpoint
  std::vector<Color> CumulativeColorAtKinks; // G_c at each breakpoint
};
}

#endif
