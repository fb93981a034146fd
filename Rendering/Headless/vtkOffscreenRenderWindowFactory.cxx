#include "vtkOffscreenRenderWindowFactory.h"

#include "vtkOSMesaRenderWindow.h"

#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"
#include "vtkRenderingOpenGLConfigure.h" // VTK_OPENGL_HAS_OSMESA, VTK_OPENGL_HAS_EGL

#include <cstdlib>
#include <cstring>

vtkStandardNewMacro(vtkOffscreenRenderWindowFactory);

namespace
{
constexpr int UnknownBackend = -2;

vtkRenderWindow* NewVTKOffscreenWindow()
{
  vtkRenderWindow* window = vtkRenderWindow::New();
  window->SetOffScreenRendering(1);
  return window;
}

/// One sample per pixel, at its centre: images then align pixel for pixel
/// with the reference renderer's rays (multisampling blends edge pixels).
vtkRenderWindow* SingleSampled(vtkRenderWindow* window)
{
  if (window)
  {
    window->SetMultiSamples(0);
  }
  return window;
}
}

//------------------------------------------------------------------------------
int vtkOffscreenRenderWindowFactory::GetBackendFromEnvironment()
{
  const char* name = std::getenv("SPT_RENDER_WINDOW");
  if (!name || !*name || std::strcmp(name, "osmesa") == 0)
  {
    return OSMesa;
  }
  if (std::strcmp(name, "glx") == 0)
  {
    return GLX;
  }
  return UnknownBackend;
}

//------------------------------------------------------------------------------
const char* vtkOffscreenRenderWindowFactory::GetBackendName(int backend)
{
  switch (backend)
  {
    case OSMesa:
      return "osmesa";
    case GLX:
      return "glx";
    default:
      return "unknown";
  }
}

//------------------------------------------------------------------------------
vtkRenderWindow* vtkOffscreenRenderWindowFactory::NewRenderWindow(int backend)
{
  if (backend == FromEnvironment)
  {
    backend = GetBackendFromEnvironment();
  }
  switch (backend)
  {
    case OSMesa:
#if defined(VTK_OPENGL_HAS_OSMESA) || defined(VTK_OPENGL_HAS_EGL)
      // VTK has a headless window of its own; the factory returns it.
      return SingleSampled(NewVTKOffscreenWindow());
#else
      return SingleSampled(vtkOSMesaRenderWindow::New());
#endif
    case GLX:
    {
      const char* display = std::getenv("DISPLAY");
      if (!display || !*display)
      {
        vtkNew<vtkOffscreenRenderWindowFactory> reporter;
        vtkErrorWithObjectMacro(reporter, "SPT_RENDER_WINDOW=glx needs an X server, but DISPLAY is not "
                               "set (run under xvfb-run, or use SPT_RENDER_WINDOW=osmesa).");
        return nullptr;
      }
      return SingleSampled(NewVTKOffscreenWindow());
    }
    default:
    {
      vtkNew<vtkOffscreenRenderWindowFactory> reporter;
      vtkErrorWithObjectMacro(reporter, "Unknown SPT_RENDER_WINDOW value '"
        << (std::getenv("SPT_RENDER_WINDOW") ? std::getenv("SPT_RENDER_WINDOW") : "")
        << "': use osmesa or glx.");
      return nullptr;
    }
  }
}

//------------------------------------------------------------------------------
void vtkOffscreenRenderWindowFactory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Backend from environment: " << GetBackendName(GetBackendFromEnvironment())
     << "\n";
}
