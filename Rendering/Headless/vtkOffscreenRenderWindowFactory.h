/**
 * @class   vtkOffscreenRenderWindowFactory
 * @brief   Gives tests and command-line programs an offscreen render window.
 *
 * One place decides how this project renders without a screen:
 * - `egl`: vtkHeadlessEGLRenderWindow, an EGL context on a device (a GPU, or
 *   Mesa's llvmpipe), no X server needed; SPT_EGL_DEVICE picks the device;
 * - `osmesa`: vtkOSMesaRenderWindow, llvmpipe on the CPU, no X server needed;
 * - `glx`: VTK's ordinary X window, offscreen, which needs `DISPLAY` (e.g.
 *   under `xvfb-run`);
 * - where VTK was built with OSMesa or EGL, VTK's own offscreen window is used
 *   for `osmesa` and this project's OSMesa plumbing stays unused.
 *
 * Windows are single-sampled (SetMultiSamples(0)): every pixel is sampled at
 * its centre, as the reference renderer's rays are, so images align pixel
 * for pixel.
 *
 * The backend comes from the environment variable `SPT_RENDER_WINDOW`
 * (`egl` | `osmesa` | `glx`) unless a program passes one. Unset, it is `egl`
 * when EGL has a hardware device that this process can drive
 * (GetDefaultBackend), else `osmesa`: a GPU node needs no setting. The
 * backends render the same image up to llvmpipe's own differences (tested).
 *
 * @sa vtkOSMesaRenderWindow
 */
#ifndef vtkOffscreenRenderWindowFactory_h
#define vtkOffscreenRenderWindowFactory_h

#include "sptRenderingHeadlessModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For DescribeRenderer

class vtkRenderWindow;

class SPTRENDERINGHEADLESS_EXPORT vtkOffscreenRenderWindowFactory : public vtkObject
{
public:
  static vtkOffscreenRenderWindowFactory* New();
  vtkTypeMacro(vtkOffscreenRenderWindowFactory, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Backend
  {
    FromEnvironment = -1,
    OSMesa = 0,
    GLX = 1,
    EGL = 2
  };

  /**
   * A new offscreen render window for the backend (FromEnvironment reads
   * SPT_RENDER_WINDOW). The caller owns the reference. Returns nullptr, after
   * a vtkErrorWithObjectMacro naming the reason, when the backend cannot work
   * here (GetBackendProblem: an unknown name, GLX without DISPLAY, OSMesa
   * after VTK's OpenGL library was loaded without it).
   */
  static vtkRenderWindow* NewRenderWindow(int backend = FromEnvironment);

  /**
   * Why the backend cannot give a working window in this process, or an empty
   * string when it can (FromEnvironment reads SPT_RENDER_WINDOW). For OSMesa
   * on a VTK without its own: libOSMesa and this library must come before
   * VTK's OpenGL library in the process (docs/headless.md). The
   * Python package raises this as vtkspt.HeadlessRenderingError.
   */
  static const char* GetBackendProblem(int backend = FromEnvironment);

  /**
   * Makes VTK's object factory return vtkOSMesaRenderWindow (backend OSMesa)
   * or vtkHeadlessEGLRenderWindow (EGL) for vtkRenderWindow::New() (VTK's own
   * X window aborts the process when there is no X server). `import vtkspt`
   * calls it when DISPLAY is unset. Returns false, after a
   * vtkErrorWithObjectMacro, when the backend cannot work here
   * (GetBackendProblem) or VTK has a headless window of its own.
   */
  static bool OverrideRenderWindow(int backend = OSMesa);

  /// Whether OverrideRenderWindow() is in effect.
  static bool IsRenderWindowOverridden();

  /// The backend SPT_RENDER_WINDOW selects (GetDefaultBackend when unset), or -2 if unknown.
  static int GetBackendFromEnvironment();

  /**
   * EGL when EGL lists a hardware device and VTK's direct GL calls in this
   * process can reach its driver (not the case for a non-Mesa driver while
   * libOSMesa provides gl*), else OSMesa. Probed once per process.
   */
  static int GetDefaultBackend();

  /**
   * "WINDOW: GL_RENDERER" of a rendered window (e.g. "egl: NVIDIA H100/PCIe/SSE2",
   * "osmesa: llvmpipe (LLVM 15.0.6, 256 bits)"), for the tools' timing lines.
   * With no window, a 16x16 one of the default backend is made and rendered
   * once (the answer is then kept for the process). "unknown" when the window
   * cannot render.
   */
  static std::string DescribeRenderer(vtkRenderWindow* window = nullptr);

  /// "osmesa", "glx" or "egl".
  static const char* GetBackendName(int backend);

protected:
  vtkOffscreenRenderWindowFactory() = default;
  ~vtkOffscreenRenderWindowFactory() override = default;

private:
  vtkOffscreenRenderWindowFactory(const vtkOffscreenRenderWindowFactory&) = delete;
  void operator=(const vtkOffscreenRenderWindowFactory&) = delete;
};

#endif
