#include "sptDepthPeelingCall.h"

#include "vtkDualDepthPeelingPass.h"
#include "vtkInformation.h"
#include "vtkObject.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkVolume.h"
#include "vtk_glew.h"

namespace spt
{
namespace
{
/// Whether keys hold a dual depth peeling pass that peels volumes: then only
/// its volumetric pass draws the volume (vtkDualDepthPeelingPass::PreRender
/// sets the key on every prop for the length of its Render()).
bool PeelsVolumes(vtkInformation* keys)
{
  if (!keys || !keys->Has(vtkOpenGLRenderPass::RenderPasses()))
  {
    return false;
  }
  const int count = keys->Length(vtkOpenGLRenderPass::RenderPasses());
  for (int i = 0; i < count; ++i)
  {
    auto* pass =
      vtkDualDepthPeelingPass::SafeDownCast(keys->Get(vtkOpenGLRenderPass::RenderPasses(), i));
    if (pass && pass->GetVolumetricPass())
    {
      return true;
    }
  }
  return false;
}
}

//------------------------------------------------------------------------------
DepthPeelingCall::DepthPeelingCall(
  vtkObject* mapper, vtkOpenGLRenderWindow* window, vtkVolume* volume, Record& record)
  : Window(window)
{
  if (!window)
  {
    return; // the mapper reports it
  }
  vtkOpenGLState* state = window->GetState();
  glGetIntegerv(GL_BLEND_EQUATION_RGB, &this->BlendEquation[0]);
  glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &this->BlendEquation[1]);
  // The mappers' passes add and blend "over"; the peel leaves GL_MAX set.
  state->vtkglBlendEquation(GL_FUNC_ADD);

  vtkInformation* keys = volume ? volume->GetPropertyKeys() : nullptr;
  this->Peel = PeelsVolumes(keys);
  GLint binding = 0;
  glGetIntegerv(this->Peel ? GL_READ_FRAMEBUFFER_BINDING : GL_DRAW_FRAMEBUFFER_BINDING, &binding);
  this->Scene = static_cast<unsigned int>(binding);
  if (!this->Peel)
  {
    return;
  }
  // One peeling frame sets the keys anew (PreRender appends the pass, Prepare
  // sets GLDepthMaskOverride; Finalize removes both), and nothing changes
  // them between its calls: their time tells the frame.
  if (record.Keys == keys && record.Frame == keys->GetMTime())
  {
    this->Draw = false; // the volume is in this frame's front layer already
    return;
  }
  record.Keys = keys;
  record.Frame = keys->GetMTime();

  // The first call draws into (Back, front source) as draw buffers 0 and 1.
  GLint buffers[2] = { GL_NONE, GL_NONE };
  glGetIntegerv(GL_DRAW_BUFFER0, &buffers[0]);
  glGetIntegerv(GL_DRAW_BUFFER1, &buffers[1]);
  if (binding == 0 || buffers[0] != GL_COLOR_ATTACHMENT0 || buffers[1] != GL_COLOR_ATTACHMENT1)
  {
    this->Draw = false;
    if (!record.Warned)
    {
      vtkErrorWithObjectMacro(mapper,
        "Depth peeling of volumes: this VTK's peel has an unknown layout; the volume is not drawn. "
        "Use vtkRenderer::UseDepthPeelingForVolumesOff().");
      record.Warned = true;
    }
    return;
  }
  this->DrawBuffers[0] = static_cast<unsigned int>(buffers[0]);
  this->DrawBuffers[1] = static_cast<unsigned int>(buffers[1]);
  unsigned int front = GL_COLOR_ATTACHMENT1;
  state->vtkglDrawBuffers(1, &front); // the composite's output 0 goes to the front layer
  this->Redirected = true;
  this->CullFace = state->GetEnumState(GL_CULL_FACE);
  state->vtkglDisable(GL_CULL_FACE); // the peel culls its volumes' back faces
}

//------------------------------------------------------------------------------
DepthPeelingCall::~DepthPeelingCall()
{
  if (!this->Window)
  {
    return;
  }
  vtkOpenGLState* state = this->Window->GetState();
  if (this->Redirected)
  {
    state->vtkglDrawBuffers(2, this->DrawBuffers);
    if (this->CullFace)
    {
      state->vtkglEnable(GL_CULL_FACE);
    }
  }
  state->vtkglBlendEquationSeparate(
    static_cast<unsigned int>(this->BlendEquation[0]), static_cast<unsigned int>(this->BlendEquation[1]));
}
}
