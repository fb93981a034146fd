// spt-bench: error against frame time for a scene file, for the stochastic
// mapper and for what a VTK user would use instead. Prints a table and
// writes a CSV.
//
//   spt-bench SCENE.json [--methods spt,vtk-pt,vtk-zsweep,vtk-raycast]
//             [--repetitions 1,4,16,64] [--depth-modes exact,front,middle,back]
//             [--frames N] [--size WxH] [--split 1,2,4,8] [--csv out.csv]
//             [--plot out.png] [--progressive] [--cache DIR] [--data-dir DIR]
//
// Each configuration gets its own window; one warm-up frame, then N timed
// frames (median, min, max; the GPU is waited for). Errors are colour RMSE
// and PSNR of the last frame against vtkStochasticReferenceRenderer's image,
// computed once per scene, size and data folder and cached as .vti under
// --cache; for scenes of several volumes also in the overlap region (pixels
// where two volumes each cover more than 5 %). spt runs without progressive
// refinement, so each frame is one independent estimate at that LR.
//
// --split N shows a one-volume scene's grid as N volumes (cells interleaved,
// cell id modulo N; same property): the total cell count stays fixed, so the
// cost must not grow with N (spt: N ports of one vtkStochasticMultiVolume in
// one buffer; VTK's mappers: N vtkVolumes). The image stays the same.
//
// --plot draws error (log) against median frame time (log): one line per SPT
// depth mode over LR, one point per other method (VTK's charts, offscreen).
// --progressive also measures, for spt Exact with the camera still, the time
// until the accumulated image reaches RMSE 0.02, 0.01 and 0.005 (4
// repetitions per frame, up to 4096), to set against one frame of each VTK
// method in the table.
//
// Opacity conventions (SPT-MODEL section 2): spt and the reference read the
// transfer function as VTK documents it; vtk-pt gets it converted to its own
// convention (vtkStochasticScene::NewVolume); vtk-zsweep and vtk-raycast get
// the property as it is.
#include "sptBenchPlot.h"
#include "sptImageFiles.h"
#include "sptImageMetrics.h"
#include "sptSceneRendering.h"

#include "vtkOffscreenRenderWindowFactory.h"
#include "vtkStochasticMultiVolume.h"
#include "vtkStochasticReferenceRenderer.h"
#include "vtkStochasticScene.h"
#include "vtkStochasticTetrahedraMapper.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkProjectedTetrahedraMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridVolumeRayCastMapper.h"
#include "vtkUnstructuredGridVolumeZSweepMapper.h"
#include "vtkVolume.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct Options
{
  std::string ScenePath, CsvPath, PlotPath, DataDirectory, CacheDirectory = "spt-bench-cache";
  std::string SceneText; // the file's text: part of the cached reference's name
  bool Progressive = false;
  std::vector<std::string> Methods = { "spt", "vtk-pt" };
  std::vector<int> Repetitions = { 1, 4, 16, 64 };
  std::vector<int> DepthModes = { 0 };
  std::vector<int> Splits = { 1 };
  int Frames = 3, Width = 0, Height = 0;
};

struct Row
{
  std::string Method;
  std::string Depth = "-";
  int Repetitions = 0;
  int Volumes = 1;
  double Median = 0, Min = 0, Max = 0; // ms
  double RMSE = 0, PSNR = 0, OverlapRMSE = -1;
};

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

int Usage(const char* message)
{
  if (message)
  {
    std::fprintf(stderr, "spt-bench: %s\n", message);
  }
  std::fprintf(stderr,
    "usage: spt-bench SCENE.json [--methods spt,vtk-pt,vtk-zsweep,vtk-raycast]\n"
    "                 [--repetitions 1,4,16,64] [--depth-modes exact,front,middle,back]\n"
    "                 [--frames N] [--size WxH] [--split 1,2,4,8] [--csv out.csv]\n"
    "                 [--plot out.png] [--progressive] [--cache DIR] [--data-dir DIR]\n");
  return 2;
}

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

