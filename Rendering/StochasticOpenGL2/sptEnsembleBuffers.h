/**
 * @file sptEnsembleBuffers.h
 * @brief The stochastic ensemble on the GPU: the scene's opaque depth, the
 *        per-repetition particle buffer (colour + depth test), the float sum
 *        of all repetitions, and the passes between them.
 *
 * Per repetition: BeginRepetition() clears the particle buffer, the caller
 * draws every cell, EndRepetition() adds the particles to the sum (float,
 * never 8-bit). Composite() blends sum / count over the scene.
 *
 * When one repetition is the whole image (LR = 1, no progressive
 * refinement), EndRepetition(false) leaves the particles where they are:
 * they are the mean (colour, and alpha 1 where a particle won), so the sum
 * is neither cleared nor accumulated and Composite() and DownloadMean() read
 * the particle buffer instead.
 *
 * The analytic-coverage estimators add a coverage sum (AllocateCoverage(), on
 * first use only): BeginCoverage() clears it and sets additive blending with no depth
 * test, the caller draws every cell with the coverage program, and
 * EndCoverage() keeps it for the frame's composite. With
 * SetAnalyticCoverage(true), Composite() and DownloadMean() give the ratio
 * estimator of sptEstimator.h instead of sum / count.
 *
 * The track-length estimator (sptTrackLength.h, sptEnsembleTrack.cxx) ends
 * each repetition with EndRepetition(false) and StoreParticleDepth(k): the
 * repetition's nearest particle depth goes to slot k (0 to 15) of a batch
 * (allocated on first use). After a batch, BeginTrack(): the caller draws
 * every cell and surface once with the track program, which reads
 * GetParticleDepths() and adds the batch's (X_c, X_1) to the sum, and
 * EndTrack(). With SetAnalyticCoverage(true) the composite is then
 * sptTrackLength.h's trackLengthEstimate: the same arithmetic as the
 * particle ratio estimator.
 *
 * Parallel depth compositing (sptDistributedEnsemble.h) reads each
 * repetition's particles back (ReadParticles, between BeginRepetition and
 * EndRepetition(false)) and adds what the ranks composited to the sum
 * (AddToSum); the coverage sum is read and replaced the same way. With the
 * track-length estimator the ranks' nearest depths replace the batch's
 * (WriteParticleDepths) and the other ranks' tracks are added (ReadSum, AddToSum).
 *
 * Every pass (clears, accumulation, composite, the opaque-depth copy) is
 * scissored to SetRegion()'s rectangle: the pixels the volumes can cover
 * (sptScreenBounds.h). Outside it the ensemble is zero, which DownloadMean()
 * writes there.
 *
 * One file per job: the particle and sum passes and the composite
 * (sptEnsembleBuffers.cxx), the opaque depth (sptEnsembleOpaqueDepth.cxx),
 * the coverage sum (sptEnsembleCoverage.cxx), the host read-back of parallel
 * compositing (sptEnsembleReadBack.cxx) and the estimator's image on the CPU
 * (sptEnsembleDownload.cxx).
 */
#ifndef sptEnsembleBuffers_h
#define sptEnsembleBuffers_h

#include "vtkNew.h"

#include <memory>

class vtkImageData;
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

namespace spt
{
class EnsembleBuffers
{
public:
  EnsembleBuffers();
  ~EnsembleBuffers();

  /// (Re)allocates everything for a width x height viewport.
  bool Resize(vtkOpenGLRenderWindow* window, int width, int height);

  /**
   * The pixels [x0, x1) x [y0, y1) of the viewport the passes run on, the
   * rest being known empty; the whole viewport after Resize().
   */
  void SetRegion(const int region[4]);

  /// Copies the depth of the framebuffer bound for reading at (x, y), in the region.
  void CaptureOpaqueDepth(int x, int y);
  vtkTextureObject* GetOpaqueDepth() { return this->OpaqueDepth; }

  void ClearSum();
  void BeginRepetition();
  /// Adds the particles to the sum, or (accumulate false) keeps them as the mean.
  void EndRepetition(bool accumulate = true);

  /// Pixels of the region (what the Read/Write calls below move, row by row).
  int GetRegionPixels() const
  {
    return (this->Region[2] - this->Region[0]) * (this->Region[3] - this->Region[1]);
  }

  /// The region's particles of the repetition being drawn: RGBA (alpha 1
  /// where a particle won; skipped where rgba is null) and window depth (1 where none did).
  void ReadParticles(float* rgba, float* depth);
  /// The region of the sum as RGBA floats.
  void ReadSum(float* rgba);

  /// Adds rgba (the region's RGBA floats, e.g. several repetitions composited
  /// across the ranks) to the sum with one accumulation pass.
  void AddToSum(const float* rgba);

  /// The region of the coverage sum as RGBA floats, and its replacement.
  void ReadCoverage(float* rgba);
  void WriteCoverage(const float* rgba);

