/**
 * @class   vtkHeadlessRenderWindow
 * @brief   What the project's offscreen windows share: a
 *          vtkGenericOpenGLRenderWindow that owns its context and renders
 *          into an offscreen buffer of the window's size.
 *
 * The base of vtkOSMesaRenderWindow and vtkHeadlessEGLRenderWindow. A
 * subclass creates its context in Initialize() and keeps it in Context,
 * binds it to a buffer of the current size in BindBuffer(), and tears both
 * down in DestroyContext(); this class renders (initializing on the first
 * Render()), resizes, finalizes and ends frames the same way for both.
 *
 * @sa vtkOSMesaRenderWindow vtkHeadlessEGLRenderWindow vtkOffscreenRenderWindowFactory
 */
#ifndef vtkHeadlessRenderWindow_h
#define vtkHeadlessRenderWindow_h

#include "sptRenderingHeadlessModule.h" // For export macro
#include "vtkGenericOpenGLRenderWindow.h"

#include <string> // For InitializeOpenGL

class SPTRENDERINGHEADLESS_EXPORT vtkHeadlessRenderWindow : public vtkGenericOpenGLRenderWindow
{
public:
  vtkAbstractTypeMacro(vtkHeadlessRenderWindow, vtkGenericOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Release VTK's graphics resources, then the context and its buffer.
  void Finalize() override;

  /// Binds the context to a buffer of the current size (BindBuffer).
  void MakeCurrent() override;
  /// Initializes on the first call, binds the buffer, then renders.
  void Render() override;
  /// Resolves VTK's framebuffers into the offscreen buffer and waits for the GL.
  void Frame() override;
  vtkTypeBool IsDirect() override { return 1; }
  void* GetGenericContext() override { return this->Context; }

  /// Resizing rebinds the context to a buffer of the new size; the context is kept.
  void SetSize(int width, int height) override;
  void SetSize(int size[2]) override { this->SetSize(size[0], size[1]); }

protected:
  vtkHeadlessRenderWindow();
  ~vtkHeadlessRenderWindow() override;

  /**
   * (Re)creates the buffer at the current size when it changed and makes the
   * context current on it; false, after an error, when that fails (a size
   * the driver cannot allocate). False without a context.
   */
  virtual bool BindBuffer() = 0;

  /// Destroys the context and its buffer; the window cannot render until Initialize().
  virtual void DestroyContext() = 0;

  /**
   * For Initialize(), once the context exists: the window's size (300 x 300
   * when unset), ready for rendering, the context bound to its buffer; false
   * (the context destroyed) when binding fails.
   */
  bool BindFirstBuffer();

  /**
   * For Initialize(), last: VTK's GL state on the bound context, and the
   * window mapped. VTK's OpenGLInit() only logs a failed glewInit and goes
   * on; rendering on would then call GL entry points GLEW never loaded (a
   * segmentation fault): false then, after an error that names the context
   * (e.g. "OSMesa") and ends with diagnosis, and the context destroyed.
   */
  bool InitializeOpenGL(const char* context, const std::string& diagnosis);

  void* Context = nullptr; // the subclass's context, kept opaque in the headers

private:
  vtkHeadlessRenderWindow(const vtkHeadlessRenderWindow&) = delete;
  void operator=(const vtkHeadlessRenderWindow&) = delete;
};

#endif
