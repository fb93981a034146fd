/**
 * @class   vtkStochasticTetrahedraMapper
 * @brief   Sorting-free volume rendering of unstructured grids with
 *          stochastic projected tetrahedra (SPT).
 *
 * Each repetition projects every tetrahedron once; every fragment becomes an
 * opaque particle with the probability given by its segment's optical depth,
 * and the depth test keeps the nearest one. The mean of RepetitionCount
 * repetitions converges to the emission-absorption integral with no
 * visibility sort (Sakamoto & Koyamada, PacificVis 2014; the model is written
 * out in docs/model.md).
 *
 * DepthMode selects where the particle lies inside its segment: Sampled (the
 * default) samples the depth of the nearest particle, which stays correct
 * where several volumes overlap; Front, Middle and Back are the fixed depths
 * of the original SPT, kept for comparison.
 *
 * Estimator selects how the repetitions become the image (docs/model.md section
 * 6); every one converges to the same emission-absorption integral. Plain is
 * the paper's: independent random numbers, the mean of the nearest
 * particles' colours, coverage from the particles. Stratified draws each
 * fragment's numbers over the repetitions from a scrambled low-discrepancy
 * sequence; Coverage adds one order-free pass per frame that sums the optical
 * depth along every ray, and multiplies the particles' mean colour by the
 * analytic coverage 1 - exp(-tau); StratifiedCoverage does both. TrackLength
 * (the default) integrates the colour up to each repetition's nearest
 * particle instead of sampling it (docs/estimator-track-length.md).
 * docs/benchmark.md measures them side by side.
 *
 * The input is one vtkUnstructuredGrid, or a composite dataset of them
 * (vtkMultiBlockDataSet, vtkPartitionedDataSet(Collection): the sub-domains of
 * a parallel simulation, in any order) shown with one property: all blocks go
 * into the same stochastic buffer, so they need no visibility order.
 *
 * Several volumes, each with its own property and transform, are drawn the
 * way vtkGPUVolumeRayCastMapper draws them: one input per port
 * (SetInputConnection(port, ...)), and a vtkMultiVolume (use
 * vtkStochasticMultiVolume, whose bounds know this mapper) whose volume on
 * port p gives that input's property and matrix. Every volume's particles go
 * into the same buffer in every repetition, so they compete in one depth test
 * and interpenetrating volumes come out right. Each port may show its own
 * array (SelectInputScalarArray); otherwise the mapper's ScalarMode and
 * array selection apply to every port. Shown by a plain vtkVolume, the
 * mapper draws port 0 only.
 *
 * Translucent surfaces go into the same buffer (AddTranslucentActor): a
 * surface of opacity a is, in each repetition, an opaque particle with
 * probability a at its own depth, so it competes with the volumes' particles
 * in the same depth test and any interleaving of surfaces and volumes
 * converges to the right image. Such an actor is given to the mapper instead
 * of the renderer (VTK draws a renderer's translucent actors in a pass of its
 * own, before and apart from the volumes).
 *
 * In a parallel program each rank may hold its own cells, in any
 * decomposition (interleaved, enclosed, interpenetrating sub-domains): with a
 * Controller of more than one process and ParallelCompositing set to
 * PerRepetition or AllAtOnce, every rank draws its own cells and the nearest
 * particle of each pixel is found across the ranks by depth, so the image on
 * rank 0 (the only rank that draws it) is the serial estimator of the whole
 * mesh (docs/depth-compositing.md). Every rank must render
 * every frame; when the ranks disagree on the image size or settings, or one
 * cannot render, every rank reports it with vtkErrorMacro and none draws.
 *
 * This is the abstract API; New() returns the OpenGL implementation
 * (vtkOpenGLStochasticTetrahedraMapper) once SPT::RenderingStochasticOpenGL2
 * is loaded, and nullptr otherwise.
 *
 * @sa vtkOpenGLStochasticTetrahedraMapper vtkProjectedTetrahedraMapper
 * vtkUnstructuredGridVolumeMapper
 */
#ifndef vtkStochasticTetrahedraMapper_h
#define vtkStochasticTetrahedraMapper_h

#include "sptRenderingStochasticModule.h" // For export macro
#include "vtkTetrahedraVolumeMapper.h"

class vtkActor;
class vtkActorCollection;
class vtkImageData;
class vtkMultiProcessController;

