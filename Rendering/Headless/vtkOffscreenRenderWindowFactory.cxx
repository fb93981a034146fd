#include "vtkOffscreenRenderWindowFactory.h"

#include "sptEGLLibrary.h"
#include "sptOSMesaEntryPoints.h"
#include "vtkHeadlessEGLRenderWindow.h"
#include "vtkOSMesaRenderWindow.h"

#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"
#include "vtkRenderingOpenGLConfigure.h" // VTK_OPENGL_HAS_OSMESA, VTK_OPENGL_HAS_EGL
#include "vtkVersionMacros.h"            // VTK_SOURCE_VERSION

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkOffscreenRenderWindowFactory);

namespace
{
constexpr int UnknownBackend = -2;

vtkRenderWindow* NewVTKOffscreenWindow()
{
  vtkRenderWindow* window = vtkRenderWindow::New();
  window->SetOffScreenRendering(1);
  return window;
}

#if !defined(VTK_OPENGL_HAS_OSMESA) && !defined(VTK_OPENGL_HAS_EGL)
vtkObject* NewOSMesaRenderWindowObject()
{
  return vtkOSMesaRenderWindow::New();
}

vtkObject* NewEGLRenderWindowObject()
{
  return vtkHeadlessEGLRenderWindow::New();
}

/// Answers vtkRenderWindow::New() with the OSMesa or the EGL window.
class HeadlessWindowObjectFactory : public vtkObjectFactory
{
public:
  static HeadlessWindowObjectFactory* New(bool egl)
  {
    auto* factory = new HeadlessWindowObjectFactory(egl);
    factory->InitializeObjectBase();
    return factory;
  }
  const char* GetVTKSourceVersion() override { return VTK_SOURCE_VERSION; }
  const char* GetDescription() override
  {
    return this->UsesEGL
      ? "StochasticTetra: vtkRenderWindow is vtkHeadlessEGLRenderWindow (no X server)"
      : "StochasticTetra: vtkRenderWindow is vtkOSMesaRenderWindow (no X server)";
  }
  const char* ClassName() const { return this->UsesEGL ? "vtkHeadlessEGLRenderWindow"
                                                       : "vtkOSMesaRenderWindow"; }

protected:
  explicit HeadlessWindowObjectFactory(bool egl)
    : UsesEGL(egl)
  {
    if (egl)
    {
      this->RegisterOverride("vtkRenderWindow", "vtkHeadlessEGLRenderWindow",
        "EGL render window without an X server", 1, NewEGLRenderWindowObject);
    }
    else
    {
      this->RegisterOverride("vtkRenderWindow", "vtkOSMesaRenderWindow",
        "OSMesa render window without an X server", 1, NewOSMesaRenderWindowObject);
    }
  }

private:
  bool UsesEGL;
};
#endif

/// Why the EGL backend cannot work in this process, or "" (device-level
/// problems are known here; a context that cannot be had is reported when
/// the window initializes).
std::string EGLBackendProblem()
{
  std::string problem;
  if (!spt::LoadEGL(&problem))
  {
    return problem + ".";
  }
  std::vector<spt::EGLDeviceDescription> devices;
  if (!spt::ListEGLDevices(&devices, &problem))
  {
    return ""; // only the default display can be had: the window says whether it works
  }
  if (devices.empty())
  {
    return "EGL lists no device (no GPU driver's EGL, and no Mesa libegl-mesa0 for the "
           "software one).";
  }
  const char* index = std::getenv("SPT_EGL_DEVICE");
  if (index && *index)
  {
    char* end = nullptr;
    const long value = std::strtol(index, &end, 10);
    if (*end != '\0' || value < 0)
    {
      return std::string("SPT_EGL_DEVICE='") + index + "' is not a device index (0, 1, ...).";
    }
    if (value >= static_cast<long>(devices.size()))
    {
      std::string list;
      for (size_t i = 0; i < devices.size(); ++i)
      {
        list += (i ? ", " : "") + std::to_string(i) + ": " + spt::DescribeEGLDevice(devices[i]);
      }
      return std::string("SPT_EGL_DEVICE=") + index + ", but EGL has " +
        std::to_string(devices.size()) + " device(s) (" + list + ").";
    }
  }
  return spt::CheckGlewInterposed();
}

/// Whether core GL symbols (glClear, ...) resolve to libOSMesa in this process.
bool CoreGLFromOSMesa()
{
  Dl_info where{};
  void* symbol = dlsym(RTLD_DEFAULT, "glClear");
  return symbol && dladdr(symbol, &where) && where.dli_fname &&
    std::strstr(where.dli_fname, "libOSMesa");
}

bool RenderWindowOverridden = false;

/// One sample per pixel, at its centre: images then align pixel for pixel
/// with the reference renderer's rays (multisampling blends edge pixels).
vtkRenderWindow* SingleSampled(vtkRenderWindow* window)
{
  if (window)
  {
    window->SetMultiSamples(0);
  }
  return window;
}
}