/// grid as n grids: cells interleaved (cell id modulo n), points and point data shared.
std::vector<vtkSmartPointer<vtkUnstructuredGrid>> Interleave(vtkUnstructuredGrid* grid, int n)
{
  std::vector<vtkSmartPointer<vtkUnstructuredGrid>> parts;
  for (int part = 0; part < n; ++part)
  {
    auto piece = vtkSmartPointer<vtkUnstructuredGrid>::New();
    piece->SetPoints(grid->GetPoints());
    piece->GetPointData()->ShallowCopy(grid->GetPointData());
    piece->GetCellData()->CopyAllocate(grid->GetCellData());
    piece->Allocate(grid->GetNumberOfCells() / n + 1);
    for (vtkIdType c = part; c < grid->GetNumberOfCells(); c += n)
    {
      vtkIdType count;
      const vtkIdType* ids;
      grid->GetCellPoints(c, count, ids);
      const vtkIdType added = piece->InsertNextCell(grid->GetCellType(c), count, ids);
      piece->GetCellData()->CopyData(grid->GetCellData(), c, added);
    }
    parts.push_back(piece);
  }
  return parts;
}

/// The reference image of the scene (or of its volume `only`), cached on disk.
bool Reference(vtkStochasticScene* scene, const Options& options, int only,
  std::vector<float>& rgba, std::string& error)
{
  const std::string key = options.SceneText + "|" + scene->GetEffectiveDataDirectory() + "|" +
    std::to_string(scene->GetWidth()) + "x" + std::to_string(scene->GetHeight()) + "|" +
    std::to_string(only);
  const std::string path = options.CacheDirectory + "/reference-" + Hash(key) + ".vti";
  int width, height;
  std::string ignored;
  if (vtksys::SystemTools::FileExists(path) &&
    spt::ReadRawImage(path, width, height, rgba, ignored) && width == scene->GetWidth() &&
    height == scene->GetHeight())
  {
    return true;
  }
  vtkNew<vtkStochasticReferenceRenderer> reference;
  spt::ConfigureReference(scene, reference, only);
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
  return spt::WriteRawImage(output, path, error);
}

/// Set by any error a window or mapper reports: a failed render is never a row.
struct ErrorFlag
{
  bool Raised = false;
  static void Raise(vtkObject*, unsigned long, void* clientData, void*)
  {
    static_cast<ErrorFlag*>(clientData)->Raised = true;
  }
};

/// One configuration rendered: the window, and how to read its float image.
struct Setup
{
  ErrorFlag Errors;
  vtkNew<vtkCallbackCommand> ErrorObserver;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkStochasticTetrahedraMapper> Stochastic; // spt only
  std::vector<float> Behind;                                 // spt: what lies behind
};

vtkSmartPointer<vtkUnstructuredGridVolumeMapper> NewVTKMapper(const std::string& method)
{
  if (method == "vtk-pt")
  {
    return vtkSmartPointer<vtkProjectedTetrahedraMapper>::New();
  }
  if (method == "vtk-zsweep")
  {
    return vtkSmartPointer<vtkUnstructuredGridVolumeZSweepMapper>::New();
  }
  if (method == "vtk-raycast")
  {
    return vtkSmartPointer<vtkUnstructuredGridVolumeRayCastMapper>::New();
  }
  return nullptr;
}

