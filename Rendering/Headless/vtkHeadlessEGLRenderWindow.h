/**
 * @class   vtkHeadlessEGLRenderWindow
 * @brief   An offscreen render window on an EGL context (a GPU without an X
 *          server), for VTK builds that have no EGL window of their own.
 *
 * Opens an EGL display on a device from EGL_EXT_device_enumeration /
 * EGL_EXT_platform_device (index by SPT_EGL_DEVICE or SetDeviceIndex; by
 * default the first hardware device, else the first), creates an OpenGL 3.2+
 * core context and renders into a pbuffer of the window's size (or, where the
 * driver has no pbuffer config, a surfaceless context: VTK renders into its own
 * framebuffers either way). No X server is needed; on a machine with only
 * Mesa, the device is llvmpipe and the images are OSMesa's.
 *
 * libEGL is loaded at run time (SPT_EGL_LIBRARY, default libEGL.so.1): without
 * it, or without a device or a context, Initialize() reports a vtkErrorMacro
 * saying which, and the window renders nothing.
 *
 * Like vtkOSMesaRenderWindow it relies on sptOSMesaEntryPoints.cxx: while its
 * context is current, GLEW's glXGetProcAddress lookups are answered by
 * eglGetProcAddress and glewInit accepts the missing GLX display. VTK's
 * direct (OpenGL 1.1) calls go to whichever library the process binds gl* to:
 * libOpenGL (GLVND) reaches any EGL driver; libOSMesa, which the build tree's
 * programs link first, reaches only Mesa's. Initialize() checks which and
 * reports the second case on a non-Mesa driver instead of drawing nothing.
 *
 * @sa vtkOffscreenRenderWindowFactory vtkOSMesaRenderWindow vtkHeadlessRenderWindow
 */
#ifndef vtkHeadlessEGLRenderWindow_h
#define vtkHeadlessEGLRenderWindow_h

#include "sptRenderingHeadlessModule.h" // For export macro
#include "vtkHeadlessRenderWindow.h"

#include <string> // For the renderer description

class SPTRENDERINGHEADLESS_EXPORT vtkHeadlessEGLRenderWindow : public vtkHeadlessRenderWindow
{
public:
  static vtkHeadlessEGLRenderWindow* New();
  vtkTypeMacro(vtkHeadlessEGLRenderWindow, vtkHeadlessRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The EGL device to open: an index into eglQueryDevicesEXT's list. -1 (the
   * default) reads SPT_EGL_DEVICE, and when that is unset takes the first
   * hardware device, else the first. Takes effect at the next Initialize().
   */
  vtkSetMacro(DeviceIndex, int);
  vtkGetMacro(DeviceIndex, int);

  /**
   * Create the display, context and pbuffer, make them current and initialize
   * VTK's GL state. Called by the first Render(); safe to call again.
   */
  void Initialize() override;

  bool IsCurrent() override;
  void ReleaseCurrent() override;
  int SupportsOpenGL() override;

  /// The device opened by the last Initialize() ("0: hardware /dev/dri/card0"), or "".
  const char* GetDeviceDescription() { return this->DeviceDescription.c_str(); }

protected:
  vtkHeadlessEGLRenderWindow();
  ~vtkHeadlessEGLRenderWindow() override;

  /// (Re)creates the pbuffer at the current size and makes it current
  /// (surfaceless: makes the context current).
  bool BindBuffer() override;
  /// Releases the surface and the context (the display stays initialized).
  void DestroyContext() override;

private:
  vtkHeadlessEGLRenderWindow(const vtkHeadlessEGLRenderWindow&) = delete;
  void operator=(const vtkHeadlessEGLRenderWindow&) = delete;

  bool OpenDisplay();
  bool CreateContext();
  /// Whether VTK's direct gl* calls reach this context (see the class comment).
  bool DirectCallsReachContext();

  int DeviceIndex = -1;
  void* Display = nullptr; // EGLDisplay, EGLSurface, EGLConfig (Context: an EGLContext)
  void* Surface = nullptr; // kept opaque so this header needs no EGL headers
  void* Config = nullptr;
  bool Surfaceless = false;
  int SurfaceSize[2] = { 0, 0 };
  std::string DeviceDescription;
};

#endif