//------------------------------------------------------------------------------
int vtkOffscreenRenderWindowFactory::GetBackendFromEnvironment()
{
  const char* name = std::getenv("SPT_RENDER_WINDOW");
  if (!name || !*name)
  {
    return GetDefaultBackend();
  }
  if (std::strcmp(name, "osmesa") == 0)
  {
    return OSMesa;
  }
  if (std::strcmp(name, "glx") == 0)
  {
    return GLX;
  }
  if (std::strcmp(name, "egl") == 0)
  {
    return EGL;
  }
  return UnknownBackend;
}

//------------------------------------------------------------------------------
int vtkOffscreenRenderWindowFactory::GetDefaultBackend()
{
  static std::once_flag once;
  static int backend = OSMesa;
  std::call_once(once, [] {
    const int device = spt::FindHardwareEGLDevice();
    if (device < 0 || spt::CheckGlewInterposed()[0] != '\0')
    {
      return;
    }
    if (const char* index = std::getenv("SPT_EGL_DEVICE"))
    {
      if (*index && std::strtol(index, nullptr, 10) != device)
      {
        return; // a chosen device: SPT_RENDER_WINDOW=egl says so explicitly
      }
    }
    // libOSMesa's gl* dispatch through Mesa's libglapi, which only Mesa's own
    // EGL driver (AMD, Intel, ... through DRM) sets; a vendor driver such as
    // NVIDIA's would get none of VTK's direct GL calls.
    if (CoreGLFromOSMesa())
    {
      const std::string vendor = spt::QueryEGLDeviceVendor(device);
      if (vendor.find("Mesa") == std::string::npos)
      {
        vtkGenericWarningMacro("EGL has a GPU (device "
          << device << ", " << (vendor.empty() ? "vendor unknown" : vendor)
          << "), but this process binds core GL calls to libOSMesa, which cannot reach its "
             "driver: rendering with OSMesa on the CPU. For the GPU, start the program with "
             "LD_PRELOAD=libOpenGL.so.0 (in Python: SPT_RENDER_WINDOW=egl), or run the "
             "benchmark bundle (docs/headless-egl.md).");
        return;
      }
    }
    backend = EGL;
  });
  return backend;
}

//------------------------------------------------------------------------------
const char* vtkOffscreenRenderWindowFactory::GetBackendName(int backend)
{
  switch (backend)
  {
    case OSMesa:
      return "osmesa";
    case GLX:
      return "glx";
    case EGL:
      return "egl";
    default:
      return "unknown";
  }
}

//------------------------------------------------------------------------------
const char* vtkOffscreenRenderWindowFactory::GetBackendProblem(int backend)
{
  if (backend == FromEnvironment)
  {
    backend = GetBackendFromEnvironment();
  }
  switch (backend)
  {
    case OSMesa:
#if defined(VTK_OPENGL_HAS_OSMESA) || defined(VTK_OPENGL_HAS_EGL)
      return ""; // VTK's own headless window
#else
      return spt::CheckOSMesaEntryPoints();
#endif
    case GLX:
    {
      const char* display = std::getenv("DISPLAY");
      return display && *display ? ""
                                 : "SPT_RENDER_WINDOW=glx needs an X server, but DISPLAY is not "
                                   "set (run under xvfb-run, or use SPT_RENDER_WINDOW=osmesa).";
    }
    case EGL:
    {
#if defined(VTK_OPENGL_HAS_OSMESA) || defined(VTK_OPENGL_HAS_EGL)
      return ""; // VTK's own headless window
#else
      static std::string problem;
      problem = EGLBackendProblem();
      return problem.c_str();
#endif
    }
    default:
      return "Unknown SPT_RENDER_WINDOW value: use egl, osmesa or glx.";
  }
}

