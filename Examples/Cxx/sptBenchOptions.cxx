#include "sptBenchOptions.h"

#include "sptSceneRendering.h"

#include "vtkOpenGLStochasticTetrahedraMapper.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace spt
{
namespace
{
int Usage(const std::string& message)
{
  if (!message.empty())
  {
    std::fprintf(stderr, "spt-bench: %s\n", message.c_str());
  }
  std::fprintf(stderr,
    "usage: spt-bench SCENE.json [--methods spt,spt-raster,vtk-pt,vtk-zsweep,vtk-raycast,"
    "vtk-resample]\n"
    "                 [--repetitions 1,4,16,64] [--depth-modes sampled,front,middle,back]\n"
    "                 [--estimators plain,stratified,coverage,stratified-coverage,track-length]\n"
    "                 [--frames N] [--size WxH] [--split 1,2,4,8] [--subdivide 0,1]\n"
    "                 [--resample-dims N|NxNxN] [--csv out.csv] [--plot out.png]\n"
    "                 [--progressive] [--images DIR] [--cache DIR] [--data-dir DIR]\n"
    "                 [--from-csv earlier.csv: print and plot those rows, measure nothing]\n"
    "methods also: spt-no-culling, spt-no-variants, spt-no-direct, spt-no-region,\n"
    "spt-no-cache (spt with that specialization off) and spt-general (all off);\n"
    "cpu-exact (vtkExactTetrahedraMapper, every core) and cpu-exact-1thread (one thread)\n");
  return 2;
}

/// "1,4,16" as integers of at least minimum; false on anything else.
bool ParseIntegers(const std::string& text, int minimum, std::vector<int>& values)
{
  values.clear();
  for (const std::string& item : SplitList(text))
  {
    char* end = nullptr;
    const long value = std::strtol(item.c_str(), &end, 10);
    if (!end || *end != '\0' || value < minimum || value > 1 << 20)
    {
      return false;
    }
    values.push_back(static_cast<int>(value));
  }
  return !values.empty();
}
}

//------------------------------------------------------------------------------
std::vector<std::string> SplitList(const std::string& text)
{
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    if (!item.empty())
    {
      items.push_back(item);
    }
  }
  return items;
}

//------------------------------------------------------------------------------
bool IsBenchMethod(const std::string& name)
{
  return name == "spt" || name == "spt-raster" || SpecializationsOfMethod(name) >= 0 ||
    name == "vtk-pt" || name == "vtk-zsweep" || name == "vtk-raycast" || name == "vtk-resample" ||
    name == "cpu-exact" || name == "cpu-exact-1thread";
}

