/**
 * @file sptEGLLibrary.h
 * @brief libEGL loaded at run time, and the EGL devices it can render on.
 *
 * libEGL is opened with dlopen (SPT_EGL_LIBRARY, default libEGL.so.1) rather
 * than linked, so that programs start, and report a clear error, on machines
 * without it. Devices come from EGL_EXT_device_enumeration; a device is
 * "software" when it has Mesa's EGL_MESA_device_software (llvmpipe), otherwise
 * hardware (a GPU: NVIDIA's EGL_NV_device_cuda, a DRM node, ...).
 */
#ifndef sptEGLLibrary_h
#define sptEGLLibrary_h

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>
#include <vector>

namespace spt
{
/// The entry points the EGL window uses; extension ones may be null.
struct EGLFunctions
{
  PFNEGLGETPROCADDRESSPROC GetProcAddress = nullptr;
  PFNEGLGETDISPLAYPROC GetDisplay = nullptr;
  PFNEGLINITIALIZEPROC Initialize = nullptr;
  PFNEGLTERMINATEPROC Terminate = nullptr;
  PFNEGLQUERYSTRINGPROC QueryString = nullptr;
  PFNEGLBINDAPIPROC BindAPI = nullptr;
  PFNEGLCHOOSECONFIGPROC ChooseConfig = nullptr;
  PFNEGLCREATECONTEXTPROC CreateContext = nullptr;
  PFNEGLDESTROYCONTEXTPROC DestroyContext = nullptr;
  PFNEGLCREATEPBUFFERSURFACEPROC CreatePbufferSurface = nullptr;
  PFNEGLDESTROYSURFACEPROC DestroySurface = nullptr;
  PFNEGLMAKECURRENTPROC MakeCurrent = nullptr;
  PFNEGLGETCURRENTCONTEXTPROC GetCurrentContext = nullptr;
  PFNEGLGETERRORPROC GetError = nullptr;
  // EGL_EXT_device_enumeration, EGL_EXT_device_query, EGL_EXT_platform_base.
  PFNEGLQUERYDEVICESEXTPROC QueryDevices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC QueryDeviceString = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplay = nullptr;
};

/**
 * libEGL's entry points, loaded once per process; nullptr when libEGL cannot
 * be loaded, with the reason in *problem.
 */
const EGLFunctions* LoadEGL(std::string* problem);

/// One EGL device as EGL_EXT_device_enumeration lists it.
struct EGLDeviceDescription
{
  EGLDeviceEXT Device = nullptr;
  bool Software = false;   // EGL_MESA_device_software
  std::string Extensions;  // the device's extension string
  std::string DrmFile;     // EGL_DRM_DEVICE_FILE_EXT, where the device has one
};

/**
 * The devices EGL enumerates, in its order. False (with *problem set) when
 * libEGL is missing or has no device enumeration.
 */
bool ListEGLDevices(std::vector<EGLDeviceDescription>* devices, std::string* problem);

/// "hardware" / "software (Mesa llvmpipe)" plus the DRM file, for messages.
std::string DescribeEGLDevice(const EGLDeviceDescription& device);

/**
 * The index of the first hardware device, or -1 when there is none (no libEGL,
 * no enumeration, only software devices). Cheap enough to call once per
 * process; the answer is cached.
 */
int FindHardwareEGLDevice();

/**
 * EGL_VENDOR of device index's display ("Mesa Project", "NVIDIA"), or "" when
 * it cannot be opened. Initializes that display (which stays initialized).
 */
std::string QueryEGLDeviceVendor(int index);

/// A readable name for an EGL error code (EGL_BAD_MATCH, ...).
const char* EGLErrorName(EGLint error);
}

#endif
