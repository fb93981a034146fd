/**
 * @file sptDistributedEnsemble.h
 * @brief Depth compositing of the ensemble across the ranks of a
 *        vtkMultiProcessController (docs/depth-compositing.md).
 *
 * Each rank draws its own cells; per repetition, every rank reads back its
 * particles (colour and window depth), and
 *
 * 1. an AllReduce (MIN) of the 64-bit depth keys of sptDepthComposite.h tells
 *    every rank which rank holds the nearest particle of each pixel (ties go
 *    to the lower rank);
 * 2. each rank adds its colours where it won to a batch sum, and a Reduce
 *    (SUM) to rank 0 adds the ranks' disjoint shares;
 * 3. rank 0 adds the batch to its float ensemble sum: the serial estimator.
 *
 * A batch is one repetition (PerRepetition: 8 + 16 bytes per pixel and
 * repetition) or all repetitions of the frame (AllAtOnce: their keys in one
 * AllReduce, 8 bytes per pixel and repetition, and one colour Reduce of 16
 * bytes per pixel per frame). The analytic-coverage sum is a plain SUM Reduce
 * (16 bytes per pixel, once per ensemble). Only rank 0 composites the image.
 *
 * The track-length estimator (sptTrackLength.h) needs each repetition's
 * nearest particle over all ranks before its track pass: per batch of up to
 * EnsembleBuffers::TrackBatch repetitions, an AllReduce (MIN) of the ranks'
 * window depths (4 bytes per pixel and repetition) replaces every rank's
 * batch of depths; each rank then adds the tracks of its own cells and
 * surfaces up to those depths, and a Reduce (SUM) to rank 0 adds the other
 * ranks' share of the batch (16 bytes per pixel per batch): the sums
 * (X_c, X_1) of segments along a ray add, whichever rank holds them. Both
 * compositing modes do this (the batch is the track pass's).
 *
 * Every collective is preceded by Agree(): one AllGather of the ranks'
 * spt::FrameTerms, so that a rank that cannot render, or ranks that disagree
 * on the image size or settings, make every rank abort the frame (none hangs
 * in a collective the others never enter).
 */
#ifndef sptDistributedEnsemble_h
#define sptDistributedEnsemble_h

#include "sptDepthComposite.h"

#include <string>
#include <vector>

class vtkMultiProcessController;

namespace spt
{
class EnsembleBuffers;

class DistributedEnsemble
{
public:
  /// Whether controller shares the image with other processes.
  static bool IsParallel(vtkMultiProcessController* controller);

  /**
   * The frame agreement (collective on every process of controller): false,
   * with the error in agreement, when the frame must be aborted everywhere.
   */
  bool Agree(vtkMultiProcessController* controller, const FrameTerms& local,
    FrameAgreement& agreement);

  /// Starts a frame of repetitions composited in batches of batchSize.
  void BeginFrame(vtkMultiProcessController* controller, int regionPixels, int batchSize);

  /// Reads the repetition being drawn from ensemble (between BeginRepetition
  /// and EndRepetition).
  void ReadRepetition(EnsembleBuffers& ensemble);

  /// After EndRepetition(false): composites the batch if it is full (collective).
  bool CompositeFullBatch(EnsembleBuffers& ensemble);

  /// Composites what is left of the batch (collective); rank 0's sum gets it.
  bool EndFrame(EnsembleBuffers& ensemble);

  /// Starts a frame of the track-length estimator (instead of BeginFrame).
  void BeginTrackFrame(vtkMultiProcessController* controller, int regionPixels);

  /// Keeps the repetition's particle depths as slot of the batch (between
  /// BeginRepetition and EndRepetition).
  void ReadRepetitionDepth(EnsembleBuffers& ensemble, int slot);

  /**
   * The nearest depths of slots 0 to count - 1 over all ranks (collective;
   * false where it failed) into ensemble's batch of depths (written: false where
   * they could not be; true with no pixels), and the sum before the track pass.
   */
  bool ShareTrackDepths(EnsembleBuffers& ensemble, int count, bool& written);

  /// After the track pass (or none: written false): the other ranks' tracks
  /// added to rank 0's sum (collective; after every successful ShareTrackDepths).
  bool ReduceTrack(EnsembleBuffers& ensemble);

  /// The analytic-coverage sums of the ranks, added on rank 0 (collective).
  bool ReduceCoverage(vtkMultiProcessController* controller, EnsembleBuffers& ensemble);

  /// Bytes this rank handed to collectives since ResetBytes().
  long long GetBytes() const { return this->Bytes; }
  void ResetBytes() { this->Bytes = 0; }

private:
  bool Composite(EnsembleBuffers& ensemble);

  vtkMultiProcessController* Controller = nullptr;
  int Rank = 0;
  int Pixels = 0;
  int BatchSize = 1;
  int Batched = 0; ///< repetitions read since the last composite
  long long Bytes = 0;
  std::vector<DepthKey> Keys, ReducedKeys; // Pixels per batched repetition
  std::vector<float> Colours;                   // 4 Pixels per batched repetition
  std::vector<float> Depth;                     // Pixels
  std::vector<float> Winners, Composited;       // 4 Pixels
  std::vector<float> TrackDepths, NearestDepths; // Pixels per slot of the track batch
  std::vector<float> SumBefore, SumAfter;        // 4 Pixels: the sum around a track pass
};
}

#endif
