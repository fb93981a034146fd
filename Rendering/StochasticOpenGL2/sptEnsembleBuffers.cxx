#include "sptEnsembleBuffers.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPixelBufferObject.h"
#include "vtkPointData.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "sptEstimator.h"

#include "sptEnsembleAccumulateFS.h"
#include "sptEnsembleCompositeFS.h"
#include "sptTrackDepthFS.h"

#include <algorithm>
#include <string>
#include <vector>

namespace spt
{
EnsembleBuffers::EnsembleBuffers()
{
  for (int i = 0; i < 4; ++i)
  {
    this->TrackDepthTextures[i] = this->TrackDepths[i];
  }
}
EnsembleBuffers::~EnsembleBuffers() = default;

namespace
{
bool AllocateFloatRGBA(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int w, int h)
{
  texture->SetContext(window);
  texture->SetInternalFormat(GL_RGBA32F);
  texture->SetFormat(GL_RGBA);
  texture->SetDataType(GL_FLOAT);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  return texture->Allocate2D(w, h, 4, VTK_FLOAT);
}

bool AllocateDepth(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int w, int h, int format)
{
  texture->SetContext(window);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  return texture->AllocateDepth(w, h, format);
}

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

/// texture's RGBA floats into values (size[0] x size[1] x 4).
bool DownloadRGBA(vtkTextureObject* texture, const int size[2], float* values)
{
  vtkPixelBufferObject* pixels = texture->Download();
  if (!pixels)
  {
    return false;
  }
  unsigned int dims[2] = { static_cast<unsigned int>(size[0]), static_cast<unsigned int>(size[1]) };
  vtkIdType increments[2] = { 0, 0 };
  pixels->Download2D(VTK_FLOAT, values, dims, 4, increments);
  pixels->Delete();
  return true;
}

/// Allocates texture as a depth (or depth-stencil) texture of GL format format.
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

//------------------------------------------------------------------------------
bool EnsembleBuffers::Resize(vtkOpenGLRenderWindow* window, int width, int height)
{
  if (window == this->Window && width == this->Size[0] && height == this->Size[1])
  {
    return true;
  }
  if (this->Window && this->Window != window)
  {
    this->ReleaseGraphicsResources(this->Window);
  }
  this->Window = window;
  this->Size[0] = width;
  this->Size[1] = height;
  const int whole[4] = { 0, 0, width, height };
  this->SetRegion(whole);
  for (vtkTextureObject* texture : { this->OpaqueDepth.GetPointer(), this->ParticleColor.GetPointer(),
         this->ParticleDepth.GetPointer(), this->Sum.GetPointer(), this->CoverageSum.GetPointer() })
  {
    texture->ReleaseGraphicsResources(window);
  }
  for (auto& texture : this->TrackDepths)
  {
    texture->ReleaseGraphicsResources(window);
  }
  // The opaque depth is copied from VTK's framebuffer, whose depth (VTK 9.1)
  // is 32-bit fixed point; CaptureOpaqueDepth follows another format.
  if (!AllocateDepthAs(this->OpaqueDepth, window, width, height, GL_DEPTH_COMPONENT32) ||
    !AllocateFloatRGBA(this->ParticleColor, window, width, height) ||
    !AllocateDepth(this->ParticleDepth, window, width, height, vtkTextureObject::Float32) ||
    !AllocateFloatRGBA(this->Sum, window, width, height))
  {
    return false;
  }
  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  // The textures are new GL objects, but vtkOpenGLFramebufferObject skips an
  // Add*Attachment of the vtkTextureObject it already holds: detach first, or
  // after a resize the passes draw into the deleted textures (nothing shows).
  this->ParticleFramebuffer->SetContext(window);
  this->ParticleFramebuffer->Bind();
  this->ParticleFramebuffer->RemoveColorAttachment(0);
  this->ParticleFramebuffer->RemoveDepthAttachment();
  this->ParticleFramebuffer->AddColorAttachment(0, this->ParticleColor);
  this->ParticleFramebuffer->AddDepthAttachment(this->ParticleDepth);
  this->ParticleFramebuffer->ActivateDrawBuffers(1);
  this->OpaqueFramebuffer->SetContext(window);
  this->OpaqueFramebuffer->Bind();
  this->OpaqueFramebuffer->RemoveDepthAttachment();
  this->OpaqueFramebuffer->AddDepthAttachment(this->OpaqueDepth);
  this->SumFramebuffer->SetContext(window);
  this->SumFramebuffer->Bind();
  this->SumFramebuffer->RemoveColorAttachment(0);
  this->SumFramebuffer->AddColorAttachment(0, this->Sum);
  this->SumFramebuffer->ActivateDrawBuffers(1);
  const bool complete = this->ParticleFramebuffer->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
  state->PopFramebufferBindings();
  return complete;
}

//------------------------------------------------------------------------------
void EnsembleBuffers::SetRegion(const int region[4])
{
  for (int i = 0; i < 4; ++i)
  {
    this->Region[i] = std::max(0, std::min(region[i], this->Size[i % 2]));
  }
  if (this->Region[2] <= this->Region[0] || this->Region[3] <= this->Region[1])
  {
    std::fill(this->Region, this->Region + 4, 0); // empty
  }
}

//------------------------------------------------------------------------------
void EnsembleBuffers::ScissorRegion(int x, int y)
{
  vtkOpenGLState* state = this->Window->GetState();
  state->vtkglEnable(GL_SCISSOR_TEST);
  state->vtkglScissor(x + this->Region[0], y + this->Region[1],
    this->Region[2] - this->Region[0], this->Region[3] - this->Region[1]);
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

//------------------------------------------------------------------------------
void EnsembleBuffers::BindRegion(vtkOpenGLFramebufferObject* framebuffer)
{
  vtkOpenGLState* state = this->Window->GetState();
  framebuffer->Bind();
  framebuffer->ActivateDrawBuffers(1);
  state->vtkglViewport(0, 0, this->Size[0], this->Size[1]); // gl_FragCoord is the pixel
  this->ScissorRegion(0, 0);
  state->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
}

//------------------------------------------------------------------------------
vtkTextureObject* EnsembleBuffers::Mean()
{
  return this->MeanInParticles ? this->ParticleColor.GetPointer() : this->Sum.GetPointer();
}

//------------------------------------------------------------------------------
void EnsembleBuffers::ClearSum()
{
  this->MeanInParticles = false;
  vtkOpenGLState* state = this->Window->GetState();
  state->PushFramebufferBindings();
  this->BindRegion(this->SumFramebuffer);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  state->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void EnsembleBuffers::BeginRepetition()
{
  vtkOpenGLState* state = this->Window->GetState();
  state->PushFramebufferBindings();
  this->BindRegion(this->ParticleFramebuffer);
  state->vtkglClearDepth(1.0);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // The nearest particle wins; particles are opaque.
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthFunc(GL_LESS);
  state->vtkglDisable(GL_BLEND);
}

//------------------------------------------------------------------------------
void EnsembleBuffers::EndRepetition(bool accumulate)
{
  vtkOpenGLState* state = this->Window->GetState();
  this->MeanInParticles = !accumulate;
  if (!accumulate)
  {
    state->PopFramebufferBindings();
    return;
  }
  this->AccumulateParticles();
  state->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void EnsembleBuffers::AccumulateParticles()
{
  vtkOpenGLState* state = this->Window->GetState();
  ++this->AccumulationPasses;
  this->SumFramebuffer->Bind();
  this->SumFramebuffer->ActivateDrawBuffers(1);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
  if (!this->Accumulate)
  {
    this->Accumulate.reset(
      new vtkOpenGLQuadHelper(this->Window, nullptr, sptEnsembleAccumulateFS, ""));
  }
  else
  {
    this->Window->GetShaderCache()->ReadyShaderProgram(this->Accumulate->Program);
  }
  this->ParticleColor->Activate();
  this->Accumulate->Program->SetUniformi("particles", this->ParticleColor->GetTextureUnit());
  this->Accumulate->Render();
  this->ParticleColor->Deactivate();
}

//------------------------------------------------------------------------------
bool EnsembleBuffers::StoreParticleDepth(int slot)
{
  vtkOpenGLState* state = this->Window->GetState();
  state->PushFramebufferBindings();
  for (int i = 0; i < 4; ++i)
  {
    vtkTextureObject* texture = this->TrackDepths[i];
    if (texture->GetWidth() != static_cast<unsigned int>(this->Size[0]) ||
      texture->GetHeight() != static_cast<unsigned int>(this->Size[1]) || !texture->GetHandle())
    {
      texture->ReleaseGraphicsResources(this->Window);
      if (!AllocateFloatRGBA(texture, this->Window, this->Size[0], this->Size[1]))
      {
        state->PopFramebufferBindings();
        return false;
      }
      this->TrackDepthFramebuffers[i]->SetContext(this->Window);
      this->TrackDepthFramebuffers[i]->Bind();
      this->TrackDepthFramebuffers[i]->RemoveColorAttachment(0); // a new texture (Resize)
      this->TrackDepthFramebuffers[i]->AddColorAttachment(0, texture);
    }
  }
  this->BindRegion(this->TrackDepthFramebuffers[slot / 4]);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglDisable(GL_BLEND);
  const int channel = slot % 4;
  state->vtkglColorMask(channel == 0, channel == 1, channel == 2, channel == 3);
  if (!this->CopyDepth)
  {
    this->CopyDepth.reset(new vtkOpenGLQuadHelper(this->Window, nullptr, sptTrackDepthFS, ""));
  }
  else
  {
    this->Window->GetShaderCache()->ReadyShaderProgram(this->CopyDepth->Program);
  }
  this->ParticleDepth->Activate();
  this->CopyDepth->Program->SetUniformi("particleDepth", this->ParticleDepth->GetTextureUnit());
  this->CopyDepth->Render();
  this->ParticleDepth->Deactivate();
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->vtkglDepthMask(GL_TRUE);
  state->PopFramebufferBindings();
  return true;
}

//------------------------------------------------------------------------------
void EnsembleBuffers::BeginTrack()
{
  vtkOpenGLState* state = this->Window->GetState();
  this->MeanInParticles = false;
  ++this->TrackPasses;
  state->PushFramebufferBindings();
  this->BindRegion(this->SumFramebuffer);
  // Every segment in front of the particle adds its track: a sum, no order.
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
}

//------------------------------------------------------------------------------
void EnsembleBuffers::EndTrack()
{
  vtkOpenGLState* state = this->Window->GetState();
  state->vtkglDisable(GL_BLEND);
  state->vtkglDepthMask(GL_TRUE);
  state->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void EnsembleBuffers::ReadParticles(float* rgba, float* depth)
{
  // The particle framebuffer is bound (BeginRepetition); read its region.
  const int* r = this->Region;
  const int w = r[2] - r[0], h = r[3] - r[1];
  if (w <= 0 || h <= 0)
  {
    return;
  }
  this->ParticleFramebuffer->ActivateReadBuffer(0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(r[0], r[1], w, h, GL_RGBA, GL_FLOAT, rgba);
  glReadPixels(r[0], r[1], w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
}

//------------------------------------------------------------------------------
void EnsembleBuffers::WriteRegion(vtkTextureObject* texture, const float* rgba)
{
  const int* r = this->Region;
  const int w = r[2] - r[0], h = r[3] - r[1];
  if (w <= 0 || h <= 0)
  {
    return;
  }
  texture->Activate();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexSubImage2D(GL_TEXTURE_2D, 0, r[0], r[1], w, h, GL_RGBA, GL_FLOAT, rgba);
  texture->Deactivate();
}

//------------------------------------------------------------------------------
void EnsembleBuffers::AddToSum(const float* rgba)
{
  this->MeanInParticles = false;
  this->WriteRegion(this->ParticleColor, rgba);
  vtkOpenGLState* state = this->Window->GetState();
  state->PushFramebufferBindings();
  state->vtkglViewport(0, 0, this->Size[0], this->Size[1]);
  this->ScissorRegion(0, 0);
  this->AccumulateParticles();
  state->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void EnsembleBuffers::ReadCoverage(float* rgba)
{
  const int* r = this->Region;
  const int w = r[2] - r[0], h = r[3] - r[1];
  if (w <= 0 || h <= 0)
  {
    return;
  }
  vtkOpenGLState* state = this->Window->GetState();
  state->PushFramebufferBindings();
  this->CoverageFramebuffer->Bind();
  this->CoverageFramebuffer->ActivateReadBuffer(0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(r[0], r[1], w, h, GL_RGBA, GL_FLOAT, rgba);
  state->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void EnsembleBuffers::WriteCoverage(const float* rgba)
{
  this->WriteRegion(this->CoverageSum, rgba);
}

//------------------------------------------------------------------------------
bool EnsembleBuffers::BeginCoverage()
{
  vtkOpenGLState* state = this->Window->GetState();
  state->PushFramebufferBindings();
  if (this->CoverageSum->GetWidth() != static_cast<unsigned int>(this->Size[0]) ||
    this->CoverageSum->GetHeight() != static_cast<unsigned int>(this->Size[1]) ||
    !this->CoverageSum->GetHandle())
  {
    this->CoverageSum->ReleaseGraphicsResources(this->Window);
    if (!AllocateFloatRGBA(this->CoverageSum, this->Window, this->Size[0], this->Size[1]))
    {
      state->PopFramebufferBindings();
      return false;
    }
    this->CoverageFramebuffer->SetContext(this->Window);
    this->CoverageFramebuffer->Bind();
    this->CoverageFramebuffer->RemoveColorAttachment(0); // a new texture (Resize)
    this->CoverageFramebuffer->AddColorAttachment(0, this->CoverageSum);
  }
  ++this->CoveragePasses;
  this->BindRegion(this->CoverageFramebuffer);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  // Every segment adds its optical depth: a sum needs no order and no depth.
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
  return true;
}

//------------------------------------------------------------------------------
void EnsembleBuffers::EndCoverage()
{
  vtkOpenGLState* state = this->Window->GetState();
  state->vtkglDisable(GL_BLEND);
  state->vtkglDepthMask(GL_TRUE);
  state->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void EnsembleBuffers::Composite(int x, int y, float inverseCount)
{
  vtkOpenGLState* state = this->Window->GetState();
  if (this->Region[2] == 0)
  {
    return; // the volumes cover no pixel
  }
  state->vtkglViewport(x, y, this->Size[0], this->Size[1]);
  this->ScissorRegion(x, y);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglEnable(GL_BLEND);
  // Premultiplied "over": the mean particle colour already carries its coverage.
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  // One program per estimator family; only the one in use is compiled.
  std::unique_ptr<vtkOpenGLQuadHelper>& over = this->ExactCoverage ? this->OverCoverage : this->Over;
  if (!over)
  {
    std::string source = sptEnsembleCompositeFS;
    const std::string marker = "//SPT::Defines";
    source.replace(source.find(marker), marker.size(),
      this->ExactCoverage ? "#define SPT_EXACT_COVERAGE\n" : "");
    over.reset(new vtkOpenGLQuadHelper(this->Window, nullptr, source.c_str(), ""));
  }
  else
  {
    this->Window->GetShaderCache()->ReadyShaderProgram(over->Program);
  }
  vtkTextureObject* mean = this->Mean();
  mean->Activate();
  over->Program->SetUniformi("ensembleSum", mean->GetTextureUnit());
  if (this->ExactCoverage)
  {
    this->CoverageSum->Activate();
    over->Program->SetUniformi("coverageSum", this->CoverageSum->GetTextureUnit());
  }
  else
  {
    over->Program->SetUniformf("inverseCount", inverseCount);
  }
  over->Render();
  if (this->ExactCoverage)
  {
    this->CoverageSum->Deactivate();
  }
  mean->Deactivate();
  state->vtkglDepthMask(GL_TRUE);
}

//------------------------------------------------------------------------------
bool EnsembleBuffers::DownloadMean(vtkImageData* image, float inverseCount)
{
  if (!this->Window || this->Size[0] == 0)
  {
    return false;
  }
  const vtkIdType count = vtkIdType(this->Size[0]) * this->Size[1];
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(count);
  float* values = rgba->GetPointer(0);
  if (!DownloadRGBA(this->Mean(), this->Size, values))
  {
    return false;
  }
  std::vector<float> coverage;
  if (this->ExactCoverage)
  {
    coverage.resize(4 * count);
    if (!DownloadRGBA(this->CoverageSum, this->Size, coverage.data()))
    {
      return false;
    }
  }
  // Outside the region the passes never ran: the ensemble is zero there.
  const int* r = this->Region;
  for (int y = 0; y < this->Size[1]; ++y)
  {
    for (int x = 0; x < this->Size[0]; ++x)
    {
      const bool inside = x >= r[0] && x < r[2] && y >= r[1] && y < r[3];
      const vtkIdType index = 4 * (vtkIdType(y) * this->Size[0] + x);
      float* pixel = values + index;
      if (inside && this->ExactCoverage)
      {
        const float sum[4] = { pixel[0], pixel[1], pixel[2], pixel[3] };
        coverageRatioEstimate(sum, coverage.data() + index, pixel);
        continue;
      }
      for (int c = 0; c < 4; ++c)
      {
        pixel[c] = inside ? pixel[c] * inverseCount : 0.0f;
      }
    }
  }
  image->SetExtent(0, this->Size[0] - 1, 0, this->Size[1] - 1, 0, 0);
  image->GetPointData()->SetScalars(rgba);
  return true;
}

//------------------------------------------------------------------------------
std::size_t EnsembleBuffers::GetGPUBytes() const
{
  // Two depth (4 B) and two RGBA32F (16 B) textures per pixel, and the
  // coverage sum (16 B) once an exact-coverage estimator has used it.
  const int floatTextures = (this->CoverageSum->GetHandle() ? 3 : 2) +
    (this->TrackDepths[0]->GetHandle() ? 4 : 0); // and the track-length batch's depths
  return std::size_t(this->Size[0]) * this->Size[1] * (2 * 4 + floatTextures * 16);
}

//------------------------------------------------------------------------------
void EnsembleBuffers::ReleaseGraphicsResources(vtkWindow* window)
{
  this->OpaqueDepth->ReleaseGraphicsResources(window);
  this->ParticleColor->ReleaseGraphicsResources(window);
  this->ParticleDepth->ReleaseGraphicsResources(window);
  this->Sum->ReleaseGraphicsResources(window);
  this->CoverageSum->ReleaseGraphicsResources(window);
  this->CoverageFramebuffer->ReleaseGraphicsResources(window);
  for (int i = 0; i < 4; ++i)
  {
    this->TrackDepths[i]->ReleaseGraphicsResources(window);
    this->TrackDepthFramebuffers[i]->ReleaseGraphicsResources(window);
  }
  this->ParticleFramebuffer->ReleaseGraphicsResources(window);
  this->SumFramebuffer->ReleaseGraphicsResources(window);
  this->OpaqueFramebuffer->ReleaseGraphicsResources(window);
  if (this->Accumulate)
  {
    this->Accumulate->ReleaseGraphicsResources(window);
  }
  for (auto* quad : { &this->Over, &this->OverCoverage, &this->CopyDepth })
  {
    if (*quad)
    {
      (*quad)->ReleaseGraphicsResources(window);
    }
    quad->reset();
  }
  this->Accumulate.reset();
  this->Window = nullptr;
  this->Size[0] = this->Size[1] = 0;
  this->MeanInParticles = false;
}
}
