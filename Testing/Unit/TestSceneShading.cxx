// The scene format's "shade" and "gradient_opacity" (docs/scene-format.md):
// defaults, values, and errors that name the key.
#include "sptSceneDescription.h"

#include <gtest/gtest.h>

namespace
{
std::string Scene(const std::string& extra)
{
  return R"({"volumes": [{"file": "a.vtu", "array": "s", "opacity": [[0, 0.1]])" + extra + "}]}";
}

std::string ErrorOf(const std::string& text)
{
  spt::SceneDescription scene;
  std::string error;
  EXPECT_FALSE(spt::ParseSceneDescription(text, scene, error)) << text;
  return error;
}
}

TEST(SceneShading, AbsentMeansUnshaded)
{
  spt::SceneDescription scene;
  std::string error;
  ASSERT_TRUE(spt::ParseSceneDescription(Scene(""), scene, error)) << error;
  EXPECT_FALSE(scene.Volumes[0].Shade);
  EXPECT_TRUE(scene.Volumes[0].GradientOpacity.empty());
}

TEST(SceneShading, ValuesAndDefaults)
{
  spt::SceneDescription scene;
  std::string error;
  ASSERT_TRUE(spt::ParseSceneDescription(
    Scene(R"(, "shade": {"diffuse": 0.5, "specular_power": 20},
               "gradient_opacity": [[0.0, 0.0], [0.5, 1.0]])"),
    scene, error))
    << error;
  const spt::SceneVolume& volume = scene.Volumes[0];
  EXPECT_TRUE(volume.Shade);
  EXPECT_DOUBLE_EQ(volume.Ambient, 0.1); // VTK's default
  EXPECT_DOUBLE_EQ(volume.Diffuse, 0.5);
  EXPECT_DOUBLE_EQ(volume.Specular, 0.2);
  EXPECT_DOUBLE_EQ(volume.SpecularPower, 20.0);
  EXPECT_FALSE(volume.PointNormals);
  ASSERT_EQ(volume.GradientOpacity.size(), 2u);
  EXPECT_DOUBLE_EQ(volume.GradientOpacity[1][0], 0.5);
  ASSERT_TRUE(spt::ParseSceneDescription(Scene(R"(, "shade": {"normals": "point"})"), scene, error));
  EXPECT_TRUE(scene.Volumes[0].PointNormals);
}

TEST(SceneShading, ErrorsNameTheKey)
{
  EXPECT_NE(ErrorOf(Scene(R"(, "shade": {"ambiant": 0.2})")).find("volumes[0].shade.ambiant: unknown key"),
    std::string::npos);
  EXPECT_NE(ErrorOf(Scene(R"(, "shade": {"specular_power": -1})")).find("volumes[0].shade.specular_power"),
    std::string::npos);
  EXPECT_NE(ErrorOf(Scene(R"(, "shade": {"normals": "vertex"})")).find("volumes[0].shade.normals"),
    std::string::npos);
  EXPECT_NE(ErrorOf(Scene(R"(, "shade": true)")).find("volumes[0].shade"), std::string::npos);
  EXPECT_NE(ErrorOf(Scene(R"(, "gradient_opacity": [[1, 0], [0, 1]])")).find("volumes[0].gradient_opacity[1]"),
    std::string::npos);
  EXPECT_NE(ErrorOf(Scene(R"(, "gradient_opacity": [[1, -0.5]])")).find("volumes[0].gradient_opacity[0]"),
    std::string::npos);
}
