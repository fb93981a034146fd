// The opaque scene's depth of spt::EnsembleBuffers: copied from VTK's
// framebuffer, in the format that framebuffer has.
#include "sptEnsembleBuffers.h"

#include "sptEnsembleTextures.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

namespace spt
{
namespace
{
/// The depth format of the bound read framebuffer as a GL internal format
/// vtkTextureObject can allocate (0 if none): a depth blit needs the same
/// format on both sides. VTK's windows have 32-bit fixed-point depth, or 24-bit
/// depth with 8-bit stencil when they are stencil-capable (ParaView's are).
unsigned int ReadDepthFormat()
{
  GLint framebuffer = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &framebuffer);
  const GLenum depth = framebuffer ? GL_DEPTH_ATTACHMENT : GL_DEPTH;
  GLint type = GL_NONE, bits = 0, component = GL_NONE, stencilBits = 0;
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, depth, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
  if (type == GL_NONE)
  {
    return 0;
  }
  // The sizes are those of the attached image's format: a depth-stencil image
  // has stencil bits even where it is attached as depth only.
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, depth, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &bits);
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, depth, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencilBits);
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, depth, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &component);
  if (stencilBits > 0)
  {
    return bits == 24 && component != GL_FLOAT ? GL_DEPTH24_STENCIL8 : 0;
  }
  if (component == GL_FLOAT)
  {
    return bits == 32 ? GL_DEPTH_COMPONENT32F : 0;
  }
  return bits == 16 ? GL_DEPTH_COMPONENT16
    : bits == 24    ? GL_DEPTH_COMPONENT24
    : bits == 32    ? GL_DEPTH_COMPONENT32
                    : 0;
}

}

//------------------------------------------------------------------------------
void EnsembleBuffers::CaptureOpaqueDepth(int x, int y)
{
  // A blit, not glCopyTexSubImage2D: VTK's framebuffer may be multisampled,
  // and a depth blit resolves it (same format, nearest filter).
  vtkOpenGLState* state = this->Window->GetState();
  const unsigned int format = ReadDepthFormat();
  if (format != 0 && format != this->OpaqueDepth->GetInternalFormat(VTK_FLOAT, 1, false))
  {
    state->PushFramebufferBindings();
    if (AllocateDepthAs(this->OpaqueDepth, this->Window, this->Size[0], this->Size[1], format))
    {
      this->OpaqueFramebuffer->Bind();
      this->OpaqueFramebuffer->RemoveDepthAttachment(); // else it keeps the old texture
      this->OpaqueFramebuffer->AddDepthAttachment(this->OpaqueDepth);
    }
    state->PopFramebufferBindings();
  }
  state->PushDrawFramebufferBinding();
  this->OpaqueFramebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  // The blit is scissored like a draw: by the region, in the target's pixels.
  this->ScissorRegion(0, 0);
  const int* r = this->Region;
  const int source[4] = { x + r[0], x + r[2], y + r[1], y + r[3] };
  const int target[4] = { r[0], r[2], r[1], r[3] };
  vtkOpenGLFramebufferObject::Blit(source, target, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  state->PopDrawFramebufferBinding();
}

}