bool Build(vtkStochasticScene* scene, const std::string& method, int mode, int repetitions,
  int split, Setup& setup, std::string& error)
{
  setup.Window =
    vtkSmartPointer<vtkRenderWindow>::Take(vtkOffscreenRenderWindowFactory::NewRenderWindow());
  if (!setup.Window)
  {
    error = "no offscreen render window";
    return false;
  }
  setup.ErrorObserver->SetCallback(ErrorFlag::Raise);
  setup.ErrorObserver->SetClientData(&setup.Errors);
  setup.Window->AddObserver(vtkCommand::ErrorEvent, setup.ErrorObserver);
  const int width = scene->GetWidth(), height = scene->GetHeight();
  setup.Window->SetSize(width, height);
  setup.Window->SetAlphaBitPlanes(1);
  setup.Renderer = vtkSmartPointer<vtkRenderer>::New();
  double background[3];
  scene->GetBackground(background);
  setup.Renderer->SetBackground(background);
  setup.Window->AddRenderer(setup.Renderer);
  vtkNew<vtkCamera> camera;
  scene->ConfigureCamera(camera);
  setup.Renderer->SetActiveCamera(camera);
  scene->AddSurfaceActors(setup.Renderer);
  setup.Window->Render();
  vtkNew<vtkFloatArray> behind;
  setup.Window->GetRGBAPixelData(0, 0, width - 1, height - 1, 0, behind);
  setup.Behind.assign(behind->GetPointer(0), behind->GetPointer(0) + 4 * width * height);

  std::vector<vtkSmartPointer<vtkUnstructuredGrid>> parts;
  if (split > 1)
  {
    parts = Interleave(scene->GetVolumeGrid(0), split);
  }
  if (method == "spt")
  {
    setup.Stochastic =
      vtkSmartPointer<vtkStochasticTetrahedraMapper>::Take(vtkStochasticTetrahedraMapper::New());
    if (!setup.Stochastic)
    {
      error = "no OpenGL implementation of vtkStochasticTetrahedraMapper is loaded";
      return false;
    }
    setup.Stochastic->AddObserver(vtkCommand::ErrorEvent, setup.ErrorObserver);
    setup.Stochastic->SetRepetitionCount(repetitions);
    setup.Stochastic->SetDepthMode(mode);
    setup.Stochastic->ProgressiveRefinementOff();
    vtkSmartPointer<vtkVolume> volume;
    if (split > 1)
    {
      // N ports of one multi-volume, each with the scene volume's property and array.
      auto multi = vtkSmartPointer<vtkStochasticMultiVolume>::New();
      for (int part = 0; part < split; ++part)
      {
        vtkNew<vtkVolume> shown;
        shown->SetProperty(scene->GetVolumeProperty(0));
        if (scene->GetVolumeMatrix(0))
        {
          shown->SetUserMatrix(scene->GetVolumeMatrix(0));
        }
        setup.Stochastic->SetInputDataObject(part, parts[part]);
        setup.Stochastic->SelectInputScalarArray(part, scene->GetVolumeArrayName(0),
          scene->GetVolumeAssociation(0) == 1 ? vtkDataObject::FIELD_ASSOCIATION_CELLS
                                              : vtkDataObject::FIELD_ASSOCIATION_POINTS,
          scene->GetVolumeComponent(0));
        multi->SetVolume(shown, part);
      }
      multi->SetMapper(setup.Stochastic);
      volume = multi;
    }
    else
    {
      volume = vtkSmartPointer<vtkVolume>::Take(scene->GetNumberOfVolumes() > 1
          ? scene->NewMultiVolume(setup.Stochastic)
          : scene->NewVolume(0, setup.Stochastic));
    }
    setup.Renderer->AddVolume(volume);
    return true;
  }
  const int count = split > 1 ? split : scene->GetNumberOfVolumes();
  for (int v = 0; v < count; ++v)
  {
    vtkSmartPointer<vtkUnstructuredGridVolumeMapper> mapper = NewVTKMapper(method);
    if (!mapper)
    {
      error = "unknown method '" + method + "'";
      return false;
    }
    mapper->AddObserver(vtkCommand::ErrorEvent, setup.ErrorObserver);
    auto volume = vtkSmartPointer<vtkVolume>::Take(scene->NewVolume(split > 1 ? 0 : v, mapper));
    if (split > 1)
    {
      mapper->SetInputDataObject(parts[v]);
    }
    setup.Renderer->AddVolume(volume);
  }
  return true;
}

/// The last frame as the float image SCENE-FORMAT.md's --raw describes.
std::vector<float> Capture(Setup& setup, int width, int height)
{
  if (setup.Stochastic)
  {
    vtkNew<vtkImageData> mean;
    std::vector<float> out(setup.Behind.size(), 0.0f);
    if (!setup.Stochastic->GetEnsembleImage(mean))
    {
      return out;
    }
    const float* in = vtkFloatArray::SafeDownCast(mean->GetPointData()->GetScalars())->GetPointer(0);
    for (std::size_t p = 0; p < out.size() / 4; ++p)
    {
      for (int c = 0; c < 3; ++c)
      {
        out[4 * p + c] = in[4 * p + c] + (1.0f - in[4 * p + 3]) * setup.Behind[4 * p + c];
      }
      out[4 * p + 3] = in[4 * p + 3];
    }
    return out;
  }
  vtkNew<vtkFloatArray> pixels;
  setup.Window->GetRGBAPixelData(0, 0, width - 1, height - 1, 0, pixels);
  return std::vector<float>(pixels->GetPointer(0), pixels->GetPointer(0) + 4 * width * height);
}

