#include "vtkOSMesaRenderWindow.h"

#include "sptOSMesaEntryPoints.h"

#include "vtkObjectFactory.h"

#include <GL/osmesa.h>

#include <cstdlib>
#include <string>

vtkStandardNewMacro(vtkOSMesaRenderWindow);

namespace
{
OSMesaContext AsContext(void* context)
{
  return static_cast<OSMesaContext>(context);
}
}

//------------------------------------------------------------------------------
vtkOSMesaRenderWindow::vtkOSMesaRenderWindow() = default;

//------------------------------------------------------------------------------
vtkOSMesaRenderWindow::~vtkOSMesaRenderWindow()
{
  this->Finalize();
}

//------------------------------------------------------------------------------
bool vtkOSMesaRenderWindow::CreateContext()
{
  const char* problem = spt::CheckOSMesaEntryPoints();
  if (problem[0] != '\0')
  {
    vtkErrorMacro("Cannot render through OSMesa: " << problem);
    return false;
  }
  // VTK's OpenGL2 backend needs 3.2 core; llvmpipe gives the newest it has.
  const int attributes[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
    OSMESA_STENCIL_BITS, 8, OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
    OSMESA_CONTEXT_MINOR_VERSION, 2, 0 };
  this->Context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!this->Context)
  {
    const char* versionOverride = std::getenv("MESA_GL_VERSION_OVERRIDE");
    vtkErrorMacro("OSMesaCreateContextAttribs failed to create an OpenGL 3.2 core context, "
                  "which VTK's OpenGL2 backend needs"
      << (versionOverride ? std::string(" (MESA_GL_VERSION_OVERRIDE=") + versionOverride + ")"
                          : std::string())
      << ": this window cannot render.");
    return false;
  }
  spt::RegisterOSMesaContext(this->Context);
  return true;
}

//------------------------------------------------------------------------------
void vtkOSMesaRenderWindow::Initialize()
{
  if (this->Context)
  {
    return;
  }
  if (!this->CreateContext())
  {
    return;
  }
  if (this->BindFirstBuffer())
  {
    this->InitializeOpenGL("OSMesa",
      std::string(": VTK's GL calls do not reach OSMesa in this process. ") +
        spt::CheckOSMesaEntryPoints());
  }
}

//------------------------------------------------------------------------------
void vtkOSMesaRenderWindow::DestroyContext()
{
  spt::UnregisterOSMesaContext(this->Context);
  OSMesaDestroyContext(AsContext(this->Context));
  this->Context = nullptr;
  this->ColorBuffer.clear();
  this->BufferSize[0] = this->BufferSize[1] = 0;
  this->Mapped = 0;
  this->SetReadyForRendering(false);
}

//------------------------------------------------------------------------------
bool vtkOSMesaRenderWindow::BindBuffer()
{
  if (!this->Context)
  {
    return false;
  }
  const int width = this->Size[0] > 0 ? this->Size[0] : 300;
  const int height = this->Size[1] > 0 ? this->Size[1] : 300;
  if (width != this->BufferSize[0] || height != this->BufferSize[1])
  {
    this->ColorBuffer.assign(static_cast<size_t>(width) * height * 4, 0);
    this->BufferSize[0] = width;
    this->BufferSize[1] = height;
  }
  else if (this->IsCurrent())
  {
    return true;
  }
  if (!OSMesaMakeCurrent(
        AsContext(this->Context), this->ColorBuffer.data(), GL_UNSIGNED_BYTE, width, height))
  {
    vtkErrorMacro("OSMesaMakeCurrent failed for a " << width << "x" << height
                                                    << " buffer: larger than OSMesa allows?");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkOSMesaRenderWindow::IsCurrent()
{
  return this->Context && OSMesaGetCurrentContext() == AsContext(this->Context);
}

//------------------------------------------------------------------------------
void vtkOSMesaRenderWindow::ReleaseCurrent()
{
  // OSMesa has no way to unbind a context without binding another one; VTK
  // only needs the next MakeCurrent() to rebind, which it does.
}

//------------------------------------------------------------------------------
int vtkOSMesaRenderWindow::SupportsOpenGL()
{
  return this->Context != nullptr || spt::CheckOSMesaEntryPoints()[0] == '\0' ? 1 : 0;
}

//------------------------------------------------------------------------------
void vtkOSMesaRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BufferSize: " << this->BufferSize[0] << " x " << this->BufferSize[1] << "\n";
}
