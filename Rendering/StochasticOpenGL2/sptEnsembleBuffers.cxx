#include "sptEnsembleBuffers.h"

#include "sptEnsembleTextures.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "sptEnsembleAccumulateFS.h"
#include "sptEnsembleCompositeFS.h"

#include <algorithm>
#include <string>

// The particle and sum passes; the other jobs of spt::EnsembleBuffers are in
// sptEnsembleOpaqueDepth.cxx, sptEnsembleCoverage.cxx, sptEnsembleReadBack.cxx
// and sptEnsembleDownload.cxx.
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
  std::unique_ptr<vtkOpenGLQuadHelper>& over = this->AnalyticCoverage ? this->OverCoverage : this->Over;
  if (!over)
  {
    std::string source = sptEnsembleCompositeFS;
    const std::string marker = "//SPT::Defines";
    source.replace(source.find(marker), marker.size(),
      this->AnalyticCoverage ? "#define SPT_ANALYTIC_COVERAGE\n" : "");
    over.reset(new vtkOpenGLQuadHelper(this->Window, nullptr, source.c_str(), ""));
  }
  else
  {
    this->Window->GetShaderCache()->ReadyShaderProgram(over->Program);
  }
  vtkTextureObject* mean = this->Mean();
  mean->Activate();
  over->Program->SetUniformi("ensembleSum", mean->GetTextureUnit());
  if (this->AnalyticCoverage)
  {
    this->CoverageSum->Activate();
    over->Program->SetUniformi("coverageSum", this->CoverageSum->GetTextureUnit());
  }
  else
  {
    over->Program->SetUniformf("inverseCount", inverseCount);
  }
  over->Render();
  if (this->AnalyticCoverage)
  {
    this->CoverageSum->Deactivate();
  }
  mean->Deactivate();
  state->vtkglDepthMask(GL_TRUE);
}

//------------------------------------------------------------------------------
std::size_t EnsembleBuffers::GetGPUBytes() const
{
  // Two depth (4 B) and two RGBA32F (16 B) textures per pixel, and the
  // coverage sum (16 B) once an analytic-coverage estimator has used it.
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