bool Measure(vtkStochasticScene* scene, const Options& options, Row& row, int mode, int split,
  const std::vector<float>& exact, const std::vector<unsigned char>& overlap, std::string& error)
{
  Setup setup;
  if (!Build(scene, row.Method, mode, row.Repetitions, split, setup, error))
  {
    return false;
  }
  // Warm-up: uploads, shader compilation, and VTK 9.1's projected tetrahedra
  // draw nothing in the first frame of a fresh window.
  setup.Window->Render();
  std::vector<double> times;
  vtkNew<vtkTimerLog> timer;
  for (int f = 0; f < options.Frames; ++f)
  {
    setup.Renderer->GetActiveCamera()->Modified(); // a new frame, not a refinement
    timer->StartTimer();
    setup.Window->Render();
    setup.Window->WaitForCompletion();
    timer->StopTimer();
    times.push_back(1000.0 * timer->GetElapsedTime());
  }
  if (setup.Errors.Raised)
  {
    error = "rendering failed (see the error above)";
    return false;
  }
  std::sort(times.begin(), times.end());
  row.Median = times[times.size() / 2];
  row.Min = times.front();
  row.Max = times.back();
  const int width = scene->GetWidth(), height = scene->GetHeight();
  const std::vector<float> image = Capture(setup, width, height);
  const std::size_t pixels = std::size_t(width) * height;
  const spt::ImageError all = spt::CompareImages(image.data(), exact.data(), pixels);
  row.RMSE = all.ColorRMSE(false);
  row.PSNR = row.RMSE > 0 ? 20.0 * std::log10(1.0 / row.RMSE) : 999.0;
  if (!overlap.empty())
  {
    row.OverlapRMSE = spt::CompareImages(image.data(), exact.data(), pixels, overlap).ColorRMSE(true);
  }
  return true;
}
}

namespace
{
/**
 * Progressive refinement with the camera still: frames of 4 repetitions each
 * accumulate; the time (all frames so far, warm-up excluded) at which the
 * image first reaches each target RMSE, and the LR then.
 */
bool MeasureProgressive(vtkStochasticScene* scene, const std::vector<float>& exact,
  const std::vector<double>& targets, std::vector<double>& milliseconds,
  std::vector<int>& reached, std::string& error)
{
  Setup setup;
  if (!Build(scene, "spt", 0, 4, 1, setup, error))
  {
    return false;
  }
  setup.Stochastic->ProgressiveRefinementOn();
  setup.Stochastic->SetMaximumRepetitionCount(4096);
  setup.Window->Render(); // warm-up: uploads and shader compilation
  setup.Renderer->GetActiveCamera()->Modified(); // then start again from nothing
  milliseconds.assign(targets.size(), -1.0);
  reached.assign(targets.size(), 0);
  const int width = scene->GetWidth(), height = scene->GetHeight();
  const std::size_t pixels = std::size_t(width) * height;
  double total = 0.0;
  vtkNew<vtkTimerLog> timer;
  while (setup.Stochastic->GetAccumulatedRepetitionCount() < 4096 && total < 600000.0)
  {
    timer->StartTimer();
    setup.Window->Render();
    setup.Window->WaitForCompletion();
    timer->StopTimer();
    total += 1000.0 * timer->GetElapsedTime();
    if (setup.Errors.Raised)
    {
      error = "rendering failed (see the error above)";
      return false;
    }
    const std::vector<float> image = Capture(setup, width, height);
    const double rmse = spt::CompareImages(image.data(), exact.data(), pixels).ColorRMSE(false);
    bool all = true;
    for (std::size_t t = 0; t < targets.size(); ++t)
    {
      if (milliseconds[t] < 0.0 && rmse <= targets[t])
      {
        milliseconds[t] = total;
        reached[t] = setup.Stochastic->GetAccumulatedRepetitionCount();
      }
      all = all && milliseconds[t] >= 0.0;
    }
    if (all)
    {
      break;
    }
  }
  return true;
}
}

