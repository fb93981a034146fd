/**
 * @class   vtkOSMesaRenderWindow
 * @brief   An offscreen render window on an OSMesa core-profile context, for
 *          VTK builds that have no OSMesa window of their own.
 *
 * Renders into a host-memory buffer through Mesa's OSMesa (llvmpipe on the
 * CPU); no X server or GPU is needed. It is a vtkGenericOpenGLRenderWindow that
 * owns its context: MakeCurrent/IsCurrent/Frame talk to OSMesa directly, and
 * vtkWindowToImageFilter, vtkRegressionTestImage and friends work unchanged.
 *
 * On Debian's VTK 9.1 (GLX-only GLEW) this works because
 * sptOSMesaEntryPoints.cxx redirects GLEW's function lookups to OSMesa while
 * an OSMesa context is current. The executable must link
 * SPT::RenderingHeadless (which brings libOSMesa) before VTK's OpenGL
 * libraries; Initialize() checks that and reports a vtkErrorMacro otherwise.
 *
 * It does not open windows or handle interaction. Where VTK itself was built
 * with OSMesa or EGL, prefer VTK's window: vtkOffscreenRenderWindowFactory
 * makes that choice.
 *
 * @sa vtkOffscreenRenderWindowFactory vtkHeadlessRenderWindow
 */
#ifndef vtkOSMesaRenderWindow_h
#define vtkOSMesaRenderWindow_h

#include "sptRenderingHeadlessModule.h" // For export macro
#include "vtkHeadlessRenderWindow.h"

#include <vector> // For the colour buffer

class SPTRENDERINGHEADLESS_EXPORT vtkOSMesaRenderWindow : public vtkHeadlessRenderWindow
{
public:
  static vtkOSMesaRenderWindow* New();
  vtkTypeMacro(vtkOSMesaRenderWindow, vtkHeadlessRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Create the OSMesa context (OpenGL 3.2+ core) and its colour buffer at the
   * current size, make it current and initialize VTK's GL state. Called by
   * the first Render(); safe to call again.
   */
  void Initialize() override;

  bool IsCurrent() override;
  void ReleaseCurrent() override;
  int SupportsOpenGL() override;

protected:
  vtkOSMesaRenderWindow();
  ~vtkOSMesaRenderWindow() override;

  /// Binds the context to the colour buffer at the current size (reallocated
  /// when the size changed); false, after an error, when OSMesa refuses (a
  /// buffer larger than it allows).
  bool BindBuffer() override;
  void DestroyContext() override;

private:
  vtkOSMesaRenderWindow(const vtkOSMesaRenderWindow&) = delete;
  void operator=(const vtkOSMesaRenderWindow&) = delete;

  bool CreateContext();

  // The base's Context is an OSMesaContext.
  std::vector<unsigned char> ColorBuffer; // RGBA8, Size[0] x Size[1]
  int BufferSize[2] = { 0, 0 };
};

#endif
