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
 * @sa vtkOffscreenRenderWindowFactory vtkGenericOpenGLRenderWindow
 */
#ifndef vtkOSMesaRenderWindow_h
#define vtkOSMesaRenderWindow_h

#include "sptRenderingHeadlessModule.h" // For export macro
#include "vtkGenericOpenGLRenderWindow.h"

#include <vector> // For the colour buffer

class SPTRENDERINGHEADLESS_EXPORT vtkOSMesaRenderWindow : public vtkGenericOpenGLRenderWindow
{
public:
  static vtkOSMesaRenderWindow* New();
  vtkTypeMacro(vtkOSMesaRenderWindow, vtkGenericOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Create the OSMesa context (OpenGL 3.2+ core) and its colour buffer at the
   * current size, make it current and initialize VTK's GL state. Called by
   * the first Render(); safe to call again.
   */
  void Initialize() override;

  /// Release VTK's graphics resources, then the context and its buffer.
  void Finalize() override;

  void MakeCurrent() override;
  bool IsCurrent() override;
  void ReleaseCurrent() override;
  void Frame() override;
  void Render() override;
  int SupportsOpenGL() override;
  vtkTypeBool IsDirect() override { return 1; }
  void* GetGenericContext() override { return this->Context; }

  /// Resizing reallocates the colour buffer; the context is kept.
  void SetSize(int width, int height) override;
  void SetSize(int size[2]) override { this->SetSize(size[0], size[1]); }

protected:
  vtkOSMesaRenderWindow();
  ~vtkOSMesaRenderWindow() override;

private:
  vtkOSMesaRenderWindow(const vtkOSMesaRenderWindow&) = delete;
  void operator=(const vtkOSMesaRenderWindow&) = delete;

  bool CreateContext();
  void DestroyContext();
  /// Binds the context to the colour buffer at the current size; false,
  /// after an error, when OSMesa refuses (a buffer larger than it allows).
  bool BindBuffer();

  void* Context = nullptr;             // OSMesaContext, kept opaque in the header
  std::vector<unsigned char> ColorBuffer; // RGBA8, Size[0] x Size[1]
  int BufferSize[2] = { 0, 0 };
};

#endif
