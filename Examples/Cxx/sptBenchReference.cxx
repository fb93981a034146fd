#include "sptBenchReference.h"

#include "sptImageFiles.h"
#include "sptSceneRendering.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStochasticReferenceRenderer.h"
#include "vtkStochasticScene.h"
#include "vtkTimerLog.h"
#include "vtksys/SystemTools.hxx"

#include <cstdio>

namespace spt
{
namespace
{
/// FNV-1a of text: names the cached reference of one scene, size and data folder.
std::string Hash(const std::string& text)
{
  unsigned long long h = 1469598103934665603ull;
  for (unsigned char c : text)
  {
    h = (h ^ c) * 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof(out), "%016llx", h);
  return out;
}
}

//------------------------------------------------------------------------------
bool CachedReference(vtkStochasticScene* scene, const BenchOptions& options, int only,
  std::vector<float>& rgba, std::string& error)
{
  const std::string key = options.SceneText + "|" + scene->GetEffectiveDataDirectory() + "|" +
    std::to_string(scene->GetWidth()) + "x" + std::to_string(scene->GetHeight()) + "|" +
    std::to_string(only);
  const std::string path = options.CacheDirectory + "/reference-" + Hash(key) + ".vti";
  int width, height;
  std::string ignored;
  if (vtksys::SystemTools::FileExists(path) &&
    ReadRawImage(path, width, height, rgba, ignored) && width == scene->GetWidth() &&
    height == scene->GetHeight())
  {
    return true;
  }
  vtkNew<vtkStochasticReferenceRenderer> reference;
  ConfigureReference(scene, reference, only);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  reference->Update();
  timer->StopTimer();
  std::fprintf(stderr, "spt-bench: reference%s computed in %.1f s, cached as %s\n",
    only < 0 ? "" : (" of volume " + std::to_string(only)).c_str(), timer->GetElapsedTime(),
    path.c_str());
  vtkImageData* output = reference->GetOutput();
  auto* array = vtkFloatArray::SafeDownCast(output->GetPointData()->GetArray("RGBA"));
  if (!array)
  {
    error = "the reference failed";
    return false;
  }
  rgba.assign(array->GetPointer(0), array->GetPointer(0) + array->GetNumberOfValues());
  vtksys::SystemTools::MakeDirectory(options.CacheDirectory);
  return WriteRawImage(output, path, error);
}

//------------------------------------------------------------------------------
bool OverlapMask(vtkStochasticScene* scene, const BenchOptions& options,
  std::vector<unsigned char>& overlap, std::string& error)
{
  overlap.clear();
  if (scene->GetNumberOfVolumes() < 2)
  {
    return true;
  }
  const std::size_t pixels = std::size_t(scene->GetWidth()) * scene->GetHeight();
  std::vector<int> covering(pixels, 0);
  for (int v = 0; v < scene->GetNumberOfVolumes(); ++v)
  {
    std::vector<float> alone;
    if (!CachedReference(scene, options, v, alone, error))
    {
      return false;
    }
    for (std::size_t p = 0; p < pixels; ++p)
    {
      covering[p] += alone[4 * p + 3] > 0.05f ? 1 : 0;
    }
  }
  overlap.resize(pixels);
  for (std::size_t p = 0; p < pixels; ++p)
  {
    overlap[p] = covering[p] >= 2 ? 1 : 0;
  }
  return true;
}
}
