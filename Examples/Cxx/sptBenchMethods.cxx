#include "sptBenchMethods.h"

#include "sptBenchExact.h"

#include "sptBenchResample.h"
#include "sptImageFiles.h"
#include "sptImageMetrics.h"
#include "sptTetrahedraSubdivision.h"

#include "vtkExactTetrahedraMapper.h"
#include "vtkOffscreenRenderWindowFactory.h"
#include "vtkOpenGLStochasticTetrahedraMapper.h"
#include "vtkStochasticMultiVolume.h"
#include "vtkStochasticScene.h"
#include "vtkStochasticTetrahedraMapper.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPlaneCollection.h"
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
#include <cmath>

namespace spt
{
namespace
{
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
  vtkSmartPointer<vtkExactTetrahedraMapper> Exact;           // cpu-exact only
  std::vector<float> Behind;                                 // spt: what lies behind
  ResampledScene Resampled;                                  // vtk-resample only
};

vtkSmartPointer<vtkUnstructuredGridVolumeMapper> NewUnstructuredMapper(const std::string& method)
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

/// The window with the scene's camera, background and surfaces, and what
/// they show without the volumes (spt composes its mean over that). For
/// spt the translucent surfaces go into the mapper's buffer (BuildStochastic);
/// for VTK's methods into the renderer, drawn by depth peeling, as a VTK user
/// would draw them (the side-by-side comparison of docs/translucent-surfaces.md).
bool BuildWindow(vtkStochasticScene* scene, bool stochastic, Setup& setup, std::string& error)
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
  scene->AddSurfaceActors(setup.Renderer,
    stochastic ? vtkStochasticScene::OpaqueSurfaces : vtkStochasticScene::AllSurfaces);
  if (!stochastic)
  {
    setup.Renderer->SetUseDepthPeeling(1);
    setup.Renderer->SetMaximumNumberOfPeels(16);
    setup.Renderer->SetOcclusionRatio(0.0);
  }
  setup.Window->Render();
  vtkNew<vtkFloatArray> behind;
  setup.Window->GetRGBAPixelData(0, 0, width - 1, height - 1, 0, behind);
  setup.Behind.assign(behind->GetPointer(0), behind->GetPointer(0) + 4 * width * height);
  return true;
}

/// The scene's volumes (or --split's parts, N ports of one multi-volume, each
/// with the scene volume's property and array) through mapper, either of the
/// two (they share the port interface), added to renderer; false with error.
template <class Mapper>
bool AddSceneVolumes(const BenchInput& input,
  const std::vector<vtkSmartPointer<vtkUnstructuredGrid>>& parts, Mapper* mapper,
  vtkRenderer* renderer, std::string& error)
{
  vtkStochasticScene* scene = input.Scene;
  vtkSmartPointer<vtkVolume> volume;
  if (input.Split > 1)
  {
    auto multi = vtkSmartPointer<vtkStochasticMultiVolume>::New();
    for (int part = 0; part < input.Split; ++part)
    {
      vtkNew<vtkVolume> shown;
      shown->SetProperty(scene->GetVolumeProperty(0));
      if (scene->GetVolumeMatrix(0))
      {
        shown->SetUserMatrix(scene->GetVolumeMatrix(0));
      }
      mapper->SetInputDataObject(part, parts[part]);
      mapper->SelectInputScalarArray(part, scene->GetVolumeArrayName(0),
        scene->GetVolumeAssociation(0) == 1 ? vtkDataObject::FIELD_ASSOCIATION_CELLS
                                            : vtkDataObject::FIELD_ASSOCIATION_POINTS,
        scene->GetVolumeComponent(0));
      multi->SetVolume(shown, part);
    }
    // What NewVolume gives an unsplit volume's mapper: the scene's planes
    // (every part's) and its normals setting.
    if (scene->GetClippingPlanes()->GetNumberOfItems() > 0)
    {
      mapper->SetClippingPlanes(scene->GetClippingPlanes());
    }
    mapper->SetPointNormals(scene->GetVolumePointNormals(0));
    multi->SetMapper(mapper);
    volume = multi;
  }
  else
  {
    const bool several = scene->GetNumberOfVolumes() > 1;
    volume = vtkSmartPointer<vtkVolume>::Take(
      several ? scene->NewMultiVolume(mapper) : scene->NewVolume(0, mapper));
    if (!volume)
    {
      error = "the scene's volumes cannot share one mapper";
      return false;
    }
    // The scene's own grids, or their refinement.
    for (int v = 0; v < scene->GetNumberOfVolumes(); ++v)
    {
      mapper->SetInputDataObject(v, input.Grids[v]);
    }
  }
  renderer->AddVolume(volume);
  return true;
}

