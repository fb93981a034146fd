/**
 * @file sptEnsembleTextures.h
 * @brief Allocation of the ensemble's textures (float RGBA, and depth in a
 *        given GL format), shared by the files of spt::EnsembleBuffers.
 */
#ifndef sptEnsembleTextures_h
#define sptEnsembleTextures_h

class vtkOpenGLRenderWindow;
class vtkTextureObject;

namespace spt
{
/// A w x h RGBA32F texture, nearest filtering.
bool AllocateFloatRGBA(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int w, int h);
/// A w x h depth texture of vtkTextureObject's depth format (Fixed16 ... Float32).
bool AllocateDepth(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int w, int h, int format);
/// (Re)allocates texture as a depth (or depth-stencil) texture of GL internal format format.
bool AllocateDepthAs(
  vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int w, int h, unsigned int format);
}

#endif
