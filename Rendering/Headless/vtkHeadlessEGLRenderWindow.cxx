#include "vtkHeadlessEGLRenderWindow.h"

#include "sptEGLLibrary.h"
#include "sptOSMesaEntryPoints.h"

#include "vtkObjectFactory.h"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkHeadlessEGLRenderWindow);

namespace
{
constexpr unsigned int GLRenderer = 0x1F01; // GL_RENDERER, without the GL headers
using GetStringFunction = const unsigned char* (*)(unsigned int);

/// SPT_EGL_DEVICE as an index: -1 when unset, -2 when not a number.
int DeviceIndexFromEnvironment()
{
  const char* text = std::getenv("SPT_EGL_DEVICE");
  if (!text || !*text)
  {
    return -1;
  }
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  return (*end == '\0' && value >= 0 && value < 1 << 20) ? static_cast<int>(value) : -2;
}
}

//------------------------------------------------------------------------------
vtkHeadlessEGLRenderWindow::vtkHeadlessEGLRenderWindow() = default;

//------------------------------------------------------------------------------
vtkHeadlessEGLRenderWindow::~vtkHeadlessEGLRenderWindow()
{
  this->Finalize();
}

//------------------------------------------------------------------------------
bool vtkHeadlessEGLRenderWindow::OpenDisplay()
{
  std::string problem;
  const spt::EGLFunctions* egl = spt::LoadEGL(&problem);
  if (!egl)
  {
    vtkErrorMacro("No EGL window: " << problem << ".");
    return false;
  }
  int index = this->DeviceIndex;
  if (index < 0)
  {
    index = DeviceIndexFromEnvironment();
    if (index == -2)
    {
      vtkErrorMacro("No EGL window: SPT_EGL_DEVICE='" << std::getenv("SPT_EGL_DEVICE")
                                                      << "' is not a device index (0, 1, ...).");
      return false;
    }
  }
  std::vector<spt::EGLDeviceDescription> devices;
  EGLDisplay display = EGL_NO_DISPLAY;
  if (spt::ListEGLDevices(&devices, &problem))
  {
    if (devices.empty())
    {
      vtkErrorMacro("No EGL window: EGL lists no device (no GPU driver's EGL, and no Mesa "
                    "libegl-mesa0 for the software one).");
      return false;
    }
    if (index < 0)
    {
      const int hardware = spt::FindHardwareEGLDevice();
      index = hardware >= 0 ? hardware : 0;
    }
    if (index >= static_cast<int>(devices.size()))
    {
      std::string list;
      for (size_t i = 0; i < devices.size(); ++i)
      {
        list += (i ? ", " : "") + std::to_string(i) + ": " + spt::DescribeEGLDevice(devices[i]);
      }
      vtkErrorMacro("No EGL window: device " << index << " asked for (SPT_EGL_DEVICE), but EGL has "
                                             << devices.size() << " (" << list << ").");
      return false;
    }
    display =
      egl->GetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<size_t>(index)].Device,
        nullptr);
    this->DeviceDescription =
      std::to_string(index) + ": " + spt::DescribeEGLDevice(devices[static_cast<size_t>(index)]);
  }
  else
  {
    // No device enumeration: only the driver's default display can be had.
    if (index > 0)
    {
      vtkErrorMacro("No EGL window: device " << index << " asked for, but " << problem << ".");
      return false;
    }
    display = egl->GetDisplay(EGL_DEFAULT_DISPLAY);
    this->DeviceDescription = "default display";
  }
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !egl->Initialize(display, &major, &minor))
  {
    vtkErrorMacro("No EGL window: cannot initialize the EGL display of device "
      << this->DeviceDescription << " (" << spt::EGLErrorName(egl->GetError()) << ").");
    return false;
  }
  this->Display = display;
  return true;
}

