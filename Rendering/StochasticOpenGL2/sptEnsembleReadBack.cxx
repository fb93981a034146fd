// Host read-back of spt::EnsembleBuffers for parallel depth compositing
// (sptDistributedEnsemble.h): the particles of a repetition and the coverage
// sum read into host memory, and what the ranks composited written back.
#include "sptEnsembleBuffers.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

namespace spt
{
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
  if (rgba) // (the track-length estimator needs the depth only)
  {
    glReadPixels(r[0], r[1], w, h, GL_RGBA, GL_FLOAT, rgba);
  }
  glReadPixels(r[0], r[1], w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
}

//------------------------------------------------------------------------------
void EnsembleBuffers::ReadRegion(vtkOpenGLFramebufferObject* framebuffer, float* rgba)
{
  const int* r = this->Region;
  const int w = r[2] - r[0], h = r[3] - r[1];
  if (w <= 0 || h <= 0)
  {
    return;
  }
  vtkOpenGLState* state = this->Window->GetState();
  state->PushFramebufferBindings();
  framebuffer->Bind();
  framebuffer->ActivateReadBuffer(0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(r[0], r[1], w, h, GL_RGBA, GL_FLOAT, rgba);
  state->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void EnsembleBuffers::ReadSum(float* rgba)
{
  this->ReadRegion(this->SumFramebuffer, rgba);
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
  this->ReadRegion(this->CoverageFramebuffer, rgba);
}

//------------------------------------------------------------------------------
void EnsembleBuffers::WriteCoverage(const float* rgba)
{
  this->WriteRegion(this->CoverageSum, rgba);
}

}
