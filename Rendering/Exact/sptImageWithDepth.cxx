#include "sptImageWithDepth.h"

#include "sptScopedPassState.h"

#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtk_glew.h"

#include "sptImageWithDepthFS.h"

namespace spt
{
namespace
{
/// (Re)makes texture as width x height of components floats, nearest filtered.
bool Upload(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int width, int height,
  int components, const float* values)
{
  texture->SetContext(window);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  // Create2DFromRaw reuses the texture when the size and format are the same.
  return texture->Create2DFromRaw(static_cast<unsigned int>(width),
    static_cast<unsigned int>(height), components, VTK_FLOAT, const_cast<float*>(values));
}
}

//------------------------------------------------------------------------------
ImageWithDepth::ImageWithDepth() = default;
ImageWithDepth::~ImageWithDepth() = default;

//------------------------------------------------------------------------------
bool ImageWithDepth::ReadDepth(
  int x, int y, int width, int height, std::vector<float>& depth, unsigned int framebuffer)
{
  GLint readFramebuffer = 0, sampleBuffers = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFramebuffer);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(framebuffer));
  glGetIntegerv(GL_SAMPLE_BUFFERS, &sampleBuffers);
  bool read = false;
  if (sampleBuffers == 0)
  {
    depth.resize(static_cast<std::size_t>(width) * height);
    GLint alignment = 4;
    glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    glPixelStorei(GL_PACK_ALIGNMENT, alignment);
    read = glGetError() == GL_NO_ERROR;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(readFramebuffer));
  return read;
}

//------------------------------------------------------------------------------
bool ImageWithDepth::Draw(vtkOpenGLRenderWindow* window, int x, int y, int width, int height,
  int imageWidth, int imageHeight, int pixelSize, const float* rgba, const float* depth)
{
  if (!Upload(this->Color, window, imageWidth, imageHeight, 4, rgba) ||
    !Upload(this->Depth, window, imageWidth, imageHeight, 1, depth))
  {
    return false;
  }
  vtkOpenGLState* state = window->GetState();
  const ScopedPassState saved(state);
  state->vtkglViewport(x, y, width, height);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthFunc(GL_LEQUAL);
  state->vtkglDepthMask(GL_FALSE); // volumes drawn later still see the opaque scene
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (!this->Quad)
  {
    this->Quad.reset(new vtkOpenGLQuadHelper(window, nullptr, sptImageWithDepthFS, ""));
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  }
  if (!this->Quad->Program)
  {
    return false;
  }
  this->Color->Activate();
  this->Depth->Activate();
  this->Quad->Program->SetUniformi("image", this->Color->GetTextureUnit());
  this->Quad->Program->SetUniformi("imageDepth", this->Depth->GetTextureUnit());
  // The viewport's [0, 1] covers width / pixelSize of the image's pixels.
  const float scale[2] = { float(width) / (float(pixelSize) * imageWidth),
    float(height) / (float(pixelSize) * imageHeight) };
  this->Quad->Program->SetUniform2f("texCoordScale", scale);
  this->Quad->Render();
  this->Depth->Deactivate();
  this->Color->Deactivate();
  return true;
}

//------------------------------------------------------------------------------
void ImageWithDepth::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Color->ReleaseGraphicsResources(window);
  this->Depth->ReleaseGraphicsResources(window);
  if (this->Quad)
  {
    this->Quad->ReleaseGraphicsResources(window);
    this->Quad.reset();
  }
}
}
