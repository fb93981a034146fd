// The EGL window (vtkHeadlessEGLRenderWindow) against the OSMesa one, and its
// error paths:
//   TestEGLWindow agree SCENE.json SIZE LR   the mapper (seed 1) renders the
//       scene to the same pixels through both windows in one process (on this
//       machine both are Mesa's llvmpipe, so only rounding may differ), and
//       the image is not empty;
//   TestEGLWindow bad-device      SPT_EGL_DEVICE (set by ctest) is beyond
//       EGL's devices: the factory names the problem and gives no window; a
//       window asked for that device directly reports an error and draws
//       nothing (no crash);
//   TestEGLWindow no-library      SPT_EGL_LIBRARY (set by ctest) cannot be
//       loaded: the same, and the default backend falls back to OSMesa.
#include "sptTestSupport.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkHeadlessEGLRenderWindow.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRenderer.h"
#include "vtkStochasticScene.h"
#include "vtkStochasticTetrahedraMapper.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
/// The scene as TestStochasticMapperScene renders it, captured as 8-bit RGB.
vtkSmartPointer<vtkImageData> RenderScene(
  vtkStochasticScene* scene, int repetitions, int backend, std::string* renderer)
{
  vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::Take(
    vtkOffscreenRenderWindowFactory::NewRenderWindow(backend));
  if (!window)
  {
    return nullptr;
  }
  vtkNew<vtkRenderer> view;
  double background[3];
  scene->GetBackground(background);
  view->SetBackground(background);
  vtkNew<vtkCamera> camera;
  scene->ConfigureCamera(camera);
  view->SetActiveCamera(camera);
  scene->AddSurfaceActors(view, vtkStochasticScene::OpaqueSurfaces);
  auto mapper =
    vtkSmartPointer<vtkStochasticTetrahedraMapper>::Take(vtkStochasticTetrahedraMapper::New());
  mapper->SetRepetitionCount(repetitions);
  mapper->SetSeed(1);
  scene->AddTranslucentSurfaceActors(mapper);
  auto volume = vtkSmartPointer<vtkVolume>::Take(
    scene->GetNumberOfVolumes() > 1 ? scene->NewMultiVolume(mapper) : scene->NewVolume(0, mapper));
  view->AddVolume(volume);
  window->SetSize(scene->GetWidth(), scene->GetHeight());
  window->AddRenderer(view);
  window->Render();
  *renderer = vtkOffscreenRenderWindowFactory::DescribeRenderer(window);
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff();
  capture->ShouldRerenderOff();
  capture->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(capture->GetOutput());
  return image;
}

