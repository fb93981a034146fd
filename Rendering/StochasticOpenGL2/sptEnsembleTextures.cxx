#include "sptEnsembleTextures.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

namespace spt
{
//------------------------------------------------------------------------------
void SetUpFloatRGBA(vtkTextureObject* texture, vtkOpenGLRenderWindow* window)
{
  texture->SetContext(window);
  texture->SetInternalFormat(GL_RGBA32F);
  texture->SetFormat(GL_RGBA);
  texture->SetDataType(GL_FLOAT);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
}

//------------------------------------------------------------------------------
bool AllocateFloatRGBA(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int w, int h)
{
  SetUpFloatRGBA(texture, window);
  return texture->Allocate2D(w, h, 4, VTK_FLOAT);
}

//------------------------------------------------------------------------------
bool AllocateDepth(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int w, int h, int format)
{
  texture->SetContext(window);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  return texture->AllocateDepth(w, h, format);
}

//------------------------------------------------------------------------------
bool AllocateDepthAs(
  vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int w, int h, unsigned int format)
{
  texture->ReleaseGraphicsResources(window);
  texture->SetInternalFormat(0); // AllocateDepth keeps a format set before
  if (format == GL_DEPTH24_STENCIL8)
  {
    texture->SetContext(window);
    texture->SetMinificationFilter(vtkTextureObject::Nearest);
    texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    return texture->AllocateDepthStencil(w, h);
  }
  const int vtkFormat = format == GL_DEPTH_COMPONENT16 ? vtkTextureObject::Fixed16
    : format == GL_DEPTH_COMPONENT24                  ? vtkTextureObject::Fixed24
    : format == GL_DEPTH_COMPONENT32F                 ? vtkTextureObject::Float32
                                                      : vtkTextureObject::Fixed32;
  return AllocateDepth(texture, window, w, h, vtkFormat);
}
}
