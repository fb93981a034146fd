// The exact-coverage sum of spt::EnsembleBuffers: its allocation (on first
// use) and the additive pass's framebuffer state.
#include "sptEnsembleBuffers.h"

#include "sptEnsembleTextures.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

namespace spt
{
//------------------------------------------------------------------------------
bool EnsembleBuffers::AllocateCoverage()
{
  if (this->CoverageSum->GetWidth() == static_cast<unsigned int>(this->Size[0]) &&
    this->CoverageSum->GetHeight() == static_cast<unsigned int>(this->Size[1]) &&
    this->CoverageSum->GetHandle())
  {
    return true;
  }
  vtkOpenGLState* state = this->Window->GetState();
  state->PushFramebufferBindings();
  this->CoverageSum->ReleaseGraphicsResources(this->Window);
  const bool allocated =
    AllocateFloatRGBA(this->CoverageSum, this->Window, this->Size[0], this->Size[1]);
  if (allocated)
  {
    this->CoverageFramebuffer->SetContext(this->Window);
    this->CoverageFramebuffer->Bind();
    this->CoverageFramebuffer->RemoveColorAttachment(0); // a new texture (Resize)
    this->CoverageFramebuffer->AddColorAttachment(0, this->CoverageSum);
  }
  state->PopFramebufferBindings();
  return allocated;
}

//------------------------------------------------------------------------------
void EnsembleBuffers::BeginCoverage()
{
  vtkOpenGLState* state = this->Window->GetState();
  state->PushFramebufferBindings();
  ++this->CoveragePasses;
  this->BindRegion(this->CoverageFramebuffer);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  // Every segment adds its optical depth: a sum needs no order and no depth.
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
}

//------------------------------------------------------------------------------
void EnsembleBuffers::EndCoverage()
{
  vtkOpenGLState* state = this->Window->GetState();
  state->vtkglDisable(GL_BLEND);
  state->vtkglDepthMask(GL_TRUE);
  state->PopFramebufferBindings();
}

}
