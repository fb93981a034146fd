/**
 * @class   vtkOffscreenRenderWindowFactory
 * @brief   Gives tests and command-line programs an offscreen render window.
 *
 * One place decides how this project renders without a screen:
 * - `osmesa` (the default): vtkOSMesaRenderWindow, no X server needed;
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
 * (`osmesa` | `glx`) unless a program passes one. Both backends render the
 * same image up to llvmpipe's own differences (tested).
 *
 * @sa vtkOSMesaRenderWindow
 */
#ifndef vtkOffscreenRenderWindowFactory_h
#define vtkOffscreenRenderWindowFactory_h

#include "sptRenderingHeadlessModule.h" // For export macro
#include "vtkObject.h"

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
    GLX = 1
  };

  /**
   * A new offscreen render window for the backend (FromEnvironment reads
   * SPT_RENDER_WINDOW). The caller owns the reference. Returns nullptr, after
   * a vtkErrorWithObjectMacro naming the reason, when the backend cannot work
   * here (an unknown name, or GLX without DISPLAY).
   */
  static vtkRenderWindow* NewRenderWindow(int backend = FromEnvironment);

  /// The backend SPT_RENDER_WINDOW selects (OSMesa when unset), or -2 if unknown.
  static int GetBackendFromEnvironment();

  /// "osmesa" or "glx".
  static const char* GetBackendName(int backend);

protected:
  vtkOffscreenRenderWindowFactory() = default;
  ~vtkOffscreenRenderWindowFactory() override = default;

private:
  vtkOffscreenRenderWindowFactory(const vtkOffscreenRenderWindowFactory&) = delete;
  void operator=(const vtkOffscreenRenderWindowFactory&) = delete;
};

#endif
