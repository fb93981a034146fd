/**
 * @class   vtkOpenGLStochasticTetrahedraMapper
 * @brief   OpenGL2 implementation of vtkStochasticTetrahedraMapper.
 *
 * Returned by vtkStochasticTetrahedraMapper::New() through VTK's object
 * factory once SPT::RenderingStochasticOpenGL2 is loaded. Render() runs the
 * algorithm in the order it happens (design note: docs/mapper.md):
 *
 * 1. the input becomes tetrahedra and scalars (spt::BuildTetrahedralMesh,
 *    cached until the input or the array selection changes);
 * 2. the property becomes tables of S(s), sigma(s), c(s) (cached per property);
 * 3. the frame is planned without GL (sptFramePlan.h: the shader variant,
 *    whether the ensemble is kept, the repetitions) and its programs readied;
 *    in parallel the ranks agree on it (sptDistributedEnsemble.h);
 * then the passes (sptEnsemblePasses.h):
 * 4. the scene's opaque depth is captured, if the renderer has opaque
 *    geometry, and with an analytic-coverage estimator, once per ensemble,
 *    every cell's optical depth along each ray is summed in one additive pass;
 * 5. per repetition: every cell's back faces are rasterized, each fragment
 *    intersects its own ray with its cell and becomes a particle or not
 *    (sptStochasticTetrahedraFS.glsl), and the particles are added to a float sum;
 * 6. the estimator's image (the mean, or the particles' colour times the
 *    analytic coverage) is blended over the scene.
 *
 * It specializes to the scene (docs/mapper.md): one shader variant per set of
 * features in use (sptShaderVariant.h; GetShaderDefines()), no float sum for
 * a single repetition without progressive refinement, every full-viewport
 * pass scissored to the inputs' screen rectangle (GetScreenRegion()), and no
 * upload unless the data or the tables' contents changed (the upload
 * counters).
 *
 * GL objects live in spt::CellBuffers and spt::EnsembleBuffers and are freed
 * by ReleaseGraphicsResources().
 *
 * @sa vtkStochasticTetrahedraMapper
 */
#ifndef vtkOpenGLStochasticTetrahedraMapper_h
#define vtkOpenGLStochasticTetrahedraMapper_h

#include "sptRenderingStochasticOpenGL2Module.h" // For export macro
#include "vtkStochasticTetrahedraMapper.h"

#include <memory> // For the internals
#include <string> // For GetShaderDefines

class vtkCamera;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
namespace spt
{
struct EnsembleFrame;
struct FrameSettings;
struct ShaderVariant;
}

