// Fuzzing the scene-file parser: every example scene, mutated many times with
// a fixed seed (bytes flipped, inserted, deleted, duplicated; numbers replaced
// by extremes), must parse or fail with a message, never crash, hang or
// accept a scene that breaks the parser's own rules. scripts/sanitize runs
// this under AddressSanitizer and UBSan (label nongl), where any out-of-bounds
// read, leak or undefined arithmetic fails it.
#include "sptSceneDescription.h"

#include "vtksys/Directory.hxx"
#include "vtksys/SystemTools.hxx"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
std::vector<std::string> ExampleScenes()
{
  std::vector<std::string> texts;
  vtksys::Directory folder;
  const std::string path = std::string(SPT_SOURCE_DIR) + "/Examples/Scenes";
  if (!folder.Load(path))
  {
    return texts;
  }
  for (unsigned long i = 0; i < folder.GetNumberOfFiles(); ++i)
  {
    const std::string name = folder.GetFile(i);
    if (vtksys::SystemTools::GetFilenameLastExtension(name) == ".json")
    {
      std::ifstream file(path + "/" + name);
      std::stringstream text;
      text << file.rdbuf();
      texts.push_back(text.str());
    }
  }
  return texts;
}

/// One random edit of text.
std::string Mutate(const std::string& text, std::mt19937& random)
{
  static const char* const pieces[] = { "{", "}", "[", "]", ",", ":", "\"", "-", "0", "1e308",
    "-1e308", "1e-320", "NaN", "Infinity", "null", "true", "\"x\"", "[]", "{}", "9999999999",
    "-0", "0.5", "\\u0000", "\\", "\n", " " };
  std::string out = text;
  if (out.empty())
  {
    return pieces[random() % (sizeof(pieces) / sizeof(*pieces))];
  }
  const std::size_t at = random() % out.size();
  switch (random() % 6)
  {
    case 0: // flip a byte
      out[at] = static_cast<char>(out[at] ^ (1 << (random() % 8)));
      break;
    case 1: // insert a piece
      out.insert(at, pieces[random() % (sizeof(pieces) / sizeof(*pieces))]);
      break;
    case 2: // delete a range
      out.erase(at, 1 + random() % 16);
      break;
    case 3: // duplicate a range
      out.insert(at, out.substr(at, 1 + random() % 64));
      break;
    case 4: // replace a digit run by an extreme number
    {
      std::size_t begin = at;
      while (begin < out.size() && !std::isdigit(static_cast<unsigned char>(out[begin])))
      {
        ++begin;
      }
      std::size_t end = begin;
      while (end < out.size() && (std::isdigit(static_cast<unsigned char>(out[end])) || out[end] == '.'))
      {
        ++end;
      }
      out.replace(begin, end - begin, pieces[1 + random() % 4]);
      break;
    }
    default: // truncate
      out.resize(at);
      break;
  }
  return out;
}

/// What a successful parse promises (the rules ParseSceneDescription enforces).
void ExpectValid(const spt::SceneDescription& scene, const std::string& text)
{
  ASSERT_GE(scene.Size[0], 1) << text;
  ASSERT_GE(scene.Size[1], 1) << text;
  ASSERT_LE(scene.Size[0], 16384) << text;
  ASSERT_FALSE(scene.Volumes.empty()) << text;
  for (const spt::SceneVolume& volume : scene.Volumes)
  {
    ASSERT_FALSE(volume.File.empty()) << text;
    ASSERT_FALSE(volume.Opacity.empty()) << text;
    ASSERT_FALSE(volume.Color.empty()) << text;
    ASSERT_GT(volume.UnitDistance, 0.0) << text;
    ASSERT_TRUE(std::isfinite(volume.UnitDistance)) << text;
    for (const auto& node : volume.Opacity)
    {
      ASSERT_TRUE(std::isfinite(node[0]) && std::isfinite(node[1])) << text;
    }
    for (double value : volume.Transform)
    {
      ASSERT_TRUE(std::isfinite(value)) << text;
    }
  }
  for (double value : scene.Background)
  {
    ASSERT_TRUE(value >= 0.0 && value <= 1.0) << text;
  }
}
}

TEST(SceneParserFuzz, MutatedExampleScenesParseOrFailWithAMessage)
{
  const std::vector<std::string> scenes = ExampleScenes();
  ASSERT_GE(scenes.size(), 10u) << "the example scenes were not found under " << SPT_SOURCE_DIR;
  std::mt19937 random(2014);
  std::size_t accepted = 0, rejected = 0;
  for (const std::string& original : scenes)
  {
    for (int run = 0; run < 1500; ++run)
    {
      std::string text = original;
      const int edits = 1 + static_cast<int>(random() % 4);
      for (int e = 0; e < edits; ++e)
      {
        text = Mutate(text, random);
      }
      spt::SceneDescription scene;
      std::string error;
      if (spt::ParseSceneDescription(text, scene, error))
      {
        ++accepted;
        ExpectValid(scene, text);
      }
      else
      {
        ++rejected;
        ASSERT_FALSE(error.empty()) << "a rejection without a message for:\n" << text;
      }
    }
  }
  std::printf("fuzzed %zu scenes: %zu accepted, %zu rejected with a message\n",
    scenes.size() * 1500, accepted, rejected);
  // Both paths are exercised: scenes that still parse, and the error paths.
  EXPECT_GT(accepted, 100u);
  EXPECT_GT(rejected, 100u);
}
