#include "vtkHeadlessRenderWindow.h"

//------------------------------------------------------------------------------
vtkHeadlessRenderWindow::vtkHeadlessRenderWindow()
{
  this->SetOwnContext(1);
  this->ShowWindow = false;
  this->UseOffScreenBuffers = true;
  this->SetReadyForRendering(false);
}

//------------------------------------------------------------------------------
vtkHeadlessRenderWindow::~vtkHeadlessRenderWindow() = default;

//------------------------------------------------------------------------------
bool vtkHeadlessRenderWindow::BindFirstBuffer()
{
  this->Size[0] = this->Size[0] > 0 ? this->Size[0] : 300;
  this->Size[1] = this->Size[1] > 0 ? this->Size[1] : 300;
  this->SetReadyForRendering(true);
  if (!this->BindBuffer())
  {
    this->DestroyContext();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkHeadlessRenderWindow::InitializeOpenGL(const char* context, const std::string& diagnosis)
{
  this->OpenGLInit();
  if (!this->Initialized)
  {
    vtkErrorMacro("The " << context
                         << " context was created, but VTK could not initialize OpenGL on it "
                            "(GLEW failed, see the error above), so this window cannot render"
                         << diagnosis);
    this->DestroyContext();
    return false;
  }
  this->Mapped = 1;
  return true;
}

//------------------------------------------------------------------------------
void vtkHeadlessRenderWindow::Finalize()
{
  if (!this->Context)
  {
    return;
  }
  this->MakeCurrent();
  this->ReleaseGraphicsResources(this);
  this->DestroyContext();
}

//------------------------------------------------------------------------------
void vtkHeadlessRenderWindow::MakeCurrent()
{
  this->BindBuffer();
}

//------------------------------------------------------------------------------
void vtkHeadlessRenderWindow::Render()
{
  if (!this->Context)
  {
    this->Initialize();
    if (!this->Context)
    {
      return; // the error was reported by Initialize()
    }
  }
  if (!this->BindBuffer())
  {
    return; // a size the driver cannot allocate: reported, nothing drawn
  }
  this->Superclass::Render();
}

//------------------------------------------------------------------------------
void vtkHeadlessRenderWindow::Frame()
{
  // Resolve VTK's framebuffers into the default one (the offscreen buffer),
  // and wait for the GL, so that the frame times of both windows compare.
  this->vtkOpenGLRenderWindow::Frame();
  this->WaitForCompletion();
}

//------------------------------------------------------------------------------
void vtkHeadlessRenderWindow::SetSize(int width, int height)
{
  if (this->Size[0] == width && this->Size[1] == height)
  {
    return;
  }
  this->Superclass::SetSize(width, height);
  if (this->Context)
  {
    this->MakeCurrent(); // rebinds the context to a buffer of the new size
  }
}

//------------------------------------------------------------------------------
void vtkHeadlessRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Context: " << this->Context << "\n";
}