//------------------------------------------------------------------------------
bool vtkHeadlessEGLRenderWindow::CreateContext()
{
  const char* problem = spt::CheckGlewInterposed();
  if (problem[0] != '\0')
  {
    vtkErrorMacro("Cannot render through EGL: " << problem);
    return false;
  }
  if (!this->OpenDisplay())
  {
    return false;
  }
  const spt::EGLFunctions* egl = spt::LoadEGL(nullptr);
  EGLDisplay display = this->Display;
  if (!egl->BindAPI(EGL_OPENGL_API))
  {
    vtkErrorMacro("No EGL window: the EGL driver of device "
      << this->DeviceDescription << " has no desktop OpenGL (eglBindAPI(EGL_OPENGL_API) failed).");
    return false;
  }
  // The formats of the OSMesa window: RGBA8, 24-bit depth, 8-bit stencil.
  EGLint attributes[] = { EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
    EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8,
    EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE };
  EGLConfig config = nullptr;
  EGLint count = 0;
  this->Surfaceless = false;
  if (!egl->ChooseConfig(display, attributes, &config, 1, &count) || count < 1)
  {
    const char* extensions = egl->QueryString(display, EGL_EXTENSIONS);
    if (!extensions || !std::strstr(extensions, "EGL_KHR_surfaceless_context"))
    {
      vtkErrorMacro("No EGL window: device " << this->DeviceDescription
                                             << " has neither a pbuffer config for OpenGL "
                                                "(RGBA8, depth 24) nor surfaceless contexts.");
      return false;
    }
    attributes[1] = EGL_DONT_CARE;
    if (!egl->ChooseConfig(display, attributes, &config, 1, &count) || count < 1)
    {
      vtkErrorMacro("No EGL window: device " << this->DeviceDescription
                                             << " has no OpenGL config (RGBA8, depth 24).");
      return false;
    }
    this->Surfaceless = true;
  }
  // VTK's OpenGL2 backend needs 3.2 core; drivers give the newest compatible.
  const EGLint contextAttributes[] = { EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
  EGLContext context = egl->CreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
  if (context == EGL_NO_CONTEXT)
  {
    vtkErrorMacro("No EGL window: eglCreateContext failed to create an OpenGL 3.2 core context on "
                  "device "
      << this->DeviceDescription << " (" << spt::EGLErrorName(egl->GetError())
      << "), which VTK's OpenGL2 backend needs.");
    return false;
  }
  this->Config = config;
  this->Context = context;
  spt::RegisterEGLContext(context,
    reinterpret_cast<spt::EGLCurrentContextFunction>(egl->GetCurrentContext),
    reinterpret_cast<spt::EGLProcAddressFunction>(egl->GetProcAddress));
  return true;
}

//------------------------------------------------------------------------------
bool vtkHeadlessEGLRenderWindow::DirectCallsReachContext()
{
  const spt::EGLFunctions* egl = spt::LoadEGL(nullptr);
  auto direct = reinterpret_cast<GetStringFunction>(dlsym(RTLD_DEFAULT, "glGetString"));
  auto viaEGL = reinterpret_cast<GetStringFunction>(egl->GetProcAddress("glGetString"));
  const unsigned char* expected = viaEGL ? viaEGL(GLRenderer) : nullptr;
  const unsigned char* seen = direct ? direct(GLRenderer) : nullptr;
  return expected && seen &&
    std::strcmp(reinterpret_cast<const char*>(expected), reinterpret_cast<const char*>(seen)) == 0;
}

//------------------------------------------------------------------------------
void vtkHeadlessEGLRenderWindow::Initialize()
{
  if (this->Context)
  {
    return;
  }
  if (!this->CreateContext())
  {
    this->DestroyContext();
    return;
  }
  if (!this->BindFirstBuffer())
  {
    return;
  }
  if (!this->DirectCallsReachContext())
  {
    Dl_info where{};
    void* glGetString = dlsym(RTLD_DEFAULT, "glGetString");
    const char* library = glGetString && dladdr(glGetString, &where) && where.dli_fname
      ? where.dli_fname
      : "no library";
    vtkErrorMacro("The EGL context on device "
      << this->DeviceDescription << " was created, but this process binds core GL calls to "
      << library
      << ", which cannot reach it (libOSMesa reaches only Mesa's EGL driver): run the "
         "benchmark bundle (scripts/bundle-bench), or start the program with "
         "LD_PRELOAD=libOpenGL.so.0, or use SPT_RENDER_WINDOW=osmesa.");
    this->DestroyContext();
    return;
  }
  this->InitializeOpenGL("EGL", std::string(". ") + spt::CheckGlewInterposed());
}

//------------------------------------------------------------------------------
void vtkHeadlessEGLRenderWindow::DestroyContext()
{
  const spt::EGLFunctions* egl = spt::LoadEGL(nullptr);
  if (egl && this->Display)
  {
    if (this->IsCurrent())
    {
      egl->MakeCurrent(this->Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (this->Surface)
    {
      egl->DestroySurface(this->Display, this->Surface);
    }
    if (this->Context)
    {
      spt::UnregisterEGLContext(this->Context);
      egl->DestroyContext(this->Display, this->Context);
    }
  }
  // The display stays initialized: EGL gives one per device and process, and
  // eglTerminate would pull it from under other windows on the same device.
  this->Display = nullptr;
  this->Context = nullptr;
  this->Surface = nullptr;
  this->Config = nullptr;
  this->SurfaceSize[0] = this->SurfaceSize[1] = 0;
  this->Mapped = 0;
  this->SetReadyForRendering(false);
}

//------------------------------------------------------------------------------
bool vtkHeadlessEGLRenderWindow::BindBuffer()
{
  if (!this->Context)
  {
    return false;
  }
  const spt::EGLFunctions* egl = spt::LoadEGL(nullptr);
  const int width = this->Size[0] > 0 ? this->Size[0] : 300;
  const int height = this->Size[1] > 0 ? this->Size[1] : 300;
  if (!this->Surfaceless && (width != this->SurfaceSize[0] || height != this->SurfaceSize[1]))
  {
    if (this->IsCurrent())
    {
      egl->MakeCurrent(this->Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (this->Surface)
    {
      egl->DestroySurface(this->Display, this->Surface);
      this->Surface = nullptr;
    }
    const EGLint attributes[] = { EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE };
    this->Surface = egl->CreatePbufferSurface(this->Display, this->Config, attributes);
    if (this->Surface == EGL_NO_SURFACE)
    {
      this->Surface = nullptr;
      vtkErrorMacro("eglCreatePbufferSurface failed for a "
        << width << "x" << height << " pbuffer (" << spt::EGLErrorName(egl->GetError())
        << "): larger than the driver allows?");
      return false;
    }
    this->SurfaceSize[0] = width;
    this->SurfaceSize[1] = height;
  }
  else if (this->IsCurrent())
  {
    return true;
  }
  EGLSurface surface = this->Surfaceless ? EGL_NO_SURFACE : this->Surface;
  if (!egl->MakeCurrent(this->Display, surface, surface, this->Context))
  {
    vtkErrorMacro("eglMakeCurrent failed (" << spt::EGLErrorName(egl->GetError()) << ").");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkHeadlessEGLRenderWindow::IsCurrent()
{
  const spt::EGLFunctions* egl = this->Context ? spt::LoadEGL(nullptr) : nullptr;
  return egl && egl->GetCurrentContext() == this->Context;
}

//------------------------------------------------------------------------------
void vtkHeadlessEGLRenderWindow::ReleaseCurrent()
{
  if (this->IsCurrent())
  {
    spt::LoadEGL(nullptr)->MakeCurrent(
      this->Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
}

//------------------------------------------------------------------------------
int vtkHeadlessEGLRenderWindow::SupportsOpenGL()
{
  return this->Context != nullptr || spt::LoadEGL(nullptr) != nullptr ? 1 : 0;
}

//------------------------------------------------------------------------------
void vtkHeadlessEGLRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DeviceIndex: " << this->DeviceIndex << "\n";
  os << indent << "Device: " << this->DeviceDescription << "\n";
  os << indent << "Surfaceless: " << (this->Surfaceless ? "yes" : "no") << "\n";
  os << indent << "SurfaceSize: " << this->SurfaceSize[0] << " x " << this->SurfaceSize[1]
     << "\n";
}
