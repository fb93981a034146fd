#include "vtkOffscreenRenderWindowFactory.h"

#include "sptOSMesaEntryPoints.h"
#include "vtkOSMesaRenderWindow.h"

#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"
#include "vtkRenderingOpenGLConfigure.h" // VTK_OPENGL_HAS_OSMESA, VTK_OPENGL_HAS_EGL
#include "vtkVersionMacros.h"            // VTK_SOURCE_VERSION

#include <cstdlib>
#include <cstring>
#include <string>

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

#if !defined(VTK_OPENGL_HAS_OSMESA) && !defined(VTK_OPENGL_HAS_EGL)
vtkObject* NewOSMesaRenderWindowObject()
{
  return vtkOSMesaRenderWindow::New();
}

/// Answers vtkRenderWindow::New() with the OSMesa window.
class OSMesaWindowObjectFactory : public vtkObjectFactory
{
public:
  static OSMesaWindowObjectFactory* New()
  {
    auto* factory = new OSMesaWindowObjectFactory;
    factory->InitializeObjectBase();
    return factory;
  }
  const char* GetVTKSourceVersion() override { return VTK_SOURCE_VERSION; }
  const char* GetDescription() override
  {
    return "StochasticTetra: vtkRenderWindow is vtkOSMesaRenderWindow (no X server)";
  }

protected:
  OSMesaWindowObjectFactory()
  {
    this->RegisterOverride("vtkRenderWindow", "vtkOSMesaRenderWindow",
      "OSMesa render window without an X server", 1, NewOSMesaRenderWindowObject);
  }
};
#endif

bool RenderWindowOverridden = false;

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
const char* vtkOffscreenRenderWindowFactory::GetBackendProblem(int backend)
{
  if (backend == FromEnvironment)
  {
    backend = GetBackendFromEnvironment();
  }
  switch (backend)
  {
    case OSMesa:
#if defined(VTK_OPENGL_HAS_OSMESA) || defined(VTK_OPENGL_HAS_EGL)
      return ""; // VTK's own headless window
#else
      return spt::CheckOSMesaEntryPoints();
#endif
    case GLX:
    {
      const char* display = std::getenv("DISPLAY");
      return display && *display ? ""
                                 : "SPT_RENDER_WINDOW=glx needs an X server, but DISPLAY is not "
                                   "set (run under xvfb-run, or use SPT_RENDER_WINDOW=osmesa).";
    }
    default:
      return "Unknown SPT_RENDER_WINDOW value: use osmesa or glx.";
  }
}

//------------------------------------------------------------------------------
vtkRenderWindow* vtkOffscreenRenderWindowFactory::NewRenderWindow(int backend)
{
  if (backend == FromEnvironment)
  {
    backend = GetBackendFromEnvironment();
  }
  const char* problem = GetBackendProblem(backend);
  if (problem[0] != '\0')
  {
    vtkNew<vtkOffscreenRenderWindowFactory> reporter;
    const char* name = std::getenv("SPT_RENDER_WINDOW");
    vtkErrorWithObjectMacro(reporter, "No " << GetBackendName(backend) << " window"
      << (backend < 0 && name ? std::string(" (SPT_RENDER_WINDOW='") + name + "')" : "") << ": "
      << problem);
    return nullptr;
  }
#if defined(VTK_OPENGL_HAS_OSMESA) || defined(VTK_OPENGL_HAS_EGL)
  // VTK has a headless window of its own; the factory returns it.
  return SingleSampled(NewVTKOffscreenWindow());
#else
  return SingleSampled(
    backend == OSMesa ? vtkOSMesaRenderWindow::New() : NewVTKOffscreenWindow());
#endif
}

//------------------------------------------------------------------------------
bool vtkOffscreenRenderWindowFactory::OverrideRenderWindow()
{
  if (RenderWindowOverridden)
  {
    return true;
  }
  vtkNew<vtkOffscreenRenderWindowFactory> reporter;
#if defined(VTK_OPENGL_HAS_OSMESA) || defined(VTK_OPENGL_HAS_EGL)
  vtkErrorWithObjectMacro(reporter, "VTK has a headless render window of its own; use it.");
  return false;
#else
  const char* problem = spt::CheckOSMesaEntryPoints();
  if (problem[0] != '\0')
  {
    vtkErrorWithObjectMacro(reporter, "vtkRenderWindow cannot be the OSMesa window: " << problem);
    return false;
  }
  // Factories answer in registration order and VTK's OpenGL factory (the X
  // window) is registered first: switch its vtkRenderWindow override off.
  vtkObjectFactory::SetAllEnableFlags(0, "vtkRenderWindow");
  vtkNew<OSMesaWindowObjectFactory> factory;
  vtkObjectFactory::RegisterFactory(factory);
  vtkObjectFactory::SetAllEnableFlags(1, "vtkRenderWindow", "vtkOSMesaRenderWindow");
  RenderWindowOverridden = true;
  return true;
#endif
}

//------------------------------------------------------------------------------
bool vtkOffscreenRenderWindowFactory::IsRenderWindowOverridden()
{
  return RenderWindowOverridden;
}

//------------------------------------------------------------------------------
void vtkOffscreenRenderWindowFactory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Backend from environment: " << GetBackendName(GetBackendFromEnvironment())
     << "\n";
  os << indent << "vtkRenderWindow overridden: " << (RenderWindowOverridden ? "yes" : "no")
     << "\n";
}