//------------------------------------------------------------------------------
int SpecializationsOfMethod(const std::string& name)
{
  using Mapper = vtkOpenGLStochasticTetrahedraMapper;
  const int all = Mapper::AllSpecializations;
  const struct
  {
    const char* Name;
    int Bit;
  } methods[] = { { "spt-no-culling", Mapper::CullTransparentCells },
    { "spt-no-variants", Mapper::ShaderVariants }, { "spt-no-direct", Mapper::DirectSingleRepetition },
    { "spt-no-region", Mapper::ScreenRegion }, { "spt-no-cache", Mapper::UploadCache },
    { "spt-general", all } };
  for (const auto& method : methods)
  {
    if (name == method.Name)
    {
      return all & ~method.Bit;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
int ParseBenchOptions(int argc, char* argv[], BenchOptions& options)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    const bool hasValue = i + 1 < argc;
    if (argument == "--methods" && hasValue)
    {
      options.Methods = SplitList(argv[++i]);
    }
    else if (argument == "--repetitions" && hasValue)
    {
      if (!ParseIntegers(argv[++i], 1, options.Repetitions))
      {
        return Usage("--repetitions takes positive integers, e.g. 1,4,16");
      }
    }
    else if (argument == "--depth-modes" && hasValue)
    {
      options.DepthModes.clear();
      for (const std::string& item : SplitList(argv[++i]))
      {
        const char* names[] = { "sampled", "front", "middle", "back" };
        if (item == "exact") // the depth mode's old name
        {
          std::fprintf(stderr, "warning: depth mode \"exact\" is deprecated; it is called "
                               "\"sampled\" now.\n");
        }
        const auto found = std::find(names, names + 4, item == "exact" ? "sampled" : item);
        if (found == names + 4)
        {
          return Usage("--depth-modes takes sampled, front, middle, back");
        }
        options.DepthModes.push_back(static_cast<int>(found - names));
      }
    }
    else if (argument == "--estimators" && hasValue)
    {
      options.Estimators.clear();
      for (const std::string& item : SplitList(argv[++i]))
      {
        const int estimator = vtkStochasticTetrahedraMapper::GetEstimatorFromName(item.c_str());
        if (estimator < 0)
        {
          return Usage("--estimators: unknown '" + item + "'; valid: " + EstimatorNames());
        }
        options.Estimators.push_back(estimator);
      }
      if (options.Estimators.empty())
      {
        return Usage("--estimators takes a list of estimator names");
      }
    }
    else if (argument == "--split" && hasValue)
    {
      if (!ParseIntegers(argv[++i], 1, options.Splits))
      {
        return Usage("--split takes positive integers, e.g. 1,2,4");
      }
    }
    else if (argument == "--subdivide" && hasValue)
    {
      // Level 3 is 512 times the cells: far past what fits in memory here.
      if (!ParseIntegers(argv[++i], 0, options.Subdivisions) ||
        *std::max_element(options.Subdivisions.begin(), options.Subdivisions.end()) > 2)
      {
        return Usage("--subdivide takes levels 0, 1 or 2, e.g. 0,1");
      }
    }
    else if (argument == "--resample-dims" && hasValue)
    {
      int* d = options.ResampleDimensions;
      const char* text = argv[++i];
      const int read = std::sscanf(text, "%dx%dx%d", d, d + 1, d + 2);
      if (read == 1)
      {
        d[1] = d[2] = d[0];
      }
      if ((read != 1 && read != 3) || std::min({ d[0], d[1], d[2] }) < 2 ||
        std::max({ d[0], d[1], d[2] }) > 1024)
      {
        return Usage("--resample-dims expects N or NxNxN, 2 <= N <= 1024");
      }
    }
    else if (argument == "--frames" && hasValue)
    {
      options.Frames = std::max(1, std::atoi(argv[++i]));
    }
    else if (argument == "--size" && hasValue)
    {
      if (std::sscanf(argv[++i], "%dx%d", &options.Width, &options.Height) != 2 ||
        options.Width < 1 || options.Height < 1)
      {
        return Usage("--size expects WxH");
      }
    }
    else if (argument == "--csv" && hasValue)
    {
      options.CsvPath = argv[++i];
    }
    else if (argument == "--plot" && hasValue)
    {
      options.PlotPath = argv[++i];
    }
    else if (argument == "--from-csv" && hasValue)
    {
      options.FromCsv = argv[++i];
    }
    else if (argument == "--images" && hasValue)
    {
      options.ImageDirectory = argv[++i];
    }
    else if (argument == "--progressive")
    {
      options.Progressive = true;
    }
    else if (argument == "--cache" && hasValue)
    {
      options.CacheDirectory = argv[++i];
    }
    else if (argument == "--data-dir" && hasValue)
    {
      options.DataDirectory = argv[++i];
    }
    else if (!argument.empty() && argument[0] != '-' && options.ScenePath.empty())
    {
      options.ScenePath = argument;
    }
    else
    {
      return Usage("unknown argument " + argument);
    }
  }
  if (options.ScenePath.empty())
  {
    return Usage("no scene file");
  }
  for (const std::string& method : options.Methods)
  {
    if (!IsBenchMethod(method))
    {
      return Usage("unknown method " + method);
    }
  }
  return -1;
}
}
