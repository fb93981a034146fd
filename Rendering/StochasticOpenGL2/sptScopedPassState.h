/**
 * @file sptScopedPassState.h
 * @brief The GL state the project's passes change (viewport, scissor,
 *        blending, depth test and writes, culling), saved when a pass
 *        begins and given back to VTK when it returns, whichever way.
 *
 * Used by the stochastic mapper's passes and by the exact mapper's image
 * blend: VTK's vtkOpenGLState caches its state, so whatever a pass sets
 * must come back as it was.
 */
#ifndef sptScopedPassState_h
#define sptScopedPassState_h

#include "vtkOpenGLState.h"
#include "vtk_glew.h"

namespace spt
{
struct ScopedPassState
{
  explicit ScopedPassState(vtkOpenGLState* state)
    : Viewport(state)
    , Scissor(state)
    , Blend(state)
    , DepthMask(state)
    , DepthFunc(state)
    , DepthTest(state, GL_DEPTH_TEST)
    , Blending(state, GL_BLEND)
    , Culling(state, GL_CULL_FACE)
    , ScissorTest(state, GL_SCISSOR_TEST)
  {
  }

  vtkOpenGLState::ScopedglViewport Viewport;
  vtkOpenGLState::ScopedglScissor Scissor;
  vtkOpenGLState::ScopedglBlendFuncSeparate Blend;
  vtkOpenGLState::ScopedglDepthMask DepthMask;
  vtkOpenGLState::ScopedglDepthFunc DepthFunc;
  vtkOpenGLState::ScopedglEnableDisable DepthTest;
  vtkOpenGLState::ScopedglEnableDisable Blending;
  vtkOpenGLState::ScopedglEnableDisable Culling;
  vtkOpenGLState::ScopedglEnableDisable ScissorTest;
};
}

#endif