class SPTRENDERINGSTOCHASTIC_EXPORT vtkStochasticTetrahedraMapper : public vtkTetrahedraVolumeMapper
{
public:
  static vtkStochasticTetrahedraMapper* New();
  vtkTypeMacro(vtkStochasticTetrahedraMapper, vtkTetrahedraVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Where a fragment's particle lies inside its segment.
  enum DepthModes
  {
    Sampled = 0, ///< sampled depth of the nearest particle (docs/model.md section 4)
    Front,     ///< segment entry (original SPT)
    Middle,    ///< segment midpoint (original SPT)
    Back       ///< segment exit (original SPT)
  };

  ///@{
  /// Particle depth rule; Sampled by default.
  vtkSetClampMacro(DepthMode, int, Sampled, Back);
  vtkGetMacro(DepthMode, int);
  void SetDepthModeToSampled() { this->SetDepthMode(Sampled); }
  void SetDepthModeToFront() { this->SetDepthMode(Front); }
  void SetDepthModeToMiddle() { this->SetDepthMode(Middle); }
  void SetDepthModeToBack() { this->SetDepthMode(Back); }
  static const char* GetDepthModeName(int mode);
  ///@}

  /// How the repetitions become the image (docs/model.md section 6).
  enum Estimators
  {
    Plain = 0,          ///< the paper's: independent numbers, coverage from the particles
    Stratified,         ///< scrambled radical inverse over the repetitions per (pixel, cell)
    Coverage,           ///< analytic coverage from one additive pass, particle colour over count
    StratifiedCoverage, ///< both
    /// stratified particles give each repetition's nearest depth t*; a pass
    /// per batch of repetitions integrates colour and extinction up to t* (docs/model.md
    /// section 7), normalised by analytic coverage (the default)
    TrackLength,
    NumberOfEstimators
  };

  ///@{
  /// The estimator; TrackLength by default (docs/estimators.md).
  vtkSetClampMacro(Estimator, int, Plain, TrackLength);
  vtkGetMacro(Estimator, int);
  void SetEstimatorToPlain() { this->SetEstimator(Plain); }
  void SetEstimatorToStratified() { this->SetEstimator(Stratified); }
  void SetEstimatorToCoverage() { this->SetEstimator(Coverage); }
  void SetEstimatorToStratifiedCoverage() { this->SetEstimator(StratifiedCoverage); }
  void SetEstimatorToTrackLength() { this->SetEstimator(TrackLength); }
  /// "plain", "stratified", "coverage", "stratified-coverage", "track-length";
  /// nullptr when out of range.
  static const char* GetEstimatorName(int estimator);
  /// The estimator of that name (as GetEstimatorName spells it), or -1.
  static int GetEstimatorFromName(const char* name);
  /// Whether estimator draws stratified numbers / runs the coverage pass.
  static bool IsStratified(int estimator);
  static bool UsesAnalyticCoverage(int estimator);
  /// Whether estimator integrates the colour up to each repetition's particle.
  static bool UsesTrackLength(int estimator);
  ///@}

  ///@{
  /// Repetitions (LR) averaged per still frame; 32 by default.
  vtkSetClampMacro(RepetitionCount, int, 1, 65536);
  vtkGetMacro(RepetitionCount, int);
  ///@}

  ///@{
  /// Upper bound of repetitions accumulated by progressive refinement while
  /// camera, data and properties stay unchanged; 1024 by default.
  vtkSetClampMacro(MaximumRepetitionCount, int, 1, 1 << 20);
  vtkGetMacro(MaximumRepetitionCount, int);
  ///@}

  ///@{
  /// Keep accumulating repetitions over successive still renders; on by default.
  vtkSetMacro(ProgressiveRefinement, bool);
  vtkGetMacro(ProgressiveRefinement, bool);
  vtkBooleanMacro(ProgressiveRefinement, bool);
  ///@}

  /// Cells drawn per repetition: cells whose scalar range maps to zero
  /// opacity under the current transfer function are left out.
  vtkGetMacro(NumberOfDrawnCells, vtkIdType);

  /// Bounds of the input on port 0 (composite inputs included), or
  /// CompositedBounds with depth compositing on several processes.
  double* GetBounds() VTK_SIZEHINT(6) override;
  using Superclass::GetBounds;

  /// Repetitions in the last rendered image (progressive refinement adds up).
  vtkGetMacro(AccumulatedRepetitionCount, int);

  ///@{
  /**
   * Translucent surfaces drawn in the volumes' stochastic buffer
   * (docs/translucent-surfaces.md).
   * The actor's mapper input (vtkPolyData: polygons and strips; points and
   * lines are not drawn), its matrix and its colours as a vtkMapper gives
   * them (scalars through the mapper's lookup table, per point or cell, times
   * the property's opacity; without scalar colouring the property's colour
   * and opacity) are drawn flat and unlit: a fragment of opacity a is a
   * particle with probability a, in every estimator (the analytic-coverage pass
   * adds -ln(1 - a) of optical depth). What the stochastic path does not
   * reproduce, lighting (the ambient and diffuse colours are ignored) and
   * textures, is named in one warning per actor, and drawn flat. Give the
   * actor to the mapper, not to the renderer as well (it would be drawn
   * twice: the mapper warns). Opacity 1 works too (a particle every
   * repetition); opaque actors left in the renderer keep working as before.
   * Invisible actors are skipped. Surfaces show where the volume's render
   * runs: a mapper with no volume visible draws none of them.
   */
  void AddTranslucentActor(vtkActor* actor);
  void RemoveTranslucentActor(vtkActor* actor);
  void RemoveAllTranslucentActors();
  int GetNumberOfTranslucentActors();
  vtkActorCollection* GetTranslucentActors() { return this->TranslucentActors; }
  ///@}

  ///@{
  /// Seed of the counter-based random numbers; a fixed seed gives the same
  /// image run after run.
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  /// How the ranks of a parallel run are composited (see Controller).
  enum ParallelCompositingModes
  {
    NoCompositing = 0, ///< each rank draws its own cells only (ParaView's ordered compositing)
    PerRepetition,     ///< the nearest particle across the ranks, one repetition at a time
    AllAtOnce          ///< the same, with the repetitions of a frame composited together
  };

  ///@{
  /**
   * Depth compositing across the ranks of Controller: NoCompositing (the
   * default: every rank draws its own image, for a compositor that orders
   * them), PerRepetition (two collectives per repetition: the depth keys,
   * then the winning colours) or AllAtOnce (the depth keys of every
   * repetition of the frame in one collective, the winning colours summed
   * over them in one more: the same image, fewer and larger messages). Only
   * with a Controller of more than one process; serial renders ignore it.
   */
  vtkSetClampMacro(ParallelCompositing, int, NoCompositing, AllAtOnce);
  vtkGetMacro(ParallelCompositing, int);
  ///@}

  ///@{
  /**
   * The processes that share the image (default none: serial). Every
   * process of the controller must render the same frames.
   */
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /**
   * With depth compositing on several processes, the bounds of every rank's
   * cells (the caller's reduction, e.g. an AllReduce of each rank's input
   * bounds): rank 0 draws all of them, so GetBounds() returns these, for
   * compositors (IceT) that crop each rank's image to its props' bounds.
   * Unset (the default, xmin > xmax): the input's bounds.
   */
  vtkSetVector6Macro(CompositedBounds, double);
  vtkGetVector6Macro(CompositedBounds, double);
  ///@}

  /**
   * Bytes this rank handed to the compositing collectives in the last render
   * (depth keys, colours, coverage, the frame agreement); 0 when serial.
   */
  vtkGetMacro(CompositedBytes, vtkIdType);

protected:
  vtkStochasticTetrahedraMapper();
  ~vtkStochasticTetrahedraMapper() override;

  int DepthMode = Sampled;
  int Estimator = TrackLength;
  int RepetitionCount = 32;
  int MaximumRepetitionCount = 1024;
  bool ProgressiveRefinement = true;
  unsigned int Seed = 0;
  int AccumulatedRepetitionCount = 0;
  vtkIdType NumberOfDrawnCells = 0;
  int ParallelCompositing = NoCompositing;
  vtkMultiProcessController* Controller = nullptr;
  vtkIdType CompositedBytes = 0;
  double CompositedBounds[6] = { 1.0, -1.0, 1.0, -1.0, 1.0, -1.0 };

  /// The actors of AddTranslucentActor, in order.
  vtkActorCollection* TranslucentActors;

private:
  vtkStochasticTetrahedraMapper(const vtkStochasticTetrahedraMapper&) = delete;
  void operator=(const vtkStochasticTetrahedraMapper&) = delete;
};

#endif