int Agree(int argc, char* argv[])
{
  if (argc < 5)
  {
    std::cerr << "ERROR: usage: TestEGLWindow agree SCENE.json SIZE LR\n";
    return EXIT_FAILURE;
  }
  vtkNew<vtkStochasticScene> scene;
  if (!scene->ReadFile(argv[2]))
  {
    std::cerr << "ERROR: " << scene->GetErrorMessage() << "\n";
    return EXIT_FAILURE;
  }
  const int size = std::atoi(argv[3]);
  scene->SetSize(size, size * scene->GetHeight() / scene->GetWidth());
  const int repetitions = std::atoi(argv[4]);
  std::string osmesaRenderer, eglRenderer;
  vtkSmartPointer<vtkImageData> osmesa =
    RenderScene(scene, repetitions, vtkOffscreenRenderWindowFactory::OSMesa, &osmesaRenderer);
  vtkSmartPointer<vtkImageData> egl =
    RenderScene(scene, repetitions, vtkOffscreenRenderWindowFactory::EGL, &eglRenderer);
  if (!osmesa || !egl)
  {
    std::cerr << "ERROR: could not create both windows\n";
    return EXIT_FAILURE;
  }
  std::cout << "renderers: " << osmesaRenderer << " | " << eglRenderer << "\n";
  if (eglRenderer.compare(0, 4, "egl:") != 0)
  {
    std::cerr << "ERROR: the EGL backend did not give the EGL window\n";
    return EXIT_FAILURE;
  }
  auto* a = vtkUnsignedCharArray::SafeDownCast(osmesa->GetPointData()->GetScalars());
  auto* b = vtkUnsignedCharArray::SafeDownCast(egl->GetPointData()->GetScalars());
  if (!a || !b || a->GetNumberOfValues() != b->GetNumberOfValues())
  {
    std::cerr << "ERROR: the two images differ in size or type\n";
    return EXIT_FAILURE;
  }
  double sum = 0.0, brightness = 0.0;
  int largest = 0;
  vtkIdType differing = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    const int difference = std::abs(int(a->GetValue(i)) - int(b->GetValue(i)));
    sum += difference;
    largest = std::max(largest, difference);
    differing += difference > 0 ? 1 : 0;
    brightness += a->GetValue(i);
  }
  const double mean = sum / a->GetNumberOfValues();
  brightness /= a->GetNumberOfValues();
  std::cout << "mean |OSMesa - EGL| = " << mean << " (8-bit), max = " << largest
            << ", values that differ: " << differing << " of " << a->GetNumberOfValues()
            << ", mean brightness = " << brightness << "\n";
  // The same rasterizer and the same seed: the same image, up to one level of
  // rounding where a value lies on a rounding boundary.
  if (brightness < 1.0 || largest > 1 || mean > 0.01)
  {
    std::cerr << "ERROR: the OSMesa and EGL images differ (or are empty)\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

/// Collects the error events of the object it observes.
struct ErrorLog
{
  std::string Text;
  static void Collect(vtkObject*, unsigned long, void* self, void* message)
  {
    static_cast<ErrorLog*>(self)->Text += static_cast<const char*>(message);
  }
};

/// A window of the backend renders nothing, with an error containing expected.
bool WindowReports(const char* expected, spt::test::Expectations& checks)
{
  vtkNew<vtkHeadlessEGLRenderWindow> window;
  ErrorLog log;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(&ErrorLog::Collect);
  observer->SetClientData(&log);
  window->AddObserver(vtkCommand::ErrorEvent, observer);
  vtkNew<vtkRenderer> view;
  window->AddRenderer(view);
  window->SetSize(32, 32);
  window->Render(); // must not crash
  std::cout << "window's error: " << log.Text << "\n";
  checks(log.Text.find(expected) != std::string::npos,
    (std::string("the window's error to contain '") + expected + "'").c_str());
  checks(!window->GetMapped(), "the window to have no context");
  return true;
}

int BadDevice(spt::test::Expectations& checks)
{
  const char* index = std::getenv("SPT_EGL_DEVICE");
  if (!index)
  {
    std::cerr << "ERROR: set SPT_EGL_DEVICE to an index beyond EGL's devices\n";
    return EXIT_FAILURE;
  }
  const std::string problem =
    vtkOffscreenRenderWindowFactory::GetBackendProblem(vtkOffscreenRenderWindowFactory::EGL);
  std::cout << "factory's problem: " << problem << "\n";
  checks(problem.find(std::string("SPT_EGL_DEVICE=") + index) != std::string::npos &&
      problem.find("device(s)") != std::string::npos,
    "the factory to name SPT_EGL_DEVICE and the devices there are");
  WindowReports("asked for (SPT_EGL_DEVICE), but EGL has", checks);
  return checks.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

int NoLibrary(spt::test::Expectations& checks)
{
  const std::string problem =
    vtkOffscreenRenderWindowFactory::GetBackendProblem(vtkOffscreenRenderWindowFactory::EGL);
  std::cout << "factory's problem: " << problem << "\n";
  checks(problem.find("cannot load") != std::string::npos,
    "the factory to say that libEGL cannot be loaded");
  checks(
    vtkOffscreenRenderWindowFactory::GetDefaultBackend() == vtkOffscreenRenderWindowFactory::OSMesa,
    "the default backend to be OSMesa without libEGL");
  WindowReports("No EGL window: cannot load", checks);
  return checks.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
}

int TestEGLWindow(int argc, char* argv[])
{
  const std::string mode = argc > 1 ? argv[1] : "";
  spt::test::Expectations checks;
  if (mode == "agree")
  {
    return Agree(argc, argv);
  }
  if (mode == "bad-device")
  {
    return BadDevice(checks);
  }
  if (mode == "no-library")
  {
    return NoLibrary(checks);
  }
  std::cerr << "ERROR: usage: TestEGLWindow agree|bad-device|no-library ...\n";
  return EXIT_FAILURE;
}
