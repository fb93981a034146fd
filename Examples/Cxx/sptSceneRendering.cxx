#include "sptSceneRendering.h"

#include "sptImageFiles.h"

#include "vtkExactTetrahedraMapper.h"
#include "vtkOffscreenRenderWindowFactory.h"
#include "vtkStochasticReferenceRenderer.h"
#include "vtkStochasticScene.h"
#include "vtkStochasticTetrahedraMapper.h"
#include "vtkTetrahedraVolumeMapper.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProjectedTetrahedraMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTimerLog.h"
#include "vtkMatrix4x4.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"
#include "vtkVolume.h"
#include "vtkVolumeCollection.h"
#include "vtkActorCollection.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <unistd.h>

namespace spt
{
namespace
{
/// Keeps the last error an object reported (an observer silences VTK's own
/// print), so the tool can say what went wrong in its one error line.
struct ErrorFlag
{
  bool Raised = false;
  std::string Message;
  static void Raise(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ErrorFlag*>(clientData);
    self->Raised = true;
    std::string text = callData ? static_cast<const char*>(callData) : "";
    // vtkErrorMacro's text is "ERROR: In file, line N\nClass (address): message".
    const std::size_t colon = text.find("): ");
    self->Message = colon == std::string::npos ? text : text.substr(colon + 3);
    while (!self->Message.empty() && (self->Message.back() == '\n' || self->Message.back() == ' '))
    {
      self->Message.pop_back();
    }
  }
};

/// Counts the window's renders (its EndEvent), whoever asks for them: a
/// capture that renders again shows in the count the tool prints.
void CountRender(vtkObject*, unsigned long, void* clientData, void*)
{
  ++*static_cast<int*>(clientData);
}

void PrintProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  const double progress = *static_cast<double*>(callData);
  std::fprintf(stderr, "\r%s: %3d%%", static_cast<const char*>(clientData), int(100 * progress));
  if (progress >= 1.0)
  {
    std::fprintf(stderr, "\n");
  }
}

bool RenderReference(vtkStochasticScene* scene, const RenderOptions& options,
  RenderedImage& image, std::string& error)
{
  vtkNew<vtkStochasticReferenceRenderer> reference;
  ConfigureReference(scene, reference);
  reference->SetTolerance(options.Tolerance);
  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(PrintProgress);
  progress->SetClientData(const_cast<char*>("reference"));
  // A progress line for people at a terminal; logs stay clean.
  if (options.Progress && isatty(fileno(stderr)))
  {
    reference->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  ErrorFlag errors;
  vtkNew<vtkCallbackCommand> errorObserver;
  errorObserver->SetCallback(ErrorFlag::Raise);
  errorObserver->SetClientData(&errors);
  reference->AddObserver(vtkCommand::ErrorEvent, errorObserver);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  reference->Update();
  timer->StopTimer();
  image.Seconds = timer->GetElapsedTime();
  vtkImageData* output = reference->GetOutput();
  if (errors.Raised || !output || !output->GetPointData()->GetArray("RGBA"))
  {
    error = "reference: " + (errors.Message.empty() ? std::string("failed") : errors.Message);
    return false;
  }
  image.RGBA = vtkSmartPointer<vtkImageData>::New();
  image.RGBA->ShallowCopy(output);
  return true;
}


/**
 * The --raw image of the stochastic mapper, in float: the mean of the
 * repetitions (premultiplied, alpha = coverage) over what lies behind; the
 * same for the exact CPU mapper's image. With
 * no surfaces that is the exact background colour; with surfaces, the scene
 * rendered again without the volumes (8-bit, so exact only for colours that
 * are multiples of 1/255).
 */
bool ComposeStochasticImage(vtkRenderWindow* window, vtkRenderer* renderer, RenderedImage& image,
  const double background[3], std::string& error)
{
  vtkNew<vtkImageData> mean;
  vtkVolume* volume = vtkVolume::SafeDownCast(renderer->GetVolumes()->GetItemAsObject(0));
  auto* mapper = volume ? vtkTetrahedraVolumeMapper::SafeDownCast(volume->GetMapper()) : nullptr;
  if (!(mapper && mapper->GetLastImage(mean)))
  {
    error = "the mapper produced no float image";
    return false;
  }
  auto* behind = vtkFloatArray::SafeDownCast(image.RGBA->GetPointData()->GetScalars());
  const bool surfaces = renderer->GetActors()->GetNumberOfItems() > 0;
  if (surfaces)
  {
    for (int i = 0; i < renderer->GetVolumes()->GetNumberOfItems(); ++i)
    {
      vtkVolume::SafeDownCast(renderer->GetVolumes()->GetItemAsObject(i))->VisibilityOff();
    }
    window->Render();
    window->GetRGBAPixelData(0, 0, window->GetSize()[0] - 1, window->GetSize()[1] - 1, 0, behind);
  }
  auto* particles = vtkFloatArray::SafeDownCast(mean->GetPointData()->GetScalars());
  for (vtkIdType p = 0; p < behind->GetNumberOfTuples(); ++p)
  {
    float* out = behind->GetPointer(4 * p);
    const float* in = particles->GetPointer(4 * p);
    for (int c = 0; c < 3; ++c)
    {
      const double under = surfaces ? out[c] : background[c];
      out[c] = static_cast<float>(in[c] + (1.0 - in[3]) * under);
    }
    out[3] = in[3];
  }
  return true;
}

bool RenderOnGPU(vtkStochasticScene* scene, const RenderOptions& options, RenderedImage& image,
  std::string& error)
{
  vtkSmartPointer<vtkRenderWindow> window =
    vtkSmartPointer<vtkRenderWindow>::Take(vtkOffscreenRenderWindowFactory::NewRenderWindow());
  if (!window)
  {
    error = "no offscreen render window (see the error above)";
    return false;
  }
  const int width = scene->GetWidth(), height = scene->GetHeight();
  window->SetSize(width, height);
  window->SetAlphaBitPlanes(1);
  vtkNew<vtkRenderer> renderer;
  double background[3];
  scene->GetBackground(background);
  renderer->SetBackground(background);
  renderer->SetBackgroundAlpha(0.0);
  window->AddRenderer(renderer);
  vtkNew<vtkCallbackCommand> renderCounter;
  renderCounter->SetCallback(CountRender);
  renderCounter->SetClientData(&image.WindowRenders);
  window->AddObserver(vtkCommand::EndEvent, renderCounter);
  vtkNew<vtkCamera> camera;
  scene->ConfigureCamera(camera);
  renderer->SetActiveCamera(camera);

  // Opaque surfaces in the renderer for every method. Translucent ones: in
  // the renderer for vtk-pt (VTK's own translucent pass: depth peeling),
  // in the stochastic mapper's buffer for spt (below).
  const bool stochastic = options.Method != Method::ProjectedTetrahedra;
  scene->AddSurfaceActors(renderer,
    stochastic ? vtkStochasticScene::OpaqueSurfaces : vtkStochasticScene::AllSurfaces);
  if (!stochastic)
  {
    renderer->SetUseDepthPeeling(1);
    renderer->SetMaximumNumberOfPeels(16);
    renderer->SetOcclusionRatio(0.0);
  }

  ErrorFlag errors;
  vtkNew<vtkCallbackCommand> errorObserver;
  errorObserver->SetCallback(ErrorFlag::Raise);
  errorObserver->SetClientData(&errors);
  if (options.Method == Method::ProjectedTetrahedra)
  {
    // What a VTK user does: one vtkVolume per grid, composited per prop.
    for (int v = 0; v < scene->GetNumberOfVolumes(); ++v)
    {
      vtkNew<vtkProjectedTetrahedraMapper> mapper;
      mapper->AddObserver(vtkCommand::ErrorEvent, errorObserver);
      auto volume = vtkSmartPointer<vtkVolume>::Take(scene->NewVolume(v, mapper));
      renderer->AddVolume(volume);
    }
  }
  else if (options.Method == Method::ExactCPU)
  {
    vtkNew<vtkExactTetrahedraMapper> mapper;
    mapper->AddObserver(vtkCommand::ErrorEvent, errorObserver);
    // Several volumes share one mapper, as for spt.
    auto volume = vtkSmartPointer<vtkVolume>::Take(scene->GetNumberOfVolumes() > 1
        ? scene->NewMultiVolume(mapper)
        : scene->NewVolume(0, mapper));
    if (!volume)
    {
      error = "cpu-exact: the scene's volumes cannot share one mapper";
      return false;
    }
    renderer->AddVolume(volume);
  }
  else
  {
    auto mapper =
      vtkSmartPointer<vtkStochasticTetrahedraMapper>::Take(vtkStochasticTetrahedraMapper::New());
    if (!mapper)
    {
      error = "no OpenGL implementation of vtkStochasticTetrahedraMapper is loaded";
      return false;
    }
    mapper->SetRepetitionCount(options.Repetitions);
    mapper->SetDepthMode(options.DepthMode);
    if (options.Estimator >= 0)
    {
      mapper->SetEstimator(options.Estimator);
    }
    mapper->SetSeed(options.Seed);
    mapper->AddObserver(vtkCommand::ErrorEvent, errorObserver);
    scene->AddTranslucentSurfaceActors(mapper);
    // Several volumes share one mapper and one stochastic buffer.
    auto volume = vtkSmartPointer<vtkVolume>::Take(scene->GetNumberOfVolumes() > 1
        ? scene->NewMultiVolume(mapper)
        : scene->NewVolume(0, mapper));
    if (!volume)
    {
      error = "spt: the scene's volumes cannot share one mapper";
      return false;
    }
    renderer->AddVolume(volume);
  }

  if (options.Method == Method::ProjectedTetrahedra)
  {
    // VTK 9.1's projected tetrahedra draw nothing in the first render of a
    // fresh window (seen under OSMesa and GLX): a warm-up frame first.
    window->Render();
  }
  window->Render();
  if (errors.Raised)
  {
    error = std::string(MethodName(options.Method)) + ": " + errors.Message;
    return false;
  }

  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff();
  // The frame just rendered: by default the filter renders the window again,
  // which for spt is a second full set of repetitions the user waits for.
  capture->ShouldRerenderOff();
  capture->SetInputBufferTypeToRGB();
  capture->Update();
  image.Bytes = vtkSmartPointer<vtkImageData>::New();
  image.Bytes->DeepCopy(capture->GetOutput());
  if (!options.FloatImage)
  {
    return true;
  }

  vtkNew<vtkFloatArray> pixels;
  window->GetRGBAPixelData(0, 0, width - 1, height - 1, 0, pixels);
  pixels->SetName("RGBA");
  image.RGBA = vtkSmartPointer<vtkImageData>::New();
  image.RGBA->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  image.RGBA->GetPointData()->SetScalars(pixels);
  if (options.Method == Method::Stochastic || options.Method == Method::ExactCPU)
  {
    return ComposeStochasticImage(window, renderer, image, background, error);
  }
  return true;
}
}

//------------------------------------------------------------------------------
void ConfigureReference(vtkStochasticScene* scene, vtkStochasticReferenceRenderer* reference,
  int only)
{
  for (int v = 0; v < scene->GetNumberOfVolumes(); ++v)
  {
    if (only < 0 || only == v)
    {
      const int index = reference->AddVolume(scene->GetVolumeGrid(v),
        scene->GetVolumeArrayName(v), scene->GetVolumeAssociation(v),
        scene->GetVolumeComponent(v), scene->GetVolumeProperty(v), scene->GetVolumeMatrix(v));
      reference->SetVolumeClippingPlanes(index, scene->GetClippingPlanes());
      reference->SetVolumePointNormals(index, scene->GetVolumePointNormals(v));
    }
  }
  for (int s = 0; s < scene->GetNumberOfSurfaces(); ++s)
  {
    double color[3];
    scene->GetSurfaceColor(s, color);
    reference->AddSurface(
      scene->GetSurface(s), color[0], color[1], color[2], scene->GetSurfaceOpacity(s), nullptr);
  }
  vtkNew<vtkCamera> camera;
  scene->ConfigureCamera(camera);
  reference->SetCamera(camera);
  reference->SetSize(scene->GetWidth(), scene->GetHeight());
  double background[3];
  scene->GetBackground(background);
  reference->SetBackground(background);
}

//------------------------------------------------------------------------------
bool ParseMethod(const std::string& name, Method& method)
{
  if (name == "reference")
  {
    method = Method::Reference;
  }
  else if (name == "spt")
  {
    method = Method::Stochastic;
  }
  else if (name == "vtk-pt")
  {
    method = Method::ProjectedTetrahedra;
  }
  else if (name == "cpu-exact")
  {
    method = Method::ExactCPU;
  }
  else
  {
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
std::string EstimatorNames()
{
  std::string names;
  for (int e = 0; e < vtkStochasticTetrahedraMapper::NumberOfEstimators; ++e)
  {
    names += std::string(e ? ", " : "") + vtkStochasticTetrahedraMapper::GetEstimatorName(e);
  }
  return names;
}

//------------------------------------------------------------------------------
bool ParseDepthMode(const std::string& name, int& mode)
{
  const char* names[] = { "sampled", "front", "middle", "back" };
  for (int m = 0; m < 4; ++m)
  {
    if (name == names[m])
    {
      mode = m;
      return true;
    }
  }
  if (name == "exact") // the depth mode's old name
  {
    std::fprintf(stderr, "warning: depth mode \"exact\" is deprecated; it is called \"sampled\" now.\n");
    mode = 0;
    return true;
  }
  return false;
}

//------------------------------------------------------------------------------
const char* MethodName(Method method)
{
  switch (method)
  {
    case Method::Reference:
      return "reference";
    case Method::Stochastic:
      return "spt";
    case Method::ExactCPU:
      return "cpu-exact";
    default:
      return "vtk-pt";
  }
}

//------------------------------------------------------------------------------
bool RenderScene(
  vtkStochasticScene* scene, const RenderOptions& options, RenderedImage& image, std::string& error)
{
  if (options.Method == Method::Reference)
  {
    return RenderReference(scene, options, image, error);
  }
  // Timed from outside: the window's creation and destruction (context,
  // uploads, releasing them) are part of what the user waits for.
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  const bool rendered = RenderOnGPU(scene, options, image, error);
  timer->StopTimer();
  image.Seconds = timer->GetElapsedTime();
  return rendered;
}

//------------------------------------------------------------------------------
bool WritePNG(const RenderedImage& image, const std::string& path, std::string& error)
{
  if (!image.Bytes)
  {
    return WritePNGFromFloat(image.RGBA, path, error);
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image.Bytes);
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    error = "could not write " + path;
    return false;
  }
  return true;
}
}