bool BuildStochastic(const BenchInput& input, int mode, int repetitions,
  const std::vector<vtkSmartPointer<vtkUnstructuredGrid>>& parts, Setup& setup, std::string& error)
{
  vtkStochasticScene* scene = input.Scene;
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
  if (input.Estimator >= 0)
  {
    setup.Stochastic->SetEstimator(input.Estimator);
  }
  setup.Stochastic->ProgressiveRefinementOff();
  scene->AddTranslucentSurfaceActors(setup.Stochastic);
  return AddSceneVolumes(input, parts, setup.Stochastic.Get(), setup.Renderer, error);
}

bool Build(const BenchInput& input, const std::string& method, int mode, int repetitions,
  Setup& setup, std::string& error)
{
  vtkStochasticScene* scene = input.Scene;
  const int specializations = SpecializationsOfMethod(method);
  const bool stochastic = method == "spt" || method == "spt-raster" || specializations >= 0;
  if (!BuildWindow(scene, stochastic, setup, error))
  {
    return false;
  }
  std::vector<vtkSmartPointer<vtkUnstructuredGrid>> parts;
  if (input.Split > 1)
  {
    parts = InterleaveCells(input.Grids[0], input.Split);
  }
  if (method == "spt" || method == "spt-raster" || specializations >= 0)
  {
    if (!BuildStochastic(input, mode, repetitions, parts, setup, error))
    {
      return false;
    }
    if (specializations >= 0)
    {
      auto* opengl = vtkOpenGLStochasticTetrahedraMapper::SafeDownCast(setup.Stochastic);
      if (!opengl)
      {
        error = method + " needs vtkOpenGLStochasticTetrahedraMapper";
        return false;
      }
      opengl->SetSpecializations(specializations);
      return true;
    }
    if (method == "spt-raster")
    {
      auto* opengl = vtkOpenGLStochasticTetrahedraMapper::SafeDownCast(setup.Stochastic);
      if (!opengl)
      {
        error = "spt-raster needs vtkOpenGLStochasticTetrahedraMapper";
        return false;
      }
      opengl->RasterLimitModeOn();
    }
    return true;
  }
  if (method == "cpu-exact" || method == "cpu-exact-1thread")
  {
    setup.Exact = vtkSmartPointer<vtkExactTetrahedraMapper>::New();
    setup.Exact->AddObserver(vtkCommand::ErrorEvent, setup.ErrorObserver);
    return AddSceneVolumes(input, parts, setup.Exact.Get(), setup.Renderer, error);
  }
  if (method == "vtk-resample")
  {
    if (!ResampleScene(scene, input.Grids, input.Options->ResampleDimensions, setup.Resampled,
          error))
    {
      return false;
    }
    auto mapper = AddRayCastVolumes(scene, setup.Resampled, setup.Renderer);
    mapper->AddObserver(vtkCommand::ErrorEvent, setup.ErrorObserver);
    return true;
  }
  const int count = input.Split > 1 ? input.Split : scene->GetNumberOfVolumes();
  for (int v = 0; v < count; ++v)
  {
    vtkSmartPointer<vtkUnstructuredGridVolumeMapper> mapper = NewUnstructuredMapper(method);
    if (!mapper)
    {
      error = "unknown method '" + method + "'";
      return false;
    }
    mapper->AddObserver(vtkCommand::ErrorEvent, setup.ErrorObserver);
    auto volume =
      vtkSmartPointer<vtkVolume>::Take(scene->NewVolume(input.Split > 1 ? 0 : v, mapper));
    mapper->SetInputDataObject(input.Split > 1 ? parts[v].Get() : input.Grids[v]);
    setup.Renderer->AddVolume(volume);
  }
  return true;
}

