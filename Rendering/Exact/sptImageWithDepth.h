/**
 * @file sptImageWithDepth.h
 * @brief The GL side of vtkExactTetrahedraMapper: reads the opaque scene's
 *        depth back from the window, and draws a float RGBA image with a
 *        depth per pixel over the viewport (glsl/sptImageWithDepthFS.glsl).
 *
 * The image may be coarser than the viewport (blocks of pixels while
 * interacting): it is then stretched over it with nearest filtering.
 */
#ifndef sptImageWithDepth_h
#define sptImageWithDepth_h

#include "vtkNew.h"
#include "vtkTextureObject.h"

#include <memory>
#include <vector>

class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkWindow;

namespace spt
{
class ImageWithDepth
{
public:
  ImageWithDepth();
  ~ImageWithDepth();

  /**
   * Window depths ([0, 1]) of framebuffer's pixels (the scene's, which the
   * renderer drew into) in the rectangle (x, y, width, height), row by row
   * from the bottom. False when they cannot be read (a multisampled
   * framebuffer, whose depth glReadPixels cannot resolve).
   */
  static bool ReadDepth(
    int x, int y, int width, int height, std::vector<float>& depth, unsigned int framebuffer);

  /**
   * Draws rgba (premultiplied, imageWidth x imageHeight x 4) at depth (window
   * depth per pixel) over the viewport (x, y, width, height) of window, each
   * image pixel covering pixelSize x pixelSize viewport pixels. The window's
   * GL state is restored. False when the textures could not be made.
   */
  bool Draw(vtkOpenGLRenderWindow* window, int x, int y, int width, int height, int imageWidth,
    int imageHeight, int pixelSize, const float* rgba, const float* depth);

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkNew<vtkTextureObject> Color;
  vtkNew<vtkTextureObject> Depth;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
};
}

#endif
