#include "sptOSMesaEntryPoints.h"

#include <GL/osmesa.h>

#include <dlfcn.h>
#include <link.h>

#include <algorithm>
#include <cstring>
#include <mutex>
#include <vector>

// glew.h must not be included here: it would declare glewInit with GLEW's
// attributes and pull in GL headers; the ABI is just `unsigned int (void)`.
namespace
{
constexpr unsigned int GlewOk = 0;
constexpr unsigned int GlewErrorNoGLXDisplay = 4; // GLEW_ERROR_NO_GLX_DISPLAY

using ProcAddressFunction = void (*(*)(const unsigned char*))();
using GlewInitFunction = unsigned int (*)();

// OSMesaGetCurrentContext() alone cannot tell: Mesa's GLX driver and OSMesa
// share libglapi, so while a GLX context is current it returns a non-null
// pointer too. Only contexts this process created through OSMesa count.
std::mutex RegistryMutex;
std::vector<OSMesaContext>& LiveContexts()
{
  static std::vector<OSMesaContext> contexts;
  return contexts;
}

// EGL contexts of vtkHeadlessEGLRenderWindow, with libEGL's functions.
struct EGLBridge
{
  std::vector<void*> Contexts;
  spt::EGLCurrentContextFunction CurrentContext = nullptr;
  spt::EGLProcAddressFunction ProcAddress = nullptr;
};
EGLBridge& LiveEGL()
{
  static EGLBridge bridge;
  return bridge;
}

/// eglGetProcAddress while a registered EGL context is current, else null.
spt::EGLProcAddressFunction CurrentEGLProcAddress()
{
  std::lock_guard<std::mutex> lock(RegistryMutex);
  const EGLBridge& bridge = LiveEGL();
  if (bridge.Contexts.empty() || !bridge.CurrentContext)
  {
    return nullptr;
  }
  void* current = bridge.CurrentContext();
  const bool ours = current &&
    std::find(bridge.Contexts.begin(), bridge.Contexts.end(), current) != bridge.Contexts.end();
  return ours ? bridge.ProcAddress : nullptr;
}

bool OSMesaContextIsCurrent()
{
  const OSMesaContext current = OSMesaGetCurrentContext();
  if (!current)
  {
    return false;
  }
  std::lock_guard<std::mutex> lock(RegistryMutex);
  const auto& contexts = LiveContexts();
  return std::find(contexts.begin(), contexts.end(), current) != contexts.end();
}

/// Position of the first loaded object whose path contains name in the
/// dynamic linker's list (load order), or -1.
int LoadPosition(const char* name)
{
  struct Search
  {
    const char* Name;
    int Index;
    int Found;
  } search{ name, 0, -1 };
  dl_iterate_phdr(
    [](dl_phdr_info* info, size_t, void* data) -> int {
      auto* s = static_cast<Search*>(data);
      if (info->dlpi_name && std::strstr(info->dlpi_name, s->Name))
      {
        s->Found = s->Index;
        return 1;
      }
      ++s->Index;
      return 0;
    },
    &search);
  return search.Found;
}

template <typename Function>
Function NextDefinition(const char* name)
{
  return reinterpret_cast<Function>(dlsym(RTLD_NEXT, name));
}

void* NoCurrentDisplay()
{
  return nullptr;
}

void (*LookUp(const char* interposed, const unsigned char* name))()
{
  // GLX's own functions come from GLX: GLVND's eglGetProcAddress answers any
  // "gl..." name with a GL dispatch stub. But while an EGL context is current
  // GLVND's glXGetCurrentDisplay does not return null, and GLEW would then
  // query GLX on it (a crash): it gets a function that says "no display".
  const bool glxFunction = std::strncmp(reinterpret_cast<const char*>(name), "glX", 3) == 0;
  spt::EGLProcAddressFunction egl = CurrentEGLProcAddress();
  if (egl && glxFunction &&
    std::strcmp(reinterpret_cast<const char*>(name), "glXGetCurrentDisplay") == 0)
  {
    return reinterpret_cast<void (*)()>(&NoCurrentDisplay);
  }
  if (egl && !glxFunction)
  {
    return egl(reinterpret_cast<const char*>(name));
  }
  if (OSMesaContextIsCurrent())
  {
    return reinterpret_cast<void (*)()>(
      OSMesaGetProcAddress(reinterpret_cast<const char*>(name)));
  }
  auto next = NextDefinition<ProcAddressFunction>(interposed);
  return next ? next(name) : nullptr;
}
} // namespace