  /// True while the mean is a single repetition's particles (there is no sum to add to).
  bool IsMeanInParticles() const { return this->MeanInParticles; }

  /// Accumulation passes run since construction (a test's evidence of what was skipped).
  long long GetNumberOfAccumulationPasses() const { return this->AccumulationPasses; }

  /// Allocates the coverage sum for the current size (once: a no-op while it fits).
  bool AllocateCoverage();
  /// Clears the coverage sum (AllocateCoverage first) and binds it for additive drawing.
  void BeginCoverage();
  void EndCoverage();

  /// Whether the image is the analytic-coverage ratio estimator (else sum / count).
  void SetAnalyticCoverage(bool exact) { this->AnalyticCoverage = exact; }

  /// Coverage passes run since construction (once per restarted ensemble).
  long long GetNumberOfCoveragePasses() const { return this->CoveragePasses; }

  /// Repetitions one track pass reads (GetParticleDepths' slots).
  static constexpr int TrackBatch = 16;
  /// Copies the repetition's nearest-particle depth to slot (after EndRepetition(false)).
  bool StoreParticleDepth(int slot);
  /// Writes the region of slots 0 to count - 1 from depths (count region images, one per slot;
  /// in parallel the ranks' nearest, sptDistributedEnsemble.h).
  bool WriteParticleDepths(const float* depths, int count);
  /// Binds the sum for additive drawing of a batch's track.
  void BeginTrack();
  void EndTrack();
  /// The batch's window depths (1 where no particle): slot k in texture k / 4, channel k % 4.
  vtkTextureObject* const* GetParticleDepths() { return this->TrackDepthTextures; }
  /// Track passes run since construction (one per batch of up to 16 repetitions).
  long long GetNumberOfTrackPasses() const { return this->TrackPasses; }

  /// Blends the image (sum * inverseCount, or the ratio estimator) over the
  /// framebuffer bound before BeginRepetition.
  void Composite(int x, int y, float inverseCount);

  /// The image as Composite() blends it, as a float RGBA image ("RGBA", premultiplied).
  bool DownloadMean(vtkImageData* image, float inverseCount);

  std::size_t GetGPUBytes() const;
  void ReleaseGraphicsResources(vtkWindow* window);

private:
  /// Binds framebuffer for drawing over the region (viewport whole), clear colour transparent.
  void BindRegion(vtkOpenGLFramebufferObject* framebuffer);
  /// Scissors to the region moved by (x, y).
  void ScissorRegion(int x, int y);

  /// Adds ParticleColor to the sum (the particle framebuffer's bindings pushed).
  void AccumulateParticles();
  /// Writes the region of texture from rgba.
  void WriteRegion(vtkTextureObject* texture, const float* rgba);
  /// Reads the region of framebuffer's first colour attachment into rgba.
  void ReadRegion(vtkOpenGLFramebufferObject* framebuffer, float* rgba);
  /// Allocates the batch's depth textures for the current size (a no-op while they fit).
  bool AllocateParticleDepths();

  /// Where the mean is: the sum (over count), or the one repetition's particles.
  vtkTextureObject* Mean();

  vtkOpenGLRenderWindow* Window = nullptr;
  int Size[2] = { 0, 0 };
  int Region[4] = { 0, 0, 0, 0 };
  bool MeanInParticles = false;
  bool AnalyticCoverage = false;
  long long AccumulationPasses = 0;
  long long CoveragePasses = 0;
  long long TrackPasses = 0;
  vtkNew<vtkTextureObject> OpaqueDepth;
  vtkNew<vtkTextureObject> ParticleColor;
  vtkNew<vtkTextureObject> ParticleDepth;
  vtkNew<vtkTextureObject> Sum;
  vtkNew<vtkTextureObject> CoverageSum; // allocated by the first BeginCoverage()
  vtkNew<vtkTextureObject> TrackDepths[4]; // allocated by the first StoreParticleDepth()
  vtkTextureObject* TrackDepthTextures[4] = { nullptr, nullptr, nullptr, nullptr };
  vtkNew<vtkOpenGLFramebufferObject> TrackDepthFramebuffers[4];
  std::unique_ptr<vtkOpenGLQuadHelper> CopyDepth;
  vtkNew<vtkOpenGLFramebufferObject> CoverageFramebuffer;
  vtkNew<vtkOpenGLFramebufferObject> ParticleFramebuffer;
  vtkNew<vtkOpenGLFramebufferObject> SumFramebuffer;
  vtkNew<vtkOpenGLFramebufferObject> OpaqueFramebuffer;
  std::unique_ptr<vtkOpenGLQuadHelper> Accumulate;
  std::unique_ptr<vtkOpenGLQuadHelper> Over;
  std::unique_ptr<vtkOpenGLQuadHelper> OverCoverage;
};
}

#endif
