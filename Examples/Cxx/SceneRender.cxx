// spt-render: render a scene file (docs/scene-format.md) with one method and write
// the 8-bit PNG and/or the linear float RGBA image (--raw).
//
//   spt-render SCENE.json --method reference|spt|vtk-pt|cpu-exact [--size WxH]
//              [-o out.png] [--raw out.vti] [--data-dir DIR]
//              [--tolerance T] [--repetitions N] [--depth-mode MODE] [--seed S]
//              [--estimator NAME]
//              [--quiet]
//
// Exit status: 0 on success, 1 on bad input (the message names the problem),
// 2 on bad usage.
#include "sptImageFiles.h"
#include "sptSceneRendering.h"

#include "vtkOffscreenRenderWindowFactory.h"
#include "vtkStochasticScene.h"
#include "vtkStochasticTetrahedraMapper.h"
#include "vtkTimerLog.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
int Usage(const char* message)
{
  if (message)
  {
    std::fprintf(stderr, "spt-render: %s\n", message);
  }
  std::fprintf(stderr,
    "usage: spt-render SCENE.json --method reference|spt|vtk-pt|cpu-exact [--size WxH]\n"
    "                  [-o out.png] [--raw out.vti] [--data-dir DIR] [--tolerance T]\n"
    "                  [--repetitions N] [--depth-mode sampled|front|middle|back] [--seed S]\n"
    "                  [--estimator %s]\n"
    "                  [--quiet]\n",
    spt::EstimatorNames().c_str());
  return 2;
}
}

int main(int argc, char* argv[])
{
  std::string scenePath, pngPath, rawPath, dataDirectory;
  spt::RenderOptions options;
  int width = 0, height = 0;
  bool methodGiven = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    const bool hasValue = i + 1 < argc;
    if (argument == "--method" && hasValue)
    {
      if (!spt::ParseMethod(argv[++i], options.Method))
      {
        return Usage("--method must be reference, spt, vtk-pt or cpu-exact");
      }
      methodGiven = true;
    }
    else if (argument == "--size" && hasValue)
    {
      if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2 || width < 1 || height < 1)
      {
        return Usage("--size expects WxH, e.g. 512x512");
      }
    }
    else if (argument == "-o" && hasValue)
    {
      pngPath = argv[++i];
    }
    else if (argument == "--raw" && hasValue)
    {
      rawPath = argv[++i];
    }
    else if (argument == "--data-dir" && hasValue)
    {
      dataDirectory = argv[++i];
    }
    else if (argument == "--tolerance" && hasValue)
    {
      options.Tolerance = std::atof(argv[++i]);
      if (!(options.Tolerance > 0.0))
      {
        return Usage("--tolerance must be positive");
      }
    }
    else if (argument == "--repetitions" && hasValue)
    {
      options.Repetitions = std::atoi(argv[++i]);
      if (options.Repetitions < 1)
      {
        return Usage("--repetitions must be at least 1");
      }
    }
    else if (argument == "--depth-mode" && hasValue)
    {
      if (!spt::ParseDepthMode(argv[++i], options.DepthMode))
      {
        return Usage("--depth-mode must be sampled, front, middle or back");
      }
    }
    else if (argument == "--estimator" && hasValue)
    {
      // Without the option the mapper's default estimator is used.
      options.Estimator = vtkStochasticTetrahedraMapper::GetEstimatorFromName(argv[++i]);
      if (options.Estimator < 0)
      {
        return Usage(("unknown --estimator '" + std::string(argv[i]) +
          "'; valid: " + spt::EstimatorNames()).c_str());
      }
    }
    else if (argument == "--seed" && hasValue)
    {
      options.Seed = static_cast<unsigned int>(std::strtoul(argv[++i], nullptr, 10));
    }
    else if (argument == "--quiet")
    {
      options.Progress = false;
    }
    else if (!argument.empty() && argument[0] != '-' && scenePath.empty())
    {
      scenePath = argument;
    }
    else
    {
      return Usage(("unexpected argument '" + argument + "'").c_str());
    }
  }
  if (scenePath.empty() || !methodGiven)
  {
    return Usage("a scene file and --method are required");
  }
  if (pngPath.empty() && rawPath.empty())
  {
    return Usage("nothing to write: give -o out.png and/or --raw out.vti");
  }

  vtkNew<vtkTimerLog> loading;
  loading->StartTimer();
  vtkNew<vtkStochasticScene> scene;
  if (!dataDirectory.empty())
  {
    scene->SetDataDirectory(dataDirectory.c_str());
  }
  if (!scene->ReadFile(scenePath.c_str()))
  {
    std::fprintf(stderr, "spt-render: %s\n", scene->GetErrorMessage());
    return 1;
  }
  loading->StopTimer();
  if (width > 0)
  {
    scene->SetSize(width, height);
  }

  options.FloatImage = !rawPath.empty();
  spt::RenderedImage image;
  std::string error;
  if (!spt::RenderScene(scene, options, image, error))
  {
    std::fprintf(stderr, "spt-render: %s\n", error.c_str());
    return 1;
  }
  if (!rawPath.empty() && !spt::WriteRawImage(image.RGBA, rawPath, error))
  {
    std::fprintf(stderr, "spt-render: %s\n", error.c_str());
    return 1;
  }
  if (!pngPath.empty() && !spt::WritePNG(image, pngPath, error))
  {
    std::fprintf(stderr, "spt-render: %s\n", error.c_str());
    return 1;
  }
  if (options.Progress)
  {
    // The whole render, so that the time printed is the time waited; the
    // window renders are counted so that a second, unasked-for one shows.
    char covers[128] = "ray integration";
    if (options.Method != spt::Method::Reference)
    {
      std::snprintf(covers, sizeof(covers), "window, uploads, %d window render%s, read-back",
        image.WindowRenders, image.WindowRenders == 1 ? "" : "s");
    }
    const std::string renderer = options.Method == spt::Method::Reference
      ? std::string("CPU ray integration")
      : vtkOffscreenRenderWindowFactory::DescribeRenderer();
    std::fprintf(stderr, "spt-render: %s %dx%d in %.3f s (%s); scene read in %.3f s; renderer %s\n",
      spt::MethodName(options.Method), scene->GetWidth(), scene->GetHeight(), image.Seconds,
      covers, loading->GetElapsedTime(), renderer.c_str());
  }
  return 0;
}