//------------------------------------------------------------------------------
vtkRenderWindow* vtkOffscreenRenderWindowFactory::NewRenderWindow(int backend)
{
  if (backend == FromEnvironment)
  {
    backend = GetBackendFromEnvironment();
  }
  const char* problem = GetBackendProblem(backend);
  if (problem[0] != '\0')
  {
    vtkNew<vtkOffscreenRenderWindowFactory> reporter;
    const char* name = std::getenv("SPT_RENDER_WINDOW");
    vtkErrorWithObjectMacro(reporter, "No " << GetBackendName(backend) << " window"
      << (backend < 0 && name ? std::string(" (SPT_RENDER_WINDOW='") + name + "')" : "") << ": "
      << problem);
    return nullptr;
  }
#if defined(VTK_OPENGL_HAS_OSMESA) || defined(VTK_OPENGL_HAS_EGL)
  // VTK has a headless window of its own; the factory returns it.
  return SingleSampled(NewVTKOffscreenWindow());
#else
  if (backend == EGL)
  {
    return SingleSampled(vtkHeadlessEGLRenderWindow::New());
  }
  return SingleSampled(
    backend == OSMesa ? vtkOSMesaRenderWindow::New() : NewVTKOffscreenWindow());
#endif
}

//------------------------------------------------------------------------------
bool vtkOffscreenRenderWindowFactory::OverrideRenderWindow(int backend)
{
  if (RenderWindowOverridden)
  {
    return true;
  }
  vtkNew<vtkOffscreenRenderWindowFactory> reporter;
#if defined(VTK_OPENGL_HAS_OSMESA) || defined(VTK_OPENGL_HAS_EGL)
  vtkErrorWithObjectMacro(reporter, "VTK has a headless render window of its own; use it.");
  return false;
#else
  if (backend == FromEnvironment)
  {
    backend = GetBackendFromEnvironment();
  }
  if (backend != OSMesa && backend != EGL)
  {
    vtkErrorWithObjectMacro(reporter, "vtkRenderWindow can be overridden only by the osmesa or "
                                      "the egl window, not "
        << GetBackendName(backend) << ".");
    return false;
  }
  const char* problem = GetBackendProblem(backend);
  if (problem[0] != '\0')
  {
    vtkErrorWithObjectMacro(reporter, "vtkRenderWindow cannot be the " << GetBackendName(backend)
                                                                       << " window: " << problem);
    return false;
  }
  // Factories answer in registration order and VTK's OpenGL factory (the X
  // window) is registered first: switch its vtkRenderWindow override off.
  vtkObjectFactory::SetAllEnableFlags(0, "vtkRenderWindow");
  auto* factory = HeadlessWindowObjectFactory::New(backend == EGL);
  vtkObjectFactory::RegisterFactory(factory);
  vtkObjectFactory::SetAllEnableFlags(1, "vtkRenderWindow", factory->ClassName());
  factory->Delete();
  RenderWindowOverridden = true;
  return true;
#endif
}

//------------------------------------------------------------------------------
std::string vtkOffscreenRenderWindowFactory::DescribeRenderer(vtkRenderWindow* window)
{
  if (!window)
  {
    static std::once_flag once;
    static std::string description = "unknown";
    std::call_once(once, [] {
      vtkRenderWindow* probe = NewRenderWindow();
      if (probe)
      {
        probe->SetSize(16, 16);
        probe->Render();
        description = DescribeRenderer(probe);
        probe->Delete();
      }
    });
    return description;
  }
  std::string backend = "glx";
  const bool ours =
    vtkHeadlessEGLRenderWindow::SafeDownCast(window) || vtkOSMesaRenderWindow::SafeDownCast(window);
  if (ours && !window->GetMapped())
  {
    return "unknown (the window has no context)";
  }
  if (vtkHeadlessEGLRenderWindow::SafeDownCast(window))
  {
    backend = "egl";
  }
  else if (vtkOSMesaRenderWindow::SafeDownCast(window))
  {
    backend = "osmesa";
  }
  else if (std::strcmp(window->GetClassName(), "vtkXOpenGLRenderWindow") != 0)
  {
    backend = window->GetClassName();
  }
  // "OpenGL renderer string:  NAME" is a line of VTK's capability report.
  const char* report = window->ReportCapabilities();
  const char* key = "OpenGL renderer string:";
  const char* at = report ? std::strstr(report, key) : nullptr;
  if (!at)
  {
    return backend + ": unknown";
  }
  at += std::strlen(key);
  while (*at == ' ')
  {
    ++at;
  }
  return backend + ": " + std::string(at, std::strcspn(at, "\n"));
}

//------------------------------------------------------------------------------
bool vtkOffscreenRenderWindowFactory::IsRenderWindowOverridden()
{
  return RenderWindowOverridden;
}

//------------------------------------------------------------------------------
void vtkOffscreenRenderWindowFactory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Backend from environment: " << GetBackendName(GetBackendFromEnvironment())
     << "\n";
  os << indent << "vtkRenderWindow overridden: " << (RenderWindowOverridden ? "yes" : "no")
     << "\n";
}
