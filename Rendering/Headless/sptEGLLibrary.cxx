#include "sptEGLLibrary.h"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <mutex>

namespace spt
{
namespace
{
template <typename Function>
bool Resolve(void* library, const char* name, Function* function)
{
  *function = reinterpret_cast<Function>(dlsym(library, name));
  return *function != nullptr;
}

template <typename Function>
void ResolveExtension(const EGLFunctions& egl, const char* name, Function* function)
{
  *function = reinterpret_cast<Function>(egl.GetProcAddress(name));
}

bool HasWord(const char* list, const char* word)
{
  if (!list)
  {
    return false;
  }
  const size_t length = std::strlen(word);
  for (const char* at = std::strstr(list, word); at; at = std::strstr(at + 1, word))
  {
    const bool starts = at == list || at[-1] == ' ';
    const bool ends = at[length] == '\0' || at[length] == ' ';
    if (starts && ends)
    {
      return true;
    }
  }
  return false;
}
}

//------------------------------------------------------------------------------
const EGLFunctions* LoadEGL(std::string* problem)
{
  static std::once_flag once;
  static EGLFunctions functions;
  static bool loaded = false;
  static std::string failure;
  std::call_once(once, [] {
    const char* configured = std::getenv("SPT_EGL_LIBRARY");
    const char* name = configured && *configured ? configured : "libEGL.so.1";
    // RTLD_LOCAL: nothing of libEGL's enters the global symbol scope; GL
    // functions are reached through eglGetProcAddress.
    void* library = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (!library)
    {
      const char* reason = dlerror();
      failure = std::string("cannot load ") + name + " (" + (reason ? reason : "not found") +
        "): install libEGL (Debian: libegl1 with libegl-mesa0, or the GPU driver's EGL)";
      return;
    }
    EGLFunctions& f = functions;
    const bool core = Resolve(library, "eglGetProcAddress", &f.GetProcAddress) &&
      Resolve(library, "eglGetDisplay", &f.GetDisplay) &&
      Resolve(library, "eglInitialize", &f.Initialize) &&
      Resolve(library, "eglTerminate", &f.Terminate) &&
      Resolve(library, "eglQueryString", &f.QueryString) &&
      Resolve(library, "eglBindAPI", &f.BindAPI) &&
      Resolve(library, "eglChooseConfig", &f.ChooseConfig) &&
      Resolve(library, "eglCreateContext", &f.CreateContext) &&
      Resolve(library, "eglDestroyContext", &f.DestroyContext) &&
      Resolve(library, "eglCreatePbufferSurface", &f.CreatePbufferSurface) &&
      Resolve(library, "eglDestroySurface", &f.DestroySurface) &&
      Resolve(library, "eglMakeCurrent", &f.MakeCurrent) &&
      Resolve(library, "eglGetCurrentContext", &f.GetCurrentContext) &&
      Resolve(library, "eglGetError", &f.GetError);
    if (!core)
    {
      failure = std::string(name) + " lacks EGL 1.4 entry points: not a usable libEGL";
      return;
    }
    const char* clientExtensions = f.QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (HasWord(clientExtensions, "EGL_EXT_device_enumeration") ||
      HasWord(clientExtensions, "EGL_EXT_device_base"))
    {
      ResolveExtension(f, "eglQueryDevicesEXT", &f.QueryDevices);
      ResolveExtension(f, "eglQueryDeviceStringEXT", &f.QueryDeviceString);
    }
    if (HasWord(clientExtensions, "EGL_EXT_platform_device"))
    {
      ResolveExtension(f, "eglGetPlatformDisplayEXT", &f.GetPlatformDisplay);
    }
    loaded = true;
  });
  if (!loaded && problem)
  {
    *problem = failure;
  }
  return loaded ? &functions : nullptr;
}

//------------------------------------------------------------------------------
bool ListEGLDevices(std::vector<EGLDeviceDescription>* devices, std::string* problem)
{
  devices->clear();
  const EGLFunctions* egl = LoadEGL(problem);
  if (!egl)
  {
    return false;
  }
  if (!egl->QueryDevices || !egl->GetPlatformDisplay)
  {
    *problem = "this libEGL has no EGL_EXT_device_enumeration / EGL_EXT_platform_device, so "
               "no device can be chosen";
    return false;
  }
  EGLint count = 0;
  if (!egl->QueryDevices(0, nullptr, &count) || count < 0)
  {
    *problem = std::string("eglQueryDevicesEXT failed: ") + EGLErrorName(egl->GetError());
    return false;
  }
  std::vector<EGLDeviceEXT> handles(static_cast<size_t>(count));
  if (count > 0 && !egl->QueryDevices(count, handles.data(), &count))
  {
    *problem = std::string("eglQueryDevicesEXT failed: ") + EGLErrorName(egl->GetError());
    return false;
  }
  handles.resize(static_cast<size_t>(count));
  for (EGLDeviceEXT handle : handles)
  {
    EGLDeviceDescription device;
    device.Device = handle;
    const char* extensions =
      egl->QueryDeviceString ? egl->QueryDeviceString(handle, EGL_EXTENSIONS) : nullptr;
    device.Extensions = extensions ? extensions : "";
    device.Software = HasWord(extensions, "EGL_MESA_device_software");
    if (egl->QueryDeviceString && HasWord(extensions, "EGL_EXT_device_drm"))
    {
      const char* file = egl->QueryDeviceString(handle, EGL_DRM_DEVICE_FILE_EXT);
      device.DrmFile = file ? file : "";
    }
    devices->push_back(device);
  }
  return true;
}

//------------------------------------------------------------------------------
std::string DescribeEGLDevice(const EGLDeviceDescription& device)
{
  std::string text = device.Software ? "software (Mesa)" : "hardware";
  if (!device.DrmFile.empty())
  {
    text += " " + device.DrmFile;
  }
  if (std::strstr(device.Extensions.c_str(), "EGL_NV_device_cuda"))
  {
    text += " NVIDIA";
  }
  return text;
}

//------------------------------------------------------------------------------
int FindHardwareEGLDevice()
{
  static std::once_flag once;
  static int index = -1;
  std::call_once(once, [] {
    std::vector<EGLDeviceDescription> devices;
    std::string problem;
    if (!ListEGLDevices(&devices, &problem))
    {
      return;
    }
    for (size_t i = 0; i < devices.size(); ++i)
    {
      if (!devices[i].Software)
      {
        index = static_cast<int>(i);
        return;
      }
    }
  });
  return index;
}

//------------------------------------------------------------------------------
std::string QueryEGLDeviceVendor(int index)
{
  std::vector<EGLDeviceDescription> devices;
  std::string problem;
  if (!ListEGLDevices(&devices, &problem) || index < 0 ||
    index >= static_cast<int>(devices.size()))
  {
    return "";
  }
  const EGLFunctions* egl = LoadEGL(nullptr);
  EGLDisplay display = egl->GetPlatformDisplay(
    EGL_PLATFORM_DEVICE_EXT, devices[static_cast<size_t>(index)].Device, nullptr);
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !egl->Initialize(display, &major, &minor))
  {
    return "";
  }
  const char* vendor = egl->QueryString(display, EGL_VENDOR);
  return vendor ? vendor : "";
}

//------------------------------------------------------------------------------
const char* EGLErrorName(EGLint error)
{
  switch (error)
  {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
      return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
      return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
      return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
      return "EGL_CONTEXT_LOST";
    default:
      return "an unknown EGL error";
  }
}
} // namespace spt
