#include "sptShading.h"

#include "sptTetrahedralMesh.h"

#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <sstream>

namespace spt
{
namespace
{
void Edges(const double p[4][3], double e[3][3])
{
  for (int k = 0; k < 3; ++k)
  {
    for (int i = 0; i < 3; ++i)
    {
      e[k][i] = p[k + 1][i] - p[0][i];
    }
  }
}

void Cross(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

bool Finite(double x)
{
  return std::isfinite(x);
}
}

//------------------------------------------------------------------------------
ShadingFactors ComputeShadingFactors(
  const ShadingCoefficients& coefficients, const double gradient[3], const double light[3])
{
  ShadingFactors factors;
  // Scaled by the largest component first: huge gradients do not overflow.
  const double largest =
    std::max({ std::abs(gradient[0]), std::abs(gradient[1]), std::abs(gradient[2]) });
  if (!(largest > 0.0) || !Finite(largest))
  {
    factors.Scale = coefficients.Ambient + coefficients.Diffuse;
    factors.Offset = 0.0;
    return factors;
  }
  const double u[3] = { gradient[0] / largest, gradient[1] / largest, gradient[2] / largest };
  const double d = std::min(1.0,
    std::abs(u[0] * light[0] + u[1] * light[1] + u[2] * light[2]) /
      std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]));
  factors.Scale = coefficients.Ambient + coefficients.Diffuse * d;
  // d^0 = 1, also at d = 0 (as pow does in C++; the GLSL says so explicitly).
  factors.Offset = coefficients.Specular *
    (coefficients.SpecularPower > 0.0 ? std::pow(d, coefficients.SpecularPower) : 1.0);
  return factors;
}

//------------------------------------------------------------------------------
ShadingFactors ComputePointShadingFactors(const ShadingCoefficients& coefficients,
  const double vertexGradients[4][3], const double weights[4], const double light[3])
{
  double gradient[3] = { 0.0, 0.0, 0.0 };
  for (int k = 0; k < 4; ++k)
  {
    for (int i = 0; i < 3; ++i)
    {
      gradient[i] += weights[k] * vertexGradients[k][i];
    }
  }
  return ComputeShadingFactors(coefficients, gradient, light);
}

//------------------------------------------------------------------------------
double TetrahedronVolume(const double p[4][3])
{
  double e[3][3], c[3];
  Edges(p, e);
  Cross(e[1], e[2], c);
  return std::abs(e[0][0] * c[0] + e[0][1] * c[1] + e[0][2] * c[2]) / 6.0;
}

//------------------------------------------------------------------------------
bool LinearGradient(const double p[4][3], const double values[4], double gradient[3])
{
  gradient[0] = gradient[1] = gradient[2] = 0.0;
  double e[3][3];
  Edges(p, e);
  if (!TetrahedronHasVolume(e[0], e[1], e[2]))
  {
    return false;
  }
  // g = (ds1 e2 x e3 + ds2 e3 x e1 + ds3 e1 x e2) / det.
  double c23[3], c31[3], c12[3];
  Cross(e[1], e[2], c23);
  Cross(e[2], e[0], c31);
  Cross(e[0], e[1], c12);
  const double det = e[0][0] * c23[0] + e[0][1] * c23[1] + e[0][2] * c23[2];
  for (int i = 0; i < 3; ++i)
  {
    gradient[i] = ((values[1] - values[0]) * c23[i] + (values[2] - values[0]) * c31[i] +
                    (values[3] - values[0]) * c12[i]) /
      det;
  }
  return true;
}

//------------------------------------------------------------------------------
void ComputeVertexGradients(const TetrahedralMesh& mesh, std::vector<double>& gradients)
{
  const std::size_t points = mesh.Points.size() / 3;
  gradients.assign(3 * points, 0.0);
  if (mesh.CellScalars)
  {
    return; // constant in every cell: no gradient anywhere
  }
  std::vector<double> weights(points, 0.0);
  const vtkIdType count = mesh.GetNumberOfTetrahedra();
  for (vtkIdType t = 0; t < count; ++t)
  {
    const vtkIdType* ids = &mesh.Tetrahedra[4 * t];
    double p[4][3], s[4];
    for (int v = 0; v < 4; ++v)
    {
      std::copy_n(&mesh.Points[3 * ids[v]], 3, p[v]);
      s[v] = mesh.Scalars[ids[v]];
    }
    double g[3];
    if (!LinearGradient(p, s, g))
    {
      continue;
    }
    const double volume = TetrahedronVolume(p);
    for (int v = 0; v < 4; ++v)
    {
      weights[ids[v]] += volume;
      for (int i = 0; i < 3; ++i)
      {
        gradients[3 * ids[v] + i] += volume * g[i];
      }
    }
  }
  for (std::size_t point = 0; point < points; ++point)
  {
    if (weights[point] > 0.0)
    {
      for (int i = 0; i < 3; ++i)
      {
        gradients[3 * point + i] /= weights[point];
      }
    }
  }
}