class SPTRENDERINGSTOCHASTICOPENGL2_EXPORT vtkOpenGLStochasticTetrahedraMapper
  : public vtkStochasticTetrahedraMapper
{
public:
  static vtkOpenGLStochasticTetrahedraMapper* New();
  vtkTypeMacro(vtkOpenGLStochasticTetrahedraMapper, vtkStochasticTetrahedraMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(vtkRenderer* renderer, vtkVolume* volume) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  bool GetLastImage(vtkImageData* image) override;

  ///@{
  /**
   * The most cells uploaded in one texture buffer and drawn in one call; 0
   * (the default) means as many as the context's texture buffers hold
   * (GL_MAX_TEXTURE_BUFFER_SIZE / 5 cells: 26.8 M on Mesa llvmpipe). Larger
   * meshes are uploaded and drawn in several batches with the same image.
   * Set lower to bound the size of single GPU allocations.
   */
  vtkSetClampMacro(MaximumCellsPerBatch, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaximumCellsPerBatch, vtkIdType);
  ///@}

  /// Batches the last render drew, over all inputs (see MaximumCellsPerBatch).
  vtkGetMacro(NumberOfCellBatches, int);

  /**
   * What the mapper leaves out when a scene does not need it (docs/mapper.md,
   * "Leaving out what a scene does not need"): each bit on (the default: all)
   * lets it specialize, each bit off makes it run the general path for that
   * part, with the same image.
   */
  enum Specialization
  {
    CullTransparentCells = 1,   ///< cells whose scalar range has zero opacity: not uploaded
    ShaderVariants = 2,         ///< no opaque depth, cell-scalar and offset code unless needed
    DirectSingleRepetition = 4, ///< LR 1 without refinement: no float sum, no accumulation
    ScreenRegion = 8,           ///< passes scissored to the volumes' screen rectangle
    UploadCache = 16,           ///< nothing re-uploaded unless its data changed
    AllSpecializations = 31
  };

  ///@{
  /**
   * Benchmark aid: the specializations in use, a combination of
   * Specialization bits (default AllSpecializations). spt-bench turns them
   * off one at a time to show what each saves; there is no other reason to.
   */
  vtkSetClampMacro(Specializations, int, 0, AllSpecializations);
  vtkGetMacro(Specializations, int);
  ///@}

  ///@{
  /**
   * Benchmark aid, off by default: draws the same proxy geometry (the same
   * vertex shader, draw calls, depth test and repetitions) with a trivial
   * fragment shader (a constant colour at gl_FragCoord's depth), so a frame
   * costs what rasterizing the cells alone costs: the lower bound a
   * repetition can reach. The image is meaningless while it is on.
   */
  vtkSetMacro(RasterLimitMode, bool);
  vtkGetMacro(RasterLimitMode, bool);
  vtkBooleanMacro(RasterLimitMode, bool);
  ///@}

  ///@{
  /**
   * Test aid, off by default: every fragment of the particle pass writes the
   * random number it drew, its cell number and its repetition, (u, cell,
   * repetition, 1), at its own depth, in place of its particle (no existence
   * test), so that a test can read the shader's numbers back from the
   * mapper's own draw (GetLastImage: the mean over the repetitions) and
   * compare them with Module/sptRandom.h's. The image is meaningless while it
   * is on; off, the shader is compiled without this code.
   */
  vtkSetMacro(RandomNumberMode, bool);
  vtkGetMacro(RandomNumberMode, bool);
  vtkBooleanMacro(RandomNumberMode, bool);
  ///@}

  /**
   * Bytes of GPU memory this mapper holds, computed from the sizes it
   * allocated: every input's cell buffers (vertices, indices, the cell
   * texture) and transfer-function tables, and the ensemble buffers (opaque
   * depth, particle colour and depth, float sum) of the last viewport.
   * Shader programs and driver overhead are not counted. 0 before a render.
   */
  vtkIdType GetGPUMemoryInBytes();

  /**
   * Bytes of host memory the mapper keeps between renders: every input's
   * cached tetrahedral mesh (points, cell ids, scalars), its tables and its
   * per-cell visibility mask. 0 before a render.
   */
  vtkIdType GetHostMemoryInBytes();

  /**
   * The #define lines of the shader variant the last render compiled (or
   * found compiled): SPT_DEPTH_MODE, and SPT_PARALLEL_PROJECTION,
   * SPT_OPAQUE_DEPTH (the renderer has visible opaque geometry besides
   * volumes), SPT_CELL_SCALARS (every drawn input has cell scalars),
   * SPT_MULTI_VOLUME (several inputs drawn, or one in several batches),
   * SPT_STRATIFIED (a stratified Estimator), SPT_RASTER_LIMIT where they
   * apply: the particle program's (the analytic-coverage pass compiles the same
   * shader with SPT_COVERAGE_PASS as well). Each feature costs only the scenes that use it; this tells a test
   * or a user which one ran. Empty before the first drawn repetition.
   */
  std::string GetShaderDefines();

  /**
   * The translucent actors' shader (AddTranslucentActor): the
   * #define lines of its last program (SPT_STRATIFIED, SPT_OPAQUE_DEPTH,
   * SPT_COVERAGE_PASS as the scene needs), empty while no translucent actor
   * was drawn; the passes that drew them (one per repetition and per
   * coverage pass: surfaces add no pass of their own, they are drawn in the
   * cells' passes), their uploads (only when an actor's data, mapper, lookup
   * table or property changes) and the triangles drawn per repetition.
   */
  std::string GetSurfaceShaderDefines();
  vtkIdType GetNumberOfSurfaceDraws();
  vtkIdType GetNumberOfSurfaceUploads();
  vtkIdType GetNumberOfDrawnTriangles();

  /**
   * Passes that added a repetition to the float sum, since construction.
   * With RepetitionCount 1 and ProgressiveRefinement off the one repetition
   * is the image, and goes to the composite with no sum and no such pass.
   */
  vtkIdType GetNumberOfAccumulationPasses();

  /**
   * Analytic-coverage passes (one additive pass over every cell, summing the
   * optical depth along each ray) since construction: one per restarted
   * ensemble with a Coverage estimator, none otherwise; progressive
   * refinement keeps the one it has.
   */
  vtkIdType GetNumberOfCoveragePasses();
  /// Track-length passes run since construction (one per batch of up to 16 repetitions).
  vtkIdType GetNumberOfTrackPasses();

  /**
   * The pixels [x0, x1) x [y0, y1) of the renderer's viewport (lower left
   * origin) the last render's ensemble passes ran on: the projection of the
   * drawn inputs' bounding boxes, after their matrices, grown by a pixel; the
   * whole viewport when a box crosses the near plane. Clears, accumulation
   * and the composite are scissored to it: outside it no volume can show.
   */
  void GetScreenRegion(int region[4]);

  ///@{
  /**
   * Uploads to the GPU since construction, over all inputs: of the cells
   * (after a new input, array or scalar range, or a transfer function that
   * changes which cells can hold a particle) and of the transfer-function
   * tables (after the property changes what they hold). Moving the camera or
   * a volume uploads nothing.
   */
  vtkIdType GetNumberOfCellUploads();
  vtkIdType GetNumberOfTableUploads();
  ///@}

protected:
  vtkOpenGLStochasticTetrahedraMapper();
  ~vtkOpenGLStochasticTetrahedraMapper() override;

  vtkIdType MaximumCellsPerBatch = 0;
  int NumberOfCellBatches = 0;
  int Specializations = AllSpecializations;

  /**
   * Computes GetScreenRegion()'s rectangle for a width x height viewport of
   * renderer (sptScreenBounds.h). Virtual so that a test can widen it to the
   * whole viewport and check that the image does not change.
   */
  virtual void ComputeScreenRegion(vtkRenderer* renderer, int width, int height, int region[4]);

  /**
   * Test hook: the analytic-coverage pass's program (compiled like the others).
   * Virtual only so that a test can make it fail on one rank and check that
   * every rank aborts the frame with an error instead of waiting.
   */
  virtual vtkShaderProgram* ReadyCoverageProgram(
    vtkOpenGLRenderWindow* window, const spt::ShaderVariant& variant);

private:
  vtkOpenGLStochasticTetrahedraMapper(const vtkOpenGLStochasticTetrahedraMapper&) = delete;
  void operator=(const vtkOpenGLStochasticTetrahedraMapper&) = delete;

  /**
   * Collects the inputs volume shows (port 0 of a vtkVolume, every registered
   * port of a vtkMultiVolume) and builds their meshes; bad inputs are
   * reported and left out. False when nothing can be drawn.
   */
  bool PrepareVolumes(vtkVolume* volume);

  /// Tables and cells of the prepared inputs on the GPU (cached); false when none is left.
  bool UploadVolumes(vtkOpenGLRenderWindow* window);

  /**
   * Render()'s steps before the ranks' agreement: the inputs prepared and
   * uploaded, the ensemble buffers sized, the plan made and its programs and
   * buffers readied (EnsemblePasses::Ready), in frame. False (the error reported) when nothing can be drawn.
   */
  bool PrepareFrame(vtkRenderer* renderer, vtkVolume* volume, spt::EnsembleFrame& frame);
  /// The frame's plan (sptFramePlan.h) from the settings and the prepared inputs.
  void PlanThisFrame(vtkRenderer* renderer, vtkVolume* volume, spt::EnsembleFrame& frame);
  spt::FrameSettings GetFrameSettings() const;
  /**
   * The frame agreement of the ranks (collective; ready false: this rank
   * only tells the others it cannot render). False when the frame is aborted
   * everywhere; else the plan becomes what the ranks agreed on.
   */
  bool AgreeOnFrame(bool ready, spt::EnsembleFrame& frame);

  bool RasterLimitMode = false;
  bool RandomNumberMode = false;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
