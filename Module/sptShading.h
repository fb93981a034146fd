/**
 * @file sptShading.h
 * @brief Shading and gradient opacity (docs/model.md section 8): the lit
 *        colour of a point under the headlight, the scalar's gradients
 *        (per cell, and per vertex for point normals), and the gradient-
 *        opacity multiplier of a cell's extinction.
 *
 * One white directional headlight l = unit(camera position - focal point),
 * the viewer in the same direction. With the normal n = g / |g| (two-sided,
 * d = |n . l|) the shaded colour, per channel, is
 *
 *   min(1, c (ambient + diffuse d) + specular d^specular_power)
 *
 * and c (ambient + diffuse) where |g| = 0. For a fixed d it is the affine map
 * Scale c + Offset, clamped at 1 (ShadingFactors): with cell normals d is
 * constant in a cell, so every estimator's exact tables still apply (the
 * track-length integral of c sigma becomes Scale X_c + Offset X_1). Opacity is
 * not shaded. The gradient-opacity function m(|g|) multiplies each cell's
 * extinction, with g the cell's own gradient.
 *
 * The GLSL (glsl/sptShadingFS.glsl) mirrors ComputeShadingFactors and
 * GradientOpacityFunction::Evaluate.
 */
#ifndef sptShading_h
#define sptShading_h

#include "sptStochasticModelModule.h" // For export macro
#include "vtkType.h"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

class vtkPiecewiseFunction;
class vtkVolumeProperty;

namespace spt
{
struct TetrahedralMesh;

/// vtkVolumeProperty's lighting coefficients (component 0); VTK's defaults.
struct ShadingCoefficients
{
  double Ambient = 0.1;
  double Diffuse = 0.7;
  double Specular = 0.2;
  double SpecularPower = 10.0;
};

/// The shaded colour at one normal is min(1, Scale c + Offset) per channel.
struct ShadingFactors
{
  double Scale = 1.0;
  double Offset = 0.0;
};

/**
 * The factors at a point whose scalar gradient is gradient, under the unit
 * headlight direction light. A zero (or non-finite) gradient gives
 * (ambient + diffuse, 0): no normal, the surface faces the light.
 */
SPTSTOCHASTICMODEL_EXPORT ShadingFactors ComputeShadingFactors(
  const ShadingCoefficients& coefficients, const double gradient[3], const double light[3]);

/**
 * Point normals: the factors at the point of a cell with barycentric
 * coordinates weights, where the gradient is the linear interpolation of the
 * cell's vertex gradients (vertexGradients[k] at vertex k). The stochastic
 * mapper's setPointShading (glsl/sptShadingFS.glsl) computes the same.
 */
SPTSTOCHASTICMODEL_EXPORT ShadingFactors ComputePointShadingFactors(
  const ShadingCoefficients& coefficients, const double vertexGradients[4][3],
  const double weights[4], const double light[3]);

/// One channel shaded: min(1, Scale c + Offset).
inline double ShadeChannel(double color, const ShadingFactors& factors)
{
  return std::min(1.0, factors.Scale * color + factors.Offset);
}

/// Whether Scale c + Offset can exceed 1 for some c in [0, 1] (the clamp
/// binds, and the shaded colour is no longer affine in c).
inline bool ShadingMayClamp(const ShadingFactors& factors)
{
  return factors.Scale + factors.Offset > 1.0;
}

/**
 * The gradient of the linear function with values at the four vertices p
 * (the same formula as the reference's cell preparation). False, with a zero
 * gradient, for a tetrahedron without volume.
 */
SPTSTOCHASTICMODEL_EXPORT bool LinearGradient(
  const double p[4][3], const double values[4], double gradient[3]);

/// |det(e1, e2, e3)| / 6: the tetrahedron's volume.
SPTSTOCHASTICMODEL_EXPORT double TetrahedronVolume(const double p[4][3]);

/**
 * Per point of mesh (3 values each, model coordinates): the volume-weighted
 * mean of the gradients of the tetrahedra that use it (point scalars; zero
 * for cell scalars, whose gradient is zero in every cell, and for points in
 * no cell with volume). Computed once per data change; a matrix M maps model
 * to world gradients as M^-T g, which commutes with the mean (every volume is
 * scaled by the same |det M|).
 */
SPTSTOCHASTICMODEL_EXPORT void ComputeVertexGradients(
  const TetrahedralMesh& mesh, std::vector<double>& gradients);

/**
 * m(|g|): piecewise linear through its nodes, clamped at the ends (as the
 * scene format and vtkPiecewiseFunction with clamping define it). An empty
 * function is 1 everywhere.
 */
class SPTSTOCHASTICMODEL_EXPORT GradientOpacityFunction
{
public:
  /// From [|g|, m] nodes; false with error when a node is not finite, m < 0,
  /// or |g| decreases along the list.
  bool Build(const std::vector<std::array<double, 2>>& nodes, std::string& error);
  /// From a vtkPiecewiseFunction (its nodes; midpoint/sharpness read as linear).
  bool Build(vtkPiecewiseFunction* function, std::string& error);

  double Evaluate(double magnitude) const;
  bool IsEmpty() const { return this->Nodes.empty(); }
  const std::vector<std::array<double, 2>>& GetNodes() const { return this->Nodes; }

private:
  std::vector<std::array<double, 2>> Nodes;
};

/// Everything of a vtkVolumeProperty's shading and gradient opacity the
/// model uses, read once (ReadShading).
struct VolumeShading
{
  bool Shade = false;
  ShadingCoefficients Coefficients;
  bool GradientOpacity = false;
  GradientOpacityFunction GradientOpacityMultiplier;
};

/**
 * Reads component 0 of property: Shade, Ambient, Diffuse, Specular,
 * SpecularPower, and the gradient opacity unless DisableGradientOpacity is on
 * (or none was set). False with error on bad input (a coefficient below 0 or
 * not finite, a bad gradient-opacity node); what is read but not modelled
 * (IndependentComponents off with shading) goes to warning.
 */
SPTSTOCHASTICMODEL_EXPORT bool ReadShading(
  vtkVolumeProperty* property, VolumeShading& shading, std::string& error, std::string& warning);

/// The headlight of a camera: unit(position - focal point); false when they coincide.
SPTSTOCHASTICMODEL_EXPORT bool HeadlightDirection(
  const double position[3], const double focalPoint[3], double light[3]);
}

#endif