//------------------------------------------------------------------------------
bool GradientOpacityFunction::Build(
  const std::vector<std::array<double, 2>>& nodes, std::string& error)
{
  this->Nodes.clear();
  for (std::size_t i = 0; i < nodes.size(); ++i)
  {
    if (!Finite(nodes[i][0]) || !Finite(nodes[i][1]) || nodes[i][1] < 0.0)
    {
      error = "gradient opacity node " + std::to_string(i) +
        " must be finite with a multiplier >= 0";
      return false;
    }
    if (i > 0 && nodes[i][0] < nodes[i - 1][0])
    {
      error = "gradient opacity node " + std::to_string(i) +
        ": gradient magnitudes must not decrease along the list";
      return false;
    }
  }
  this->Nodes = nodes;
  return true;
}

//------------------------------------------------------------------------------
bool GradientOpacityFunction::Build(vtkPiecewiseFunction* function, std::string& error)
{
  std::vector<std::array<double, 2>> nodes;
  if (function)
  {
    const int count = function->GetSize();
    for (int i = 0; i < count; ++i)
    {
      double node[4];
      function->GetNodeValue(i, node);
      nodes.push_back({ node[0], node[1] });
    }
  }
  return this->Build(nodes, error);
}

//------------------------------------------------------------------------------
double GradientOpacityFunction::Evaluate(double magnitude) const
{
  const std::vector<std::array<double, 2>>& nodes = this->Nodes;
  if (nodes.empty())
  {
    return 1.0;
  }
  if (!(magnitude > nodes.front()[0]))
  {
    return nodes.front()[1];
  }
  for (std::size_t i = 1; i < nodes.size(); ++i)
  {
    if (magnitude < nodes[i][0])
    {
      const double span = nodes[i][0] - nodes[i - 1][0];
      const double f = span > 0.0 ? (magnitude - nodes[i - 1][0]) / span : 1.0;
      return nodes[i - 1][1] + f * (nodes[i][1] - nodes[i - 1][1]);
    }
  }
  return nodes.back()[1]; // beyond the last node, and +inf
}

//------------------------------------------------------------------------------
bool ReadShading(
  vtkVolumeProperty* property, VolumeShading& shading, std::string& error, std::string& warning)
{
  shading = VolumeShading();
  warning.clear();
  if (!property)
  {
    return true;
  }
  shading.Shade = property->GetShade(0) != 0;
  if (shading.Shade)
  {
    ShadingCoefficients& k = shading.Coefficients;
    k.Ambient = property->GetAmbient(0);
    k.Diffuse = property->GetDiffuse(0);
    k.Specular = property->GetSpecular(0);
    k.SpecularPower = property->GetSpecularPower(0);
    const double values[4] = { k.Ambient, k.Diffuse, k.Specular, k.SpecularPower };
    const char* names[4] = { "ambient", "diffuse", "specular", "specular power" };
    for (int i = 0; i < 4; ++i)
    {
      if (!Finite(values[i]) || values[i] < 0.0)
      {
        std::ostringstream message;
        message << "the volume property's " << names[i] << " is " << values[i]
                << "; it must be finite and >= 0";
        error = message.str();
        return false;
      }
    }
    if (!property->GetIndependentComponents())
    {
      warning = "shading with IndependentComponents off is not supported; component 0's "
                "coefficients and gradient are used";
    }
  }
  if (property->HasGradientOpacity(0) && !property->GetDisableGradientOpacity(0))
  {
    if (!shading.GradientOpacityMultiplier.Build(property->GetStoredGradientOpacity(0), error))
    {
      error = "the volume property's " + error;
      return false;
    }
    // VTK's default function (created by any GetGradientOpacity call) is 1
    // everywhere: a multiplier of 1 is no gradient opacity at all.
    const auto& nodes = shading.GradientOpacityMultiplier.GetNodes();
    shading.GradientOpacity = std::any_of(
      nodes.begin(), nodes.end(), [](const std::array<double, 2>& node) { return node[1] != 1.0; });
  }
  return true;
}

//------------------------------------------------------------------------------
bool HeadlightDirection(const double position[3], const double focalPoint[3], double light[3])
{
  double length = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    light[i] = position[i] - focalPoint[i];
    length += light[i] * light[i];
  }
  length = std::sqrt(length);
  if (!(length > 0.0) || !Finite(length))
  {
    light[0] = light[1] = 0.0;
    light[2] = 1.0;
    return false;
  }
  for (int i = 0; i < 3; ++i)
  {
    light[i] /= length;
  }
  return true;
}
}
