/**
 * @file sptEnsembleTextures.h
 * @brief Allocation of the ensemble's textures (float RGBA, and depth in a
 *        given GL format), shared by the files of spt::EnsembleBuffers and
 *        the float tables of spt::GPUVolume.
 */
#ifndef sptEnsembleTextures_h
#define sptEnsembleTextures_h

class vtkOpenGLRenderWindow;
class vtkTextureObject;

namespace spt
{
/// Sets texture up as RGBA32F with nearest filtering in window's context
/// (its storage comes after: Allocate2D, Create2DFromRaw).
void SetUpFloatRGBA(vtkTextureObject* texture, vtkOpenGLRenderWindow* window);
/// A w x h RGBA32F texture, nearest filtering.
bool AllocateFloatRGBA(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int w, int h);
/// A w x h depth texture of vtkTextureObject's depth format (Fixed16 ... Float32).
bool AllocateDepth(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int w, int h, int format);
/// (Re)allocates texture as a depth (or depth-stencil) texture of GL internal format format.
bool AllocateDepthAs(
  vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int w, int h, unsigned int format);
}

#endif
