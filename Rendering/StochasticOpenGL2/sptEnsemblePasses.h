/**
 * @file sptEnsemblePasses.h
 * @brief The GL passes of one frame of vtkOpenGLStochasticTetrahedraMapper,
 *        in their order, once the frame is planned (sptFramePlan.h) and, in
 *        parallel, agreed on by the ranks:
 *
 * 1. the float sum cleared and the opaque scene's depth captured (if needed);
 * 2. the analytic-coverage pass (once per ensemble): every segment's optical
 *    depth summed along each ray, reduced across the ranks in parallel;
 * 3. the repetitions: one sample of the particle model each, every volume's
 *    cells and the translucent surfaces in the same depth test, added to the
 *    sum (or composited across the ranks first); with the track-length
 *    estimator, their depths are kept instead and every batch of up to 16
 *    ends with the track pass (DrawTrack) adding its tracks to the sum;
 * 4. the estimator's image blended over the scene (rank 0 only in parallel).
 *
 * Once the ranks agreed, every rank runs every collective of the frame
 * whatever fails on it (a failure only makes its image incomplete and is
 * reported); serial frames stop at the first failure.
 *
 * GL state: the passes set viewport, scissor, blending, depth and culling;
 * Run() restores VTK's state before it returns.
 */
#ifndef sptEnsemblePasses_h
#define sptEnsemblePasses_h

#include "sptFramePlan.h"

#include "vtkNew.h"

#include <functional>
#include <string>
#include <vector>

class vtkCamera;
class vtkMatrix4x4;
class vtkMultiProcessController;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;

namespace spt
{
class DistributedEnsemble;
class EnsembleBuffers;
class GPUVolume;
class TranslucentSurfaces;

/// Everything one frame's passes need.
struct EnsembleFrame
{
  /// One drawn volume: its cells on the GPU and its matrix (model to world).
  struct Volume
  {
    GPUVolume* Cells;
    vtkMatrix4x4* Matrix;
  };

  FramePlan Plan;
  vtkOpenGLRenderWindow* Window = nullptr;
  vtkCamera* Camera = nullptr;
  double AspectRatio = 1.0; ///< the renderer's tiled aspect ratio
  int Origin[2] = { 0, 0 }; ///< the viewport's lower left corner in the window
  /// Where the image goes in the bound draw framebuffer: Origin, or (0, 0)
  /// inside VTK's depth peeling, whose buffers are the viewport's size
  /// (sptDepthPeelingCall.h).
  int TargetOrigin[2] = { 0, 0 };
  int Size[2] = { 0, 0 };   ///< the viewport's size
  unsigned int Seed = 0;
  std::vector<Volume> Volumes;
  bool Surfaces = false;                ///< translucent actors to draw
  vtkShaderProgram* Program = nullptr;  ///< the particle program (nullptr: no cells)
  vtkShaderProgram* Coverage = nullptr; ///< the coverage program, when the plan has the pass
  vtkShaderProgram* Track = nullptr;    ///< the track-length program, when the plan has it (and cells)
  int FirstRepetition = 0;              ///< the ensemble's count before this frame
  int CellOffset = 0;                   ///< this rank's first cell number
  vtkMultiProcessController* Controller = nullptr; ///< non-null in parallel
  int Compositing = 0; ///< vtkStochasticTetrahedraMapper::ParallelCompositingModes
  std::vector<HalfSpace> Clip; ///< the mapper's clipping planes (world), for every volume

  /// Whether the frame draws (or, in parallel, takes part in) repetitions.
  bool DrawsRepetitions() const
  {
    return this->Plan.Repetitions > 0 && (this->Plan.Anything || this->Controller);
  }
};

class EnsemblePasses
{
public:
  EnsemblePasses(
    EnsembleBuffers& ensemble, TranslucentSurfaces& surfaces, DistributedEnsemble& distributed);
  ~EnsemblePasses();

  /// Gives the program of a variant (the mapper's test hook for the coverage pass).
  using ProgramSource =
    std::function<vtkShaderProgram*(vtkOpenGLRenderWindow*, const ShaderVariant&)>;

  /**
   * Readies what frame's passes need and could fail to get, before the ranks
   * agree: the particle program, and the coverage pass's program (from
   * coverageProgram) and buffer. In parallel the agreement may restart a
   * kept ensemble, so the coverage pass is readied whenever the estimator
   * has one. False, with the error (one sentence), when one fails.
   */
  bool Ready(EnsembleFrame& frame, const ProgramSource& coverageProgram, std::string& error);

  /**
   * The program of variant, bound: sptStochasticTetrahedraFS.glsl (or the
   * raster limit's) with the variant's #defines, compiled once per variant
   * by the window's shader cache; nullptr when it does not compile.
   */
  vtkShaderProgram* ReadyProgram(vtkOpenGLRenderWindow* window, const ShaderVariant& variant);

  /// The #define lines of the last program readied (empty before).
  const std::string& GetShaderDefines() const { return this->ShaderDefines; }

  /**
   * Runs the frame's passes; false, with the errors in errors (one sentence
   * each), when something failed (serial: nothing more is drawn; parallel:
   * the collectives still run). secondsPerRepetition: the measured time of
   * a repetition (0 when none ran).
   */
  bool Run(const EnsembleFrame& frame, std::vector<std::string>& errors, double& secondsPerRepetition);

private:
  bool DrawCoverage(const EnsembleFrame& frame, std::vector<std::string>& errors);
  bool DrawRepetitions(
    const EnsembleFrame& frame, std::vector<std::string>& errors, double& secondsPerRepetition);
  /// The track-length pass over the batch of count repetitions from first.
  bool DrawTrack(const EnsembleFrame& frame, int count, int first);
  /// The camera's and viewport's uniforms of program (bound).
  void SetViewUniforms(const EnsembleFrame& frame, vtkShaderProgram* program, const ShaderVariant& of);
  /// The clipping planes in eye coordinates (SPT_CLIP_PLANES).
  void SetClipUniforms(const EnsembleFrame& frame, vtkShaderProgram* program);
  /// Every volume's cells with program (bound and set up).
  void DrawVolumes(const EnsembleFrame& frame, vtkShaderProgram* program, const ShaderVariant& of);
  /// The translucent actors, into the same buffer; false when their shader failed.
  bool DrawSurfaces(const EnsembleFrame& frame, const ShaderVariant& of, int repetition,
    vtkTextureObject* const* particleDepths = nullptr);

  EnsembleBuffers& Ensemble;
  TranslucentSurfaces& Surfaces;
  DistributedEnsemble& Distributed;
  std::string ShaderDefines;
  vtkNew<vtkMatrix4x4> EyeToClip; // of the frame being run
  vtkNew<vtkMatrix4x4> ClipToEye;
};
}

#endif