extern "C"
{
  __attribute__((visibility("default"))) void (*glXGetProcAddressARB(const unsigned char* name))()
  {
    return LookUp("glXGetProcAddressARB", name);
  }

  __attribute__((visibility("default"))) void (*glXGetProcAddress(const unsigned char* name))()
  {
    return LookUp("glXGetProcAddress", name);
  }

  __attribute__((visibility("default"))) unsigned int glewInit()
  {
    static const GlewInitFunction realGlewInit = NextDefinition<GlewInitFunction>("glewInit");
    if (!realGlewInit)
    {
      return GlewErrorNoGLXDisplay;
    }
    const unsigned int status = realGlewInit();
    // GLEW initializes the GL core and extensions first and the GLX part last;
    // on an OSMesa context only the GLX part can fail, and VTK needs none of it.
    if (status == GlewErrorNoGLXDisplay &&
      (CurrentEGLProcAddress() != nullptr || OSMesaContextIsCurrent()))
    {
      return GlewOk;
    }
    return status;
  }
}

namespace spt
{
void RegisterOSMesaContext(void* context)
{
  std::lock_guard<std::mutex> lock(RegistryMutex);
  LiveContexts().push_back(static_cast<OSMesaContext>(context));
}

void UnregisterOSMesaContext(void* context)
{
  std::lock_guard<std::mutex> lock(RegistryMutex);
  auto& contexts = LiveContexts();
  contexts.erase(std::remove(contexts.begin(), contexts.end(), static_cast<OSMesaContext>(context)),
    contexts.end());
}

void RegisterEGLContext(
  void* context, EGLCurrentContextFunction currentContext, EGLProcAddressFunction procAddress)
{
  std::lock_guard<std::mutex> lock(RegistryMutex);
  EGLBridge& bridge = LiveEGL();
  bridge.CurrentContext = currentContext;
  bridge.ProcAddress = procAddress;
  bridge.Contexts.push_back(context);
}

void UnregisterEGLContext(void* context)
{
  std::lock_guard<std::mutex> lock(RegistryMutex);
  auto& contexts = LiveEGL().Contexts;
  contexts.erase(std::remove(contexts.begin(), contexts.end(), context), contexts.end());
}

const char* CheckGlewInterposed()
{
  const int vtkOpenGL = LoadPosition("libvtkRenderingOpenGL2");
  const int headless = LoadPosition("libsptRenderingHeadless");
  if (vtkOpenGL >= 0 && headless >= 0 && vtkOpenGL < headless)
  {
    return "VTK's OpenGL library (libvtkRenderingOpenGL2) was loaded before "
           "sptRenderingHeadless, so GLEW cannot reach the EGL context. In Python, import "
           "vtkspt before vtk or any vtkmodules rendering module; in C++, link "
           "SPT::RenderingHeadless before VTK's rendering libraries.";
  }
  if (dlsym(RTLD_DEFAULT, "glewInit") != reinterpret_cast<void*>(&glewInit))
  {
    return "glewInit resolves to libGLEW before sptRenderingHeadless: link "
           "SPT::RenderingHeadless directly into the executable.";
  }
  return "";
}

const char* CheckOSMesaEntryPoints()
{
  void* osmesa = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_NOLOAD);
  if (!osmesa)
  {
    osmesa = dlopen("libOSMesa.so", RTLD_NOW | RTLD_NOLOAD);
  }
  if (!osmesa)
  {
    return "libOSMesa is not loaded in this process (in Python: vtkspt loads it on "
           "import when DISPLAY is unset or SPT_RENDER_WINDOW=osmesa).";
  }
  const bool coreFromOSMesa = dlsym(RTLD_DEFAULT, "glClear") == dlsym(osmesa, "glClear");
  const bool glewInterposed =
    dlsym(RTLD_DEFAULT, "glewInit") == reinterpret_cast<void*>(&glewInit);
  dlclose(osmesa);
  // A library's symbols are bound when it is loaded (Python loads extension
  // modules with RTLD_NOW), so VTK's OpenGL library must come after this one:
  // loaded before, its glewInit and gl* calls already go to GLEW and GLVND.
  const int vtkOpenGL = LoadPosition("libvtkRenderingOpenGL2");
  const int headless = LoadPosition("libsptRenderingHeadless");
  if (vtkOpenGL >= 0 && headless >= 0 && vtkOpenGL < headless)
  {
    return "VTK's OpenGL library (libvtkRenderingOpenGL2) was loaded before "
           "sptRenderingHeadless, so its GL calls are already bound to libOpenGL and "
           "GLEW and cannot reach OSMesa. In Python, import vtkspt before vtk or any "
           "vtkmodules rendering module, with no DISPLAY or SPT_RENDER_WINDOW=osmesa "
           "(or use SPT_RENDER_WINDOW=glx with an X server); in C++, link "
           "SPT::RenderingHeadless before VTK's rendering libraries.";
  }
  if (!coreFromOSMesa)
  {
    return "core GL symbols resolve to libOpenGL/libGL, not libOSMesa: link "
           "SPT::RenderingHeadless (and so libOSMesa) before VTK's rendering "
           "libraries, or select the GLX window (SPT_RENDER_WINDOW=glx).";
  }
  if (!glewInterposed)
  {
    return "glewInit resolves to libGLEW before sptRenderingHeadless: link "
           "SPT::RenderingHeadless directly into the executable.";
  }
  return "";
}
} // namespace spt
