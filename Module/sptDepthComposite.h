/**
 * @file sptDepthComposite.h
 * @brief Depth compositing of SPT repetitions across the ranks of a parallel
 *        run (docs/depth-compositing.md): the nearest particle
 *        of a pixel wins, whichever rank drew it, so sub-domains in any
 *        decomposition give the serial estimator. No GL, no MPI: the math and
 *        the frame agreement as small pure functions that the unit tests call.
 *
 * A particle is reduced to a 64-bit key: the bits of its window depth (a
 * float in [0, 1], whose bits order as the values do) in the high word and
 * the rank in the low word. The smallest key is the nearest particle, and two
 * particles at the same depth go to the lower rank: a plain MIN reduction
 * over the ranks finds the winner with no custom operation (MPI may apply a
 * user operation to any sub-range of the elements, which would split a
 * pixel's colour from its depth). Each rank then keeps its colour where it
 * won, and a SUM reduction adds the ranks' (disjoint) winners: exact in float,
 * since every pixel's sum has one non-zero term per repetition.
 */
#ifndef sptDepthComposite_h
#define sptDepthComposite_h

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace spt
{
/// A particle's depth key (the type VTK's communicators reduce as 64 bits).
using DepthKey = unsigned long long;
static_assert(sizeof(DepthKey) == 8, "depth keys are 64-bit");

/// The sort key of a rank's nearest particle at depth (1 where there is none).
inline DepthKey particleKey(float depth, int rank)
{
  if (!(depth > 0.0f))
  {
    depth = 0.0f; // (a NaN or -0 would order wrongly; window depths are >= 0)
  }
  std::uint32_t bits = 0;
  std::memcpy(&bits, &depth, sizeof(bits));
  return (static_cast<DepthKey>(bits) << 32) | static_cast<std::uint32_t>(rank);
}

/// The rank a (reduced) key names.
inline int keyRank(DepthKey key)
{
  return static_cast<int>(key & 0xffffffffu);
}

/**
 * Adds to sum (RGBA per pixel) the colours (RGBA per pixel) of the pixels
 * whose reduced key names rank: this rank's share of one repetition's
 * composited particles.
 */
inline void addWinningParticles(const float* colours, const DepthKey* reducedKeys, int rank,
  std::size_t pixels, float* sum)
{
  for (std::size_t p = 0; p < pixels; ++p)
  {
    if (keyRank(reducedKeys[p]) == rank)
    {
      for (int c = 0; c < 4; ++c)
      {
        sum[4 * p + c] += colours[4 * p + c];
      }
    }
  }
}

/**
 * What one rank is about to render, exchanged by every rank before the frame
 * (one AllGather of a few integers) so that all of them enter the same
 * collectives, or none does.
 */
struct FrameTerms
{
  long long Failed = 0; ///< 1: this rank cannot render the frame (its error was reported)
  long long Width = 0;
  long long Height = 0;
  long long Seed = 0;
  long long Estimator = 0;
  long long DepthMode = 0;
  long long Compositing = 0; ///< per repetition or all at once
  long long Repetitions = 0; ///< wanted this frame (after the time budget)
  long long Keep = 0;        ///< 1: this rank would add to its ensemble
  long long Accumulated = 0; ///< repetitions in the ensemble so far
  long long Region[4] = { 0, 0, 0, 0 }; ///< pixels its cells can cover (x0, y0, x1, y1)
  long long DrawnCells = 0;
  /// The camera's clipping range (the bits of the doubles): window depths
  /// compare across ranks only under the same projection.
  long long NearBits = 0;
  long long FarBits = 0;

  static constexpr int Size = 17;
  void Pack(long long* values) const;
  static FrameTerms Unpack(const long long* values);
};

/// What the ranks agreed on, or why they could not.
struct FrameAgreement
{
  bool Agreed = false;
  std::string Error; ///< one sentence naming the ranks and what differs
  int Repetitions = 0;  ///< the fewest any rank can afford
  bool Keep = false;    ///< every rank adds to an ensemble of the same count
  int Region[4] = { 0, 0, 0, 0 }; ///< the union of the ranks' regions (empty: all zero)
  long long CellOffset = 0;       ///< the calling rank's first cell number
  long long TotalCells = 0;
};

/**
 * Agreement of the frame terms of ranks 0 ... ranks-1 (Size values each, in
 * rank order), seen from rank: the image size, seed, estimator, depth mode
 * and compositing must be the same everywhere and no rank may have failed;
 * (and so must the camera's clipping range, which window depths depend on);
 * the repetitions are the minimum, progressive refinement continues only if
 * every rank continues with the same count, the region is the union, and the
 * cells are numbered rank after rank so that no two share random numbers.
 */
FrameAgreement AgreeOnFrame(const std::vector<long long>& gathered, int ranks, int rank);
}

#endif
