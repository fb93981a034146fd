#include "sptSceneDescription.h"

#include "vtk_jsoncpp.h"
#include "vtksys/SystemTools.hxx"

#include <cmath>
#include <memory>
#include <set>
#include <sstream>

namespace spt
{
namespace
{
/// Thrown inside the parser only; ParseSceneDescription turns it into its error.
struct SceneError
{
  std::string Message;
};

[[noreturn]] void Fail(const std::string& key, const std::string& what)
{
  throw SceneError{ key + ": " + what };
}

void CheckKeys(const Json::Value& object, const std::string& key, const std::set<std::string>& allowed)
{
  if (!object.isObject())
  {
    Fail(key, "expected an object");
  }
  for (const std::string& name : object.getMemberNames())
  {
    if (!allowed.count(name))
    {
      std::string list;
      for (const std::string& a : allowed)
      {
        list += (list.empty() ? "" : ", ") + a;
      }
      Fail(key.empty() ? name : key + "." + name, "unknown key (expected one of: " + list + ")");
    }
  }
}

double Number(const Json::Value& value, const std::string& key)
{
  if (!value.isNumeric() || value.isBool())
  {
    Fail(key, "expected a number");
  }
  const double number = value.asDouble();
  if (!std::isfinite(number))
  {
    Fail(key, "expected a finite number");
  }
  return number;
}

template <std::size_t N>
std::array<double, N> Numbers(const Json::Value& value, const std::string& key, const char* shape)
{
  if (!value.isArray() || value.size() != N)
  {
    Fail(key, std::string("expected ") + shape);
  }
  std::array<double, N> numbers;
  for (Json::ArrayIndex i = 0; i < N; ++i)
  {
    numbers[i] = Number(value[i], key + "[" + std::to_string(i) + "]");
  }
  return numbers;
}

std::string Text(const Json::Value& value, const std::string& key)
{
  if (!value.isString() || value.asString().empty())
  {
    Fail(key, "expected a non-empty string");
  }
  return value.asString();
}

std::array<double, 3> UnitColor(const Json::Value& value, const std::string& key)
{
  const auto color = Numbers<3>(value, key, "[r, g, b]");
  for (double c : color)
  {
    if (c < 0.0 || c > 1.0)
    {
      Fail(key, "colour components must lie in [0, 1]");
    }
  }
  return color;
}

template <std::size_t N>
std::vector<std::array<double, N>> Nodes(const Json::Value& value, const std::string& key,
  const char* shape)
{
  if (!value.isArray() || value.empty())
  {
    Fail(key, std::string("expected a non-empty list of ") + shape);
  }
  std::vector<std::array<double, N>> nodes;
  for (Json::ArrayIndex i = 0; i < value.size(); ++i)
  {
    nodes.push_back(Numbers<N>(value[i], key + "[" + std::to_string(i) + "]", shape));
    if (i > 0 && nodes[i][0] < nodes[i - 1][0])
    {
      Fail(key + "[" + std::to_string(i) + "]", "scalars must not decrease along the list");
    }
  }
  return nodes;
}

/// "clip": a list of up to 6 {"origin": [x, y, z], "normal": [x, y, z]}, both required.
std::vector<SceneClipPlane> ParseClip(const Json::Value& value)
{
  if (!value.isArray())
  {
    Fail("clip", "expected a list of planes");
  }
  if (value.size() > 6)
  {
    Fail("clip", "at most 6 clipping planes, as VTK's volume mappers take");
  }
  std::vector<SceneClipPlane> planes;
  for (Json::ArrayIndex i = 0; i < value.size(); ++i)
  {
    const std::string key = "clip[" + std::to_string(i) + "]";
    CheckKeys(value[i], key, { "origin", "normal" });
    for (const char* name : { "origin", "normal" })
    {
      if (!value[i].isMember(name))
      {
        Fail(key + "." + name, "missing");
      }
    }
    SceneClipPlane plane;
    plane.Origin = Numbers<3>(value[i]["origin"], key + ".origin", "[x, y, z]");
    plane.Normal = Numbers<3>(value[i]["normal"], key + ".normal", "[x, y, z]");
    if (plane.Normal[0] == 0.0 && plane.Normal[1] == 0.0 && plane.Normal[2] == 0.0)
    {
      Fail(key + ".normal", "must not be zero");
    }
    planes.push_back(plane);
  }
  return planes;
}

SceneCamera ParseCamera(const Json::Value& value)
{
  SceneCamera camera;
  const std::string key = "camera";
  if (!value.isObject())
  {
    Fail(key, "expected an object");
  }
  if (value.isMember("reset"))
  {
    CheckKeys(value, key, { "reset", "azimuth", "elevation", "zoom", "clipping_range" });
    if (!value["reset"].isBool() || !value["reset"].asBool())
    {
      Fail(key + ".reset", "expected true (or give position, focal_point, view_up instead)");
    }
    camera.Reset = true;
    if (value.isMember("azimuth"))
    {
      camera.Azimuth = Number(value["azimuth"], key + ".azimuth");
    }
    if (value.isMember("elevation"))
    {
      camera.Elevation = Number(value["elevation"], key + ".elevation");
    }
    if (value.isMember("zoom"))
    {
      camera.Zoom = Number(value["zoom"], key + ".zoom");
      if (!(camera.Zoom > 0.0))
      {
        Fail(key + ".zoom", "must be positive");
      }
    }
  }
  else
  {
    CheckKeys(value, key,
      { "position", "focal_point", "view_up", "view_angle", "parallel_scale", "clipping_range" });
    camera.Reset = false;
    for (const char* required : { "position", "focal_point" })
    {
      if (!value.isMember(required))
      {
        Fail(key + "." + required, "missing (or use {\"reset\": true})");
      }
    }
    camera.Position = Numbers<3>(value["position"], key + ".position", "[x, y, z]");
    camera.FocalPoint = Numbers<3>(value["focal_point"], key + ".focal_point", "[x, y, z]");
    if (value.isMember("view_up"))
    {
      camera.ViewUp = Numbers<3>(value["view_up"], key + ".view_up", "[x, y, z]");
    }
    if (value.isMember("parallel_scale"))
    {
      if (value.isMember("view_angle"))
      {
        Fail(key + ".view_angle", "must be absent when parallel_scale is given");
      }
      camera.Parallel = true;
      camera.ParallelScale = Number(value["parallel_scale"], key + ".parallel_scale");
      if (!(camera.ParallelScale > 0.0))
      {
        Fail(key + ".parallel_scale", "must be positive");
      }
    }
    else if (value.isMember("view_angle"))
    {
      camera.ViewAngle = Number(value["view_angle"], key + ".view_angle");
      if (!(camera.ViewAngle > 0.0 && camera.ViewAngle < 180.0))
      {
        Fail(key + ".view_angle", "must lie in (0, 180) degrees");
      }
    }
    const double dx = camera.Position[0] - camera.FocalPoint[0];
    const double dy = camera.Position[1] - camera.FocalPoint[1];
    const double dz = camera.Position[2] - camera.FocalPoint[2];
    if (dx == 0.0 && dy == 0.0 && dz == 0.0)
    {
      Fail(key + ".focal_point", "must differ from position");
    }
  }
  if (value.isMember("clipping_range"))
  {
    camera.HasClippingRange = true;
    camera.ClippingRange = Numbers<2>(value["clipping_range"], key + ".clipping_range", "[near, far]");
    if (!(camera.ClippingRange[0] > 0.0 && camera.ClippingRange[1] > camera.ClippingRange[0]))
    {
      Fail(key + ".clipping_range", "expected 0 < near < far");
    }
  }
  return camera;
}

/// A volume's "shade" and "gradient_opacity" (docs/scene-format.md).
void ParseShading(const Json::Value& value, const std::string& key, SceneVolume& volume)
{
  if (value.isMember("shade"))
  {
    const std::string shadeKey = key + ".shade";
    const Json::Value& shade = value["shade"];
    CheckKeys(shade, shadeKey, { "ambient", "diffuse", "specular", "specular_power", "normals" });
    volume.Shade = true;
    const std::pair<const char*, double*> coefficients[4] = { { "ambient", &volume.Ambient },
      { "diffuse", &volume.Diffuse }, { "specular", &volume.Specular },
      { "specular_power", &volume.SpecularPower } };
    for (const auto& coefficient : coefficients)
    {
      if (shade.isMember(coefficient.first))
      {
        const std::string name = shadeKey + "." + coefficient.first;
        *coefficient.second = Number(shade[coefficient.first], name);
        if (*coefficient.second < 0.0)
        {
          Fail(name, "must not be negative");
        }
      }
    }
    if (shade.isMember("normals"))
    {
      const std::string normals = Text(shade["normals"], shadeKey + ".normals");
      if (normals != "cell" && normals != "point")
      {
        Fail(shadeKey + ".normals", "expected \"cell\" or \"point\"");
      }
      volume.PointNormals = normals == "point";
    }
  }
  if (value.isMember("gradient_opacity"))
  {
    const std::string name = key + ".gradient_opacity";
    volume.GradientOpacity = Nodes<2>(value["gradient_opacity"], name, "[|g|, m]");
    for (std::size_t i = 0; i < volume.GradientOpacity.size(); ++i)
    {
      if (volume.GradientOpacity[i][1] < 0.0)
      {
        Fail(name + "[" + std::to_string(i) + "]", "the multiplier must not be negative");
      }
    }
  }
}

SceneVolume ParseVolume(const Json::Value& value, const std::string& key)
{
  CheckKeys(value, key,
    { "file", "array", "association", "component", "color", "opacity", "unit_distance",
      "transform", "shade", "gradient_opacity" });
  SceneVolume volume;
  for (const char* required : { "file", "array", "opacity" })
  {
    if (!value.isMember(required))
    {
      Fail(key + "." + required, "missing");
    }
  }
  volume.File = Text(value["file"], key + ".file");
  volume.Array = Text(value["array"], key + ".array");
  if (value.isMember("association"))
  {
    const std::string association = Text(value["association"], key + ".association");
    if (association != "point" && association != "cell")
    {
      Fail(key + ".association", "expected \"point\" or \"cell\"");
    }
    volume.Association = association == "cell" ? 1 : 0;
  }
  if (value.isMember("component"))
  {
    const Json::Value& component = value["component"];
    if (!component.isInt() || component.asInt() < -1)
    {
      Fail(key + ".component", "expected an integer >= -1 (-1: magnitude)");
    }
    volume.Component = component.asInt();
  }
  volume.Opacity = Nodes<2>(value["opacity"], key + ".opacity", "[s, a]");
  if (value.isMember("color"))
  {
    volume.Color = Nodes<4>(value["color"], key + ".color", "[s, r, g, b]");
    for (std::size_t i = 0; i < volume.Color.size(); ++i)
    {
      for (int c = 1; c < 4; ++c)
      {
        if (volume.Color[i][c] < 0.0 || volume.Color[i][c] > 1.0)
        {
          Fail(key + ".color[" + std::to_string(i) + "]", "colour components must lie in [0, 1]");
        }
      }
    }
  }
  else
  {
    volume.Color = { { volume.Opacity.front()[0], 1.0, 1.0, 1.0 } };
  }
  if (value.isMember("unit_distance"))
  {
    volume.UnitDistance = Number(value["unit_distance"], key + ".unit_distance");
    if (!(volume.UnitDistance > 0.0))
    {
      Fail(key + ".unit_distance", "must be positive");
    }
  }
  if (value.isMember("transform"))
  {
    volume.HasTransform = true;
    volume.Transform = Numbers<16>(value["transform"], key + ".transform", "16 numbers (row-major 4x4)");
  }
  ParseShading(value, key, volume);
  return volume;
}
}

//------------------------------------------------------------------------------
bool ParseSceneDescription(const std::string& text, SceneDescription& scene, std::string& error)
{
  scene = SceneDescription();
  Json::CharReaderBuilder builder;
  builder["collectComments"] = false;
  builder["rejectDupKeys"] = true;
  builder["failIfExtra"] = true;
  std::unique_ptr<Json::CharReader> reader(builder.newCharReader());
  Json::Value root;
  std::string parseErrors;
  if (!reader->parse(text.data(), text.data() + text.size(), &root, &parseErrors))
  {
    error = "not valid JSON: " + parseErrors;
    while (!error.empty() && (error.back() == '\n' || error.back() == ' '))
    {
      error.pop_back();
    }
    return false;
  }
  try
  {
    if (!root.isObject())
    {
      Fail("(top level)", "expected an object");
    }
    CheckKeys(root, "", { "size", "background", "camera", "volumes", "surfaces", "clip" });
    if (root.isMember("size"))
    {
      const auto size = Numbers<2>(root["size"], "size", "[width, height]");
      for (int i = 0; i < 2; ++i)
      {
        if (!(size[i] >= 1.0 && size[i] <= 16384.0) || size[i] != std::floor(size[i]))
        {
          Fail("size", "width and height must be whole numbers in [1, 16384]");
        }
        scene.Size[i] = static_cast<int>(size[i]);
      }
    }
    if (root.isMember("background"))
    {
      scene.Background = UnitColor(root["background"], "background");
    }
    if (root.isMember("camera"))
    {
      scene.Camera = ParseCamera(root["camera"]);
    }
    if (!root.isMember("volumes") || !root["volumes"].isArray() || root["volumes"].empty())
    {
      Fail("volumes", "expected a non-empty list of volumes");
    }
    for (Json::ArrayIndex i = 0; i < root["volumes"].size(); ++i)
    {
      scene.Volumes.push_back(ParseVolume(root["volumes"][i], "volumes[" + std::to_string(i) + "]"));
    }
    if (root.isMember("clip"))
    {
      scene.Clip = ParseClip(root["clip"]);
    }
    if (root.isMember("surfaces"))
    {
      if (!root["surfaces"].isArray())
      {
        Fail("surfaces", "expected a list of surfaces");
      }
      for (Json::ArrayIndex i = 0; i < root["surfaces"].size(); ++i)
      {
        const std::string key = "surfaces[" + std::to_string(i) + "]";
        const Json::Value& value = root["surfaces"][i];
        CheckKeys(value, key, { "file", "color", "opacity" });
        if (!value.isMember("file"))
        {
          Fail(key + ".file", "missing");
        }
        SceneSurface surface;
        surface.File = Text(value["file"], key + ".file");
        if (value.isMember("color"))
        {
          surface.Color = UnitColor(value["color"], key + ".color");
        }
        if (value.isMember("opacity"))
        {
          surface.Opacity = Number(value["opacity"], key + ".opacity");
          if (!(surface.Opacity >= 0.0 && surface.Opacity <= 1.0))
          {
            Fail(key + ".opacity", "must lie in [0, 1] (1 is opaque, the default)");
          }
        }
        scene.Surfaces.push_back(surface);
      }
    }
  }
  catch (const SceneError& failure)
  {
    error = failure.Message;
    return false;
  }
  catch (const std::exception& failure) // jsoncpp's own type errors
  {
    error = std::string("malformed scene: ") + failure.what();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
std::string ResolveScenePath(
  const std::string& path, const std::string& sceneDirectory, const std::string& dataDirectory)
{
  std::string resolved = path;
  const std::string variable = "${DATA}";
  for (std::size_t at = resolved.find(variable); at != std::string::npos;
       at = resolved.find(variable, at + dataDirectory.size()))
  {
    resolved.replace(at, variable.size(), dataDirectory);
  }
  if (!vtksys::SystemTools::FileIsFullPath(resolved))
  {
    resolved = vtksys::SystemTools::CollapseFullPath(resolved, sceneDirectory);
  }
  return resolved;
}
}
