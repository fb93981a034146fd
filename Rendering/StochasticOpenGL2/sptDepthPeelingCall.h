/**
 * @file sptDepthPeelingCall.h
 * @brief A volume mapper's Render() as VTK's dual depth peeling calls it: the
 *        volume goes into the peel's front layer once per frame, so that the
 *        image is that of UseDepthPeelingForVolumes(0) (docs/depth-peeling.md).
 *
 * With UseDepthPeeling(1), UseDepthPeelingForVolumes(1) and translucent
 * geometry in the renderer, vtkDualDepthPeelingPass calls every volume's
 * mapper inside its peel: first once with its "Back" and "front source"
 * layers as draw buffers 0 and 1 (the volume outside the translucent range),
 * then once per peel and once more for the leftovers, each time into its own
 * viewport-sized RGBA8 framebuffer with no depth buffer, under GL_MAX
 * blending. VTK's ray caster splits its rays at the peel's depths; the
 * project's mappers cannot (a mean of particles has no depth). So, on the
 * first call of a peeling frame, the mapper draws its whole image into the
 * front layer (draw buffer 1) with "over", as the frontmost layer, and draws
 * nothing on the later calls. The peel then under-blends every translucent
 * layer beneath it: the frame is the volume over the translucent geometry
 * over the opaque scene, exactly the order of UseDepthPeelingForVolumes(0).
 * The opaque depth is read from the window's framebuffer (still the bound
 * read framebuffer: the peel binds only its draw framebuffer).
 *
 * One object per Render() call, made first; it restores what it changed when
 * it goes. Outside a peel it only makes the blend equation GL_FUNC_ADD for
 * the call (and restores it), which the mappers' passes assume.
 */
#ifndef sptDepthPeelingCall_h
#define sptDepthPeelingCall_h

#include "sptRenderingStochasticOpenGL2Module.h" // For export macro

#include "vtkType.h"

class vtkObject;
class vtkOpenGLRenderWindow;
class vtkVolume;

namespace spt
{
class SPTRENDERINGSTOCHASTICOPENGL2_EXPORT DepthPeelingCall
{
public:
  /// What a mapper keeps between calls: the peeling frame it drew last.
  struct Record
  {
    const void* Keys = nullptr; // the volume's property keys
    vtkMTimeType Frame = 0;     // their time, new each peeling frame
    bool Warned = false;
  };

  /// mapper (for errors) draws volume into window (none: nothing to do);
  /// record is the mapper's.
  DepthPeelingCall(vtkObject* mapper, vtkOpenGLRenderWindow* window, vtkVolume* volume,
    Record& record);
  ~DepthPeelingCall();
  DepthPeelingCall(const DepthPeelingCall&) = delete;
  DepthPeelingCall& operator=(const DepthPeelingCall&) = delete;

  /// Whether the dual depth peeling's volumetric pass makes this call.
  bool InPeel() const { return this->Peel; }
  /// False where the mapper must draw nothing: a later call of a peeling
  /// frame that already holds the volume (or an unknown peel layout).
  bool Draws() const { return this->Draw; }
  /// The origin of the mapper's image in the bound draw framebuffer: the
  /// peel's buffers are the viewport's size, at (0, 0).
  int TargetX(int x) const { return this->Peel ? 0 : x; }
  int TargetY(int y) const { return this->Peel ? 0 : y; }
  /// The framebuffer that holds the scene's opaque depth: in a peel the bound
  /// read framebuffer (the window's), else the bound draw framebuffer.
  unsigned int SceneFramebuffer() const { return this->Scene; }

private:
  vtkOpenGLRenderWindow* Window;
  bool Peel = false;
  bool Draw = true;
  bool Redirected = false; // draw buffers set to the front layer alone
  bool CullFace = false;
  unsigned int Scene = 0;
  unsigned int DrawBuffers[2] = { 0, 0 };
  int BlendEquation[2] = { 0, 0 }; // RGB, alpha
};
}

#endif
