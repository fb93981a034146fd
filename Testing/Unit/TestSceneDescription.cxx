// The scene-file parser: the format of docs/scene-format.md, strictly.
#include "sptSceneDescription.h"

#include <gtest/gtest.h>

namespace
{
const char* const Minimal = R"({
  "volumes": [ { "file": "${DATA}/spx.vtu", "array": "density", "opacity": [[0.2, 0.0], [1.0, 0.5]] } ]
})";

std::string ErrorOf(const std::string& text)
{
  spt::SceneDescription scene;
  std::string error;
  EXPECT_FALSE(spt::ParseSceneDescription(text, scene, error)) << text;
  return error;
}
}

TEST(SceneDescription, DefaultsOfTheFormat)
{
  spt::SceneDescription scene;
  std::string error;
  ASSERT_TRUE(spt::ParseSceneDescription(Minimal, scene, error)) << error;
  EXPECT_EQ(scene.Size[0], 512);
  EXPECT_EQ(scene.Size[1], 512);
  EXPECT_EQ(scene.Background[0], 0.0);
  EXPECT_TRUE(scene.Camera.Reset);
  ASSERT_EQ(scene.Volumes.size(), 1u);
  EXPECT_EQ(scene.Volumes[0].Association, 0);
  EXPECT_EQ(scene.Volumes[0].Component, -1);
  EXPECT_EQ(scene.Volumes[0].UnitDistance, 1.0);
  EXPECT_FALSE(scene.Volumes[0].HasTransform);
}

TEST(SceneDescription, FullExampleOfTheFormat)
{
  const char* text = R"({
    "size": [320, 200], "background": [0.1, 0.2, 0.3],
    "camera": { "position": [30, -40, 20], "focal_point": [3, 4, 2], "view_up": [0, 0, 1],
                "view_angle": 25, "clipping_range": [1, 100] },
    "volumes": [ { "file": "a.vtu", "array": "Density", "association": "cell", "component": 2,
                   "color": [[0.2, 0, 0, 1], [5, 1, 0, 0]], "opacity": [[0.2, 0], [5, 0.3]],
                   "unit_distance": 0.5, "transform": [1,0,0,5, 0,1,0,0, 0,0,1,0, 0,0,0,1] } ],
    "surfaces": [ { "file": "s.vtp", "color": [0.8, 0.8, 0.8] } ]
  })";
  spt::SceneDescription scene;
  std::string error;
  ASSERT_TRUE(spt::ParseSceneDescription(text, scene, error)) << error;
  EXPECT_EQ(scene.Size[0], 320);
  EXPECT_FALSE(scene.Camera.Reset);
  EXPECT_EQ(scene.Camera.ViewAngle, 25.0);
  EXPECT_TRUE(scene.Camera.HasClippingRange);
  EXPECT_EQ(scene.Volumes[0].Association, 1);
  EXPECT_EQ(scene.Volumes[0].Component, 2);
  EXPECT_EQ(scene.Volumes[0].Transform[3], 5.0);
  ASSERT_EQ(scene.Surfaces.size(), 1u);
  EXPECT_EQ(scene.Surfaces[0].Color[1], 0.8);
  EXPECT_EQ(scene.Surfaces[0].Opacity, 1.0); // the default: opaque
}

TEST(SceneDescription, SurfaceOpacityLiesInTheUnitInterval)
{
  const std::string head = R"({ "volumes": [ { "file": "a.vtu", "array": "x", "opacity": [[0, 0]] } ],
    "surfaces": [ { "file": "s.vtp", "opacity": )";
  for (const char* good : { "0", "0.4", "1" })
  {
    spt::SceneDescription scene;
    std::string error;
    ASSERT_TRUE(spt::ParseSceneDescription(head + good + "} ] }", scene, error)) << error;
    EXPECT_EQ(scene.Surfaces[0].Opacity, std::stod(good));
  }
  for (const char* bad : { "-0.01", "1.5", "\"half\"", "[0.4]" })
  {
    const std::string error = ErrorOf(head + bad + "} ] }");
    EXPECT_NE(error.find("surfaces[0].opacity"), std::string::npos) << bad << ": " << error;
  }
  EXPECT_NE(ErrorOf(head + "1.5} ] }").find("[0, 1]"), std::string::npos);
}

TEST(SceneDescription, ErrorsNameTheKey)
{
  EXPECT_NE(ErrorOf("{ \"volumes\": [] }").find("volumes"), std::string::npos);
  EXPECT_NE(ErrorOf("{ nonsense").find("not valid JSON"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({ "sise": [1, 1], "volumes": [] })").find("sise: unknown key"),
    std::string::npos);
  EXPECT_NE(ErrorOf(R"({ "volumes": [ { "file": "a.vtu", "array": "x", "opacity": [[0, 0], [1]] } ] })")
              .find("volumes[0].opacity[1]"),
    std::string::npos);
  EXPECT_NE(ErrorOf(R"({ "volumes": [ { "file": "a.vtu", "array": "x", "opacity": [[0, 0]], "colour": [] } ] })")
              .find("volumes[0].colour: unknown key"),
    std::string::npos);
  EXPECT_NE(ErrorOf(R"({ "volumes": [ { "array": "x", "opacity": [[0, 0]] } ] })").find("volumes[0].file"),
    std::string::npos);
  EXPECT_NE(ErrorOf(R"({ "camera": { "position": [0, 0, 1], "focal_point": [0, 0, 0],
      "view_angle": 30, "parallel_scale": 2 }, "volumes": [] })")
              .find("camera.view_angle"),
    std::string::npos);
  EXPECT_NE(ErrorOf(R"({ "size": [0, 10], "volumes": [] })").find("size"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({ "background": [2, 0, 0], "volumes": [] })").find("background"),
    std::string::npos);
  EXPECT_NE(ErrorOf(R"({ "volumes": [ { "file": "a.vtu", "array": "x", "opacity": [[0, 0]],
      "association": "edge" } ] })")
              .find("volumes[0].association"),
    std::string::npos);
  EXPECT_NE(ErrorOf(R"({ "volumes": [ { "file": "a.vtu", "array": "x", "opacity": [[0, 0]],
      "transform": [1, 0, 0] } ] })")
              .find("volumes[0].transform"),
    std::string::npos);
  EXPECT_NE(ErrorOf(R"({ "volumes": [ { "file": "a.vtu", "array": 7, "opacity": [[0, 0]] } ] })")
              .find("volumes[0].array"),
    std::string::npos);
}

TEST(SceneDescription, PathsExpandDataAndFollowTheSceneFolder)
{
  EXPECT_EQ(spt::ResolveScenePath("${DATA}/spx.vtu", "/scenes", "/data"), "/data/spx.vtu");
  EXPECT_EQ(spt::ResolveScenePath("meshes/a.vtu", "/scenes", "/data"), "/scenes/meshes/a.vtu");
  EXPECT_EQ(spt::ResolveScenePath("/abs/a.vtu", "/scenes", "/data"), "/abs/a.vtu");
}