int main(int argc, char* argv[])
{
  Options options;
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
      options.Repetitions.clear();
      for (const std::string& item : SplitList(argv[++i]))
      {
        options.Repetitions.push_back(std::max(1, std::atoi(item.c_str())));
      }
    }
    else if (argument == "--depth-modes" && hasValue)
    {
      options.DepthModes.clear();
      for (const std::string& item : SplitList(argv[++i]))
      {
        const char* names[] = { "exact", "front", "middle", "back" };
        const auto found = std::find(names, names + 4, item);
        if (found == names + 4)
        {
          return Usage("--depth-modes takes exact, front, middle, back");
        }
        options.DepthModes.push_back(static_cast<int>(found - names));
      }
    }
    else if (argument == "--split" && hasValue)
    {
      options.Splits.clear();
      for (const std::string& item : SplitList(argv[++i]))
      {
        options.Splits.push_back(std::max(1, std::atoi(item.c_str())));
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
      return Usage(("unknown argument " + argument).c_str());
    }
  }
  if (options.ScenePath.empty())
  {
    return Usage("no scene file");
  }
  for (const std::string& method : options.Methods)
  {
    if (method != "spt" && !NewVTKMapper(method))
    {
      return Usage(("unknown method " + method).c_str());
    }
  }

  {
    std::ifstream file(options.ScenePath);
    std::stringstream text;
    text << file.rdbuf();
    options.SceneText = text.str();
  }
  vtkNew<vtkStochasticScene> scene;
  if (!options.DataDirectory.empty())
  {
    scene->SetDataDirectory(options.DataDirectory.c_str());
  }
  if (!scene->ReadFile(options.ScenePath.c_str()))
  {
    std::fprintf(stderr, "spt-bench: %s\n", scene->GetErrorMessage());
    return 1;
  }
  if (options.Width > 0)
  {
    scene->SetSize(options.Width, options.Height);
  }
  const bool splitting = options.Splits.size() > 1 || options.Splits[0] > 1;
  if (splitting && scene->GetNumberOfVolumes() != 1)
  {
    std::fprintf(stderr, "spt-bench: --split needs a scene of one volume\n");
    return 1;
  }
  std::string error;
  std::vector<float> exact;
  if (!Reference(scene, options, -1, exact, error))
  {
    std::fprintf(stderr, "spt-bench: %s\n", error.c_str());
    return 1;
  }
  std::vector<unsigned char> overlap;
  if (scene->GetNumberOfVolumes() > 1)
  {
    const std::size_t pixels = exact.size() / 4;
    std::vector<int> covering(pixels, 0);
    for (int v = 0; v < scene->GetNumberOfVolumes(); ++v)
    {
      std::vector<float> alone;
      if (!Reference(scene, options, v, alone, error))
      {
        std::fprintf(stderr, "spt-bench: %s\n", error.c_str());
        return 1;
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
  }

  std::vector<Row> rows;
  for (int split : options.Splits)
  {
    for (const std::string& method : options.Methods)
    {
      const std::vector<int> modes = method == "spt" ? options.DepthModes : std::vector<int>{ -1 };
      const std::vector<int> counts =
        method == "spt" ? options.Repetitions : std::vector<int>{ 0 };
      for (int mode : modes)
      {
        for (int count : counts)
        {
          Row row;
          row.Method = method;
          row.Repetitions = count;
          row.Volumes = splitting ? split : scene->GetNumberOfVolumes();
          if (mode >= 0)
          {
            row.Depth = vtkStochasticTetrahedraMapper::GetDepthModeName(mode);
          }
          if (!Measure(scene, options, row, std::max(mode, 0), split, exact, overlap, error))
          {
            std::fprintf(stderr, "spt-bench: %s: %s\n", method.c_str(), error.c_str());
            return 1;
          }
          rows.push_back(row);
          std::fprintf(stderr, "spt-bench: %s %s LR=%d volumes=%d: %.1f ms\n", method.c_str(),
            row.Depth.c_str(), count, row.Volumes, row.Median);
        }
      }
    }
  }

  std::printf("scene %s, %dx%d, %d frames each (after one warm-up)\n\n", options.ScenePath.c_str(),
    scene->GetWidth(), scene->GetHeight(), options.Frames);
  std::printf("| method | depth | LR | volumes | median ms | min ms | max ms | RMSE | PSNR dB | "
              "RMSE overlap |\n|---|---|---|---|---|---|---|---|---|---|\n");
  std::ofstream csv;
  if (!options.CsvPath.empty())
  {
    csv.open(options.CsvPath);
    csv << "method,depth,lr,volumes,median_ms,min_ms,max_ms,rmse,psnr_db,rmse_overlap\n";
  }
  for (const Row& row : rows)
  {
    const std::string lr = row.Repetitions > 0 ? std::to_string(row.Repetitions) : "-";
    char overlapText[32] = "-";
    if (row.OverlapRMSE >= 0)
    {
      std::snprintf(overlapText, sizeof(overlapText), "%.5f", row.OverlapRMSE);
    }
    std::printf("| %s | %s | %s | %d | %.1f | %.1f | %.1f | %.5f | %.2f | %s |\n",
      row.Method.c_str(), row.Depth.c_str(), lr.c_str(), row.Volumes, row.Median, row.Min,
      row.Max, row.RMSE, row.PSNR, overlapText);
    if (csv)
    {
      csv << row.Method << "," << row.Depth << "," << lr << "," << row.Volumes << ","
          << row.Median << "," << row.Min << "," << row.Max << "," << row.RMSE << "," << row.PSNR
          << "," << (row.OverlapRMSE >= 0 ? std::to_string(row.OverlapRMSE) : "") << "\n";
    }
  }
  if (!options.CsvPath.empty() && !csv)
  {
    std::fprintf(stderr, "spt-bench: could not write %s\n", options.CsvPath.c_str());
    return 1;
  }

  if (options.Progressive)
  {
    const std::vector<double> targets = { 0.02, 0.01, 0.005 };
    std::vector<double> milliseconds;
    std::vector<int> reached;
    if (!MeasureProgressive(scene, exact, targets, milliseconds, reached, error))
    {
      std::fprintf(stderr, "spt-bench: progressive: %s\n", error.c_str());
      return 1;
    }
    std::printf("\nprogressive spt Exact, camera still (4 repetitions per frame):\n\n"
                "| target RMSE | time to reach it (ms) | LR then |\n|---|---|---|\n");
    for (std::size_t t = 0; t < targets.size(); ++t)
    {
      if (milliseconds[t] >= 0.0)
      {
        std::printf("| %.3f | %.1f | %d |\n", targets[t], milliseconds[t], reached[t]);
      }
      else
      {
        std::printf("| %.3f | not reached by LR = 4096 | - |\n", targets[t]);
      }
    }
  }

  if (!options.PlotPath.empty())
  {
    // One line per SPT depth mode (and split), over LR; one point per other method.
    std::vector<spt::PlotSeries> series;
    for (const Row& row : rows)
    {
      std::string name = row.Method;
      if (row.Method == "spt")
      {
        name += " " + row.Depth;
      }
      if (splitting)
      {
        name += " (" + std::to_string(row.Volumes) + " volumes)";
      }
      auto found = std::find_if(series.begin(), series.end(),
        [&](const spt::PlotSeries& one) { return one.Name == name; });
      if (found == series.end())
      {
        series.push_back({ name, {}, {} });
        found = series.end() - 1;
      }
      found->Milliseconds.push_back(row.Median);
      found->Errors.push_back(row.RMSE);
    }
    const std::string title = vtksys::SystemTools::GetFilenameName(options.ScenePath) + ", " +
      std::to_string(scene->GetWidth()) + "x" + std::to_string(scene->GetHeight());
    vtkSmartPointer<vtkRenderWindow> plotWindow =
      vtkSmartPointer<vtkRenderWindow>::Take(vtkOffscreenRenderWindowFactory::NewRenderWindow());
    if (plotWindow)
    {
      plotWindow->SetSize(800, 600);
    }
    if (!spt::WriteErrorTimePlot(plotWindow, series, title, options.PlotPath, error))
    {
      std::fprintf(stderr, "spt-bench: %s\n", error.c_str());
      return 1;
    }
    std::fprintf(stderr, "spt-bench: plot written to %s\n", options.PlotPath.c_str());
  }
  return 0;
}
