// The track-length estimator's part of spt::EnsembleBuffers: the batch of
// repetitions' particle depths (allocated on first use) and the additive
// track pass's framebuffer state (sptTrackLength.h).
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

#include "sptTrackDepthFS.h"

#include <vector>

namespace spt
{
//------------------------------------------------------------------------------
bool EnsembleBuffers::AllocateParticleDepths()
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
  state->PopFramebufferBindings();
  return true;
}

//------------------------------------------------------------------------------
bool EnsembleBuffers::WriteParticleDepths(const float* depths, int count)
{
  if (!this->AllocateParticleDepths())
  {
    return false;
  }
  const std::size_t n = static_cast<std::size_t>(this->GetRegionPixels());
  std::vector<float> rgba(4 * n);
  for (int i = 0; 4 * i < count; ++i)
  {
    // Slot 4 i + c into channel c; slots past count read as "no particle".
    for (int c = 0; c < 4; ++c)
    {
      const int slot = 4 * i + c;
      for (std::size_t p = 0; p < n; ++p)
      {
        rgba[4 * p + c] = slot < count ? depths[n * slot + p] : 1.0f;
      }
    }
    this->WriteRegion(this->TrackDepths[i], rgba.data());
  }
  return true;
}

//------------------------------------------------------------------------------
bool EnsembleBuffers::StoreParticleDepth(int slot)
{
  if (!this->AllocateParticleDepths())
  {
    return false;
  }
  vtkOpenGLState* state = this->Window->GetState();
  state->PushFramebufferBindings();
  // The depth into channel slot % 4 of texture slot / 4 (the colour mask).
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
  // Every segment in front of a particle adds its track: a sum, no order.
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
}
