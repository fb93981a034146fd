/**
 * @file sptSceneDescription.h
 * @brief A scene file (docs/scene-format.md) parsed into
 *        plain values, before any dataset is read.
 *
 * ParseSceneDescription is strict: unknown keys, wrong types and values out of
 * range are errors whose message names the key (e.g.
 * `volumes[1].opacity[2]: expected [s, a]`), so typos never pass silently. It
 * reads nothing from disk, which keeps it easy to test and to fuzz.
 */
#ifndef sptSceneDescription_h
#define sptSceneDescription_h

#include "sptRenderingSceneModule.h" // For export macro

#include <array>
#include <string>
#include <vector>

namespace spt
{
struct SceneCamera
{
  bool Reset = true; ///< {"reset": true, ...}: VTK's default camera reset to the volumes
  double Azimuth = 0.0, Elevation = 0.0, Zoom = 1.0;
  std::array<double, 3> Position = { 0.0, 0.0, 1.0 };
  std::array<double, 3> FocalPoint = { 0.0, 0.0, 0.0 };
  std::array<double, 3> ViewUp = { 0.0, 1.0, 0.0 };
  double ViewAngle = 30.0;
  bool Parallel = false;
  double ParallelScale = 1.0;
  bool HasClippingRange = false;
  std::array<double, 2> ClippingRange = { 0.01, 1000.01 };
};

struct SceneVolume
{
  std::string File; ///< as written, ${DATA} not yet expanded
  std::string Array;
  int Association = 0; ///< 0 point, 1 cell
  int Component = -1;
  std::vector<std::array<double, 4>> Color;   ///< [s, r, g, b]
  std::vector<std::array<double, 2>> Opacity; ///< [s, a]
  double UnitDistance = 1.0;
  bool HasTransform = false;
  std::array<double, 16> Transform = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  /// "shade": lit by the headlight (absent: unshaded, VTK's ShadeOff).
  bool Shade = false;
  double Ambient = 0.1, Diffuse = 0.7, Specular = 0.2, SpecularPower = 10.0; ///< VTK's defaults
  bool PointNormals = false; ///< "normals": "point" (default "cell")
  /// "gradient_opacity": [|g|, m] nodes; empty when absent.
  std::vector<std::array<double, 2>> GradientOpacity;
};

struct SceneSurface
{
  std::string File;
  std::array<double, 3> Color = { 1.0, 1.0, 1.0 };
  /// Fraction absorbed at each crossing, in [0, 1]; 1 (the default) is opaque.
  double Opacity = 1.0;
};

/// A clipping plane (vtkPlane): what is kept is (x - origin) . normal >= 0, world coordinates.
struct SceneClipPlane
{
  std::array<double, 3> Origin = { 0.0, 0.0, 0.0 };
  std::array<double, 3> Normal = { 0.0, 0.0, 1.0 };
};

struct SceneDescription
{
  std::array<int, 2> Size = { 512, 512 };
  std::array<double, 3> Background = { 0.0, 0.0, 0.0 };
  SceneCamera Camera;
  std::vector<SceneVolume> Volumes;
  std::vector<SceneSurface> Surfaces;
  std::vector<SceneClipPlane> Clip; ///< clips every volume (not the surfaces); at most 6
};

/// Parses JSON text; false with the offending key named in error.
SPTRENDERINGSCENE_EXPORT bool ParseSceneDescription(
  const std::string& text, SceneDescription& scene, std::string& error);

/**
 * A path from a scene file made usable: ${DATA} replaced by dataDirectory,
 * then, if relative, taken relative to sceneDirectory.
 */
SPTRENDERINGSCENE_EXPORT std::string ResolveScenePath(
  const std::string& path, const std::string& sceneDirectory, const std::string& dataDirectory);
}

#endif
