/**
 * @file sptTranslucentSurfaces.h
 * @brief The translucent actors a stochastic mapper draws in its own buffer
 *        (vtkStochasticTetrahedraMapper::AddTranslucentActor): their
 *        GPU buffers, their shader (sptTranslucentSurfaceFS.glsl), what of
 *        them the ensemble depends on, and the warnings for what the
 *        stochastic path does not reproduce.
 *
 * The mapper calls Prepare() once per render, then draws the surfaces in
 * each repetition after the cells, into the same particle buffer and depth
 * test, and in the analytic-coverage pass after the cells' optical depths. A
 * scene without translucent actors runs none of it: no program, no pass,
 * no upload (GetShaderDefines() stays empty, GetNumberOfDraws() 0).
 */
#ifndef sptTranslucentSurfaces_h
#define sptTranslucentSurfaces_h

#include "sptSurfaceBuffers.h"

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

class vtkActor;
class vtkActorCollection;
class vtkMatrix4x4;
class vtkObject;
class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

namespace spt
{
struct EnsembleKey;
struct ShaderVariant;

class TranslucentSurfaces
{
public:
  TranslucentSurfaces();
  ~TranslucentSurfaces();

  /**
   * The visible actors of actors, uploaded (cached): reports through reporter
   * (the mapper) an actor that cannot be drawn (error, left out) and, once
   * per actor, what is drawn otherwise than VTK would (lighting, textures, a
   * wireframe or points representation: drawn flat, as surfaces) and an actor
   * that the renderer draws as well. False when none is left to draw.
   */
  bool Prepare(vtkOpenGLRenderWindow* window, vtkRenderer* renderer, vtkActorCollection* actors,
    vtkObject* reporter);

  bool IsEmpty() const { return this->Drawn.empty(); }

  /// What the ensemble depends on: each drawn actor, its data and matrix.
  void AddToKey(EnsembleKey& key) const;

  /// The drawn actors' bounds after their matrices (world), in bounds[6]; false when none.
  bool GetBounds(double bounds[6]) const;

  /**
   * Draws every drawn actor with the surface program of variant (its
   * SPT_STRATIFIED, SPT_OPAQUE_DEPTH, SPT_COVERAGE_PASS and SPT_TRACK_PASS,
   * which reads the four particleDepths of a batch of `repetition`
   * repetitions: EnsembleBuffers::GetParticleDepths), in the framebuffer and
   * state the caller set up. False when the program did not compile.
   */
  bool Draw(vtkOpenGLRenderWindow* window, const ShaderVariant& variant, vtkMatrix4x4* eyeToClip,
    vtkMatrix4x4* worldToEye, vtkTextureObject* opaqueDepth, int repetition, unsigned int seed,
    vtkTextureObject* const* particleDepths = nullptr);

  /// The number of the first triangle drawn (spt::firstSurfaceTriangle: a rank's own range).
  void SetFirstTriangle(unsigned int first) { this->FirstTriangle = first; }

  /// The #define lines of the last surface program readied; empty if none was.
  const std::string& GetShaderDefines() const { return this->ShaderDefines; }
  /// Draw passes over the surfaces since construction (one per repetition and coverage pass).
  long long GetNumberOfDraws() const { return this->Draws; }
  long long GetNumberOfUploads() const;
  vtkIdType GetNumberOfTriangles() const;
  std::size_t GetGPUBytes() const;
  void ReleaseGraphicsResources(vtkWindow* window);

private:
  std::map<vtkActor*, std::unique_ptr<SurfaceBuffers>> Buffers;
  std::vector<vtkActor*> Drawn;
  std::set<vtkActor*> Warned;
  std::string ShaderDefines;
  long long Draws = 0;
  unsigned int FirstTriangle = 0;
  long long RetiredUploads = 0; // of buffers whose actors are gone
};
}

#endif