/// --images: the row's last frame as DIR/method[-depth-LR][-vN][-cells].png.
bool WriteRowImage(const std::vector<float>& image, int width, int height, const BenchRow& row,
  const std::string& directory, std::string& error)
{
  std::string name = row.Method;
  if (row.Repetitions > 0)
  {
    name += "-" + row.Depth + "-" + std::to_string(row.Repetitions);
  }
  if (row.Estimator != "-")
  {
    name += "-" + row.Estimator;
  }
  name += "-v" + std::to_string(row.Volumes) + "-" + std::to_string(row.Cells) + ".png";
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(vtkIdType(width) * height);
  std::copy(image.begin(), image.end(), rgba->GetPointer(0));
  vtkNew<vtkImageData> out;
  out->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  out->GetPointData()->SetScalars(rgba);
  vtksys::SystemTools::MakeDirectory(directory);
  return WritePNGFromFloat(out, directory + "/" + name, error);
}

/// The last frame as the float image docs/scene-format.md's --raw describes.
std::vector<float> Capture(Setup& setup, int width, int height)
{
  if (setup.Stochastic || setup.Exact)
  {
    vtkNew<vtkImageData> mean;
    std::vector<float> out(setup.Behind.size(), 0.0f);
    if (setup.Stochastic ? !setup.Stochastic->GetLastImage(mean)
                         : !setup.Exact->GetLastImage(mean))
    {
      return out;
    }
    const float* in =
      vtkFloatArray::SafeDownCast(mean->GetPointData()->GetScalars())->GetPointer(0);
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
}

//------------------------------------------------------------------------------
vtkIdType BenchInput::CellCount() const
{
  vtkIdType cells = 0;
  for (vtkUnstructuredGrid* grid : this->Grids)
  {
    cells += grid->GetNumberOfCells();
  }
  return cells;
}

//------------------------------------------------------------------------------
bool MeasureRow(const BenchInput& input, int depthMode, const std::vector<float>& exact,
  const std::vector<unsigned char>& overlap, BenchRow& row, std::string& error)
{
  Setup setup;
  if (!Build(input, row.Method, depthMode, row.Repetitions, setup, error))
  {
    return false;
  }
  if (setup.Stochastic && row.Method != "spt-raster")
  {
    row.Estimator =
      vtkStochasticTetrahedraMapper::GetEstimatorName(setup.Stochastic->GetEstimator());
  }
  // cpu-exact-1thread: the same mapper on one thread (the speed-up's baseline).
  const OneThreadScope threads(row.Method == "cpu-exact-1thread");
  vtkNew<vtkTimerLog> timer;
  // Warm-up: uploads, shader compilation, and VTK 9.1's projected tetrahedra
  // draw nothing in the first frame of a fresh window. For cpu-exact it is the
  // first frame a user waits for (cells built), timed; then a camera move,
  // which reuses the cells, timed too.
  timer->StartTimer();
  setup.Window->Render();
  setup.Window->WaitForCompletion();
  timer->StopTimer();
  if (setup.Exact)
  {
    row.Note = TimeExactCameraMoves(
      setup.Window, setup.Renderer, setup.Exact, 1000.0 * timer->GetElapsedTime());
  }
  std::vector<double> times;
  for (int f = 0; f < input.Options->Frames; ++f)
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
  row.Cells = input.CellCount();
  row.Level = input.Level;
  if (row.Method == "vtk-resample")
  {
    row.PrepareMilliseconds = 1000.0 * setup.Resampled.Seconds;
    row.Note = DescribeResampling(setup.Resampled);
  }
  // Every method is given the scene's clipping planes; VTK 9.1's
  // unstructured-grid mappers do not apply them (measured: their error against
  // the clipped reference grows while vtk-resample's does not), so say so.
  if (input.Scene->GetClippingPlanes()->GetNumberOfItems() > 0 &&
    (row.Method == "vtk-pt" || row.Method == "vtk-zsweep" || row.Method == "vtk-raycast"))
  {
    row.Note = "given the clipping planes, which this VTK mapper ignores";
  }
  if (auto* opengl = vtkOpenGLStochasticTetrahedraMapper::SafeDownCast(setup.Stochastic))
  {
    // Includes the ensemble buffers, which scale with the image, not the cells.
    row.GPUBytesPerCell = double(opengl->GetGPUMemoryInBytes()) / row.Cells;
    row.HostBytesPerCell = double(opengl->GetHostMemoryInBytes()) / row.Cells;
  }
  if (setup.Exact)
  {
    // Cells, hierarchies and the images (which scale with the image, not the cells).
    row.HostBytesPerCell = double(setup.Exact->GetHostMemoryInBytes()) / row.Cells;
  }
  if (row.Method == "spt-raster")
  {
    return true; // its image is a constant colour: no error to measure
  }
  const int width = input.Scene->GetWidth(), height = input.Scene->GetHeight();
  const std::vector<float> image = Capture(setup, width, height);
  const std::size_t pixels = std::size_t(width) * height;
  if (!setup.Stochastic && !setup.Exact)
  {
    // A method that draws nothing without an error must not pass for a row
    // with the error of an empty image.
    bool drawn = false;
    for (std::size_t i = 0; i < image.size() && !drawn; ++i)
    {
      drawn = i % 4 != 3 && std::abs(image[i] - setup.Behind[i]) > 0.5f / 255.0f;
    }
    if (!drawn)
    {
      error = "drew nothing (the image is what lies behind the volumes)";
      return false;
    }
  }
  if (!input.Options->ImageDirectory.empty() &&
    !WriteRowImage(image, width, height, row, input.Options->ImageDirectory, error))
  {
    return false;
  }
  const ImageError all = CompareImages(image.data(), exact.data(), pixels);
  row.RMSE = all.ColorRMSE(false);
  row.PSNR = row.RMSE > 0 ? 20.0 * std::log10(1.0 / row.RMSE) : 999.0;
  if (!overlap.empty())
  {
    row.OverlapRMSE = CompareImages(image.data(), exact.data(), pixels, overlap).ColorRMSE(true);
  }
  return true;
}

//------------------------------------------------------------------------------
void SetRasterRatios(std::vector<BenchRow>& rows)
{
  for (BenchRow& row : rows)
  {
    if (row.Method != "spt")
    {
      continue;
    }
    for (const BenchRow& limit : rows)
    {
      if (limit.Method == "spt-raster" && limit.Repetitions == row.Repetitions &&
        limit.Volumes == row.Volumes && limit.Cells == row.Cells && limit.Median > 0.0)
      {
        row.RasterRatio = row.Median / limit.Median;
      }
    }
  }
}

//------------------------------------------------------------------------------
void SetSpecializationRatios(std::vector<BenchRow>& rows)
{
  for (BenchRow& row : rows)
  {
    if (SpecializationsOfMethod(row.Method) < 0)
    {
      continue;
    }
    for (const BenchRow& specialized : rows)
    {
      if (specialized.Method == "spt" && specialized.Depth == row.Depth &&
        specialized.Estimator == row.Estimator &&
        specialized.Repetitions == row.Repetitions && specialized.Volumes == row.Volumes &&
        specialized.Cells == row.Cells && specialized.Median > 0.0)
      {
        char note[64];
        std::snprintf(note, sizeof(note), "%.2fx spt's time", row.Median / specialized.Median);
        row.Note = note;
      }
    }
  }
}

//------------------------------------------------------------------------------
bool MeasureProgressive(const BenchInput& input, const std::vector<float>& exact,
  const std::vector<double>& targets, std::vector<double>& milliseconds, std::vector<int>& reached,
  std::string& error)
{
  Setup setup;
  if (!Build(input, "spt", 0, 4, setup, error))
  {
    return false;
  }
  setup.Stochastic->ProgressiveRefinementOn();
  setup.Stochastic->SetMaximumRepetitionCount(4096);
  setup.Window->Render();                        // warm-up: uploads and shader compilation
  setup.Renderer->GetActiveCamera()->Modified(); // then start again from nothing
  milliseconds.assign(targets.size(), -1.0);
  reached.assign(targets.size(), 0);
  const int width = input.Scene->GetWidth(), height = input.Scene->GetHeight();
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
    const double rmse = CompareImages(image.data(), exact.data(), pixels).ColorRMSE(false);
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
