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
