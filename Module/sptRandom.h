/**
 * @file sptRandom.h
 * @brief The counter-based random numbers of the stochastic mapper: a hash of
 *        (pixel x, pixel y, cell, repetition ^ seed) to a uniform in [0, 1).
 *
 * Every fragment gets an independent number with no state and no tiled
 * texture: PCG's 4-D hash (Jarzynski & Olano, "Hash Functions for GPU
 * Rendering", JCGT 2020). sptRandomNumbers.glsl computes it line for line;
 * Testing/Cxx/TestShaderRandomNumbers evaluates that file on the GPU and
 * compares with these functions bit for bit.
 *
 * The stratified estimators (vtkStochasticTetrahedraMapper::Estimator) draw
 * a fragment's numbers over the repetitions from a scrambled base-2
 * radical inverse instead: repetition r of one (pixel, cell) gets
 * u_r = reverseBits(shuffle(r, k1)) xor k2, with (k1, k2) hashed from the
 * pixel, the cell and the seed (not the repetition): the base-2 radical
 * inverse (van der Corput) of a nested random permutation of the
 * repetition index, under a random digital shift. The first 2^m
 * repetitions (m <= StratifiedLevels) put exactly one u in each interval
 * [i / 2^m, (i + 1) / 2^m), so every prefix that progressive refinement
 * stops at is stratified, and every single u is uniform over the shift, so
 * each repetition stays an exact sample of the particle model.
 *
 * The shuffle is what keeps the cells along a ray independent. Scrambling
 * the radical inverse's values alone (Owen's scramble, or Laine and
 * Karras's hash form of it, both tried) leaves the top bit of u equal to
 * the repetition's parity up to one flip per cell, so two cells' existence
 * tests stay coupled over all repetitions: on a ray of three cells the
 * error stopped falling past LR 16 (0.083 at LR 64 and at LR 256, against
 * 0.055 and 0.028 with independent numbers). The shuffle draws, per cell,
 * which repetition of every aligned pair, pair of pairs, ... falls in which
 * half (Burley's index shuffling, "Practical Hash-based Owen Scrambling",
 * JCGT 2020); Testing/Unit/TestEstimator.cxx checks that the error falls.
 */
#ifndef sptRandom_h
#define sptRandom_h

#include <array>
#include <cstdint>

namespace spt
{
/// pcg4d: four 32-bit counters in, four well-mixed 32-bit words out.
inline std::array<std::uint32_t, 4> hashPCG4D(std::array<std::uint32_t, 4> v)
{
  for (auto& x : v)
  {
    x = x * 1664525u + 1013904223u;
  }
  v[0] += v[1] * v[3];
  v[1] += v[2] * v[0];
  v[2] += v[0] * v[1];
  v[3] += v[1] * v[2];
  for (auto& x : v)
  {
    x ^= x >> 16u;
  }
  v[0] += v[1] * v[3];
  v[1] += v[2] * v[0];
  v[2] += v[0] * v[1];
  v[3] += v[1] * v[2];
  return v;
}

/// Uniform in [0, 1) from the top 24 bits: exactly representable in float.
inline float uniformFromHash(std::uint32_t word)
{
  return float(word >> 8u) * (1.0f / 16777216.0f);
}

/// The mapper's random number for one fragment.
inline float fragmentUniform(std::uint32_t pixelX, std::uint32_t pixelY, std::uint32_t cell,
  std::uint32_t repetition, std::uint32_t seed)
{
  return uniformFromHash(hashPCG4D({ pixelX, pixelY, cell, repetition ^ (seed * 0x9E3779B9u) })[0]);
}

/// The 32 bits of x in reverse order.
inline std::uint32_t reverseBits(std::uint32_t x)
{
  x = ((x >> 1u) & 0x55555555u) | ((x & 0x55555555u) << 1u);
  x = ((x >> 2u) & 0x33333333u) | ((x & 0x33333333u) << 2u);
  x = ((x >> 4u) & 0x0F0F0F0Fu) | ((x & 0x0F0F0F0Fu) << 4u);
  x = ((x >> 8u) & 0x00FF00FFu) | ((x & 0x00FF00FFu) << 8u);
  return (x >> 16u) | (x << 16u);
}

/// Wellons's lowbias32: a cheap 32-bit integer hash with good avalanche.
inline std::uint32_t hashLowBias(std::uint32_t x)
{
  x ^= x >> 16u;
  x *= 0x7feb352du;
  x ^= x >> 15u;
  x *= 0x846ca68bu;
  x ^= x >> 16u;
  return x;
}

/// Levels of the index scramble: the first 2^12 = 4096 repetitions are stratified.
constexpr int StratifiedLevels = 12;

/**
 * A nested random permutation of the repetition index, keyed by key: bit j
 * (j < StratifiedLevels) is flipped by a hash of key, j and the bits above
 * it, r >> (j + 1). So the low m bits of the result are a bijection of the
 * low m bits of r, chosen afresh for every aligned block of 2^(j+1)
 * repetitions at every level: which repetition of a pair, of a pair of
 * pairs, ... goes to which half is random and independent of other keys.
 */
inline std::uint32_t shuffleRepetition(std::uint32_t repetition, std::uint32_t key)
{
  std::uint32_t out = repetition;
  for (int level = 0; level < StratifiedLevels; ++level)
  {
    const std::uint32_t above = repetition >> (level + 1);
    const std::uint32_t node = (above << 4u) | static_cast<std::uint32_t>(level);
    out ^= (hashLowBias(node ^ key) >> 31u) << level;
  }
  return out;
}

/**
 * Repetition r's point of one fragment's stratified sequence, as 32 bits:
 * the base-2 radical inverse of the shuffled index, xor a random digital
 * shift. The first 2^m repetitions have distinct low m bits after the
 * shuffle, hence distinct top m bits here: one point in each interval of
 * 1/2^m. For a fixed repetition, the shift makes the point uniform.
 */
inline std::uint32_t stratifiedPoint(
  std::uint32_t repetition, std::uint32_t shuffleKey, std::uint32_t shift)
{
  return reverseBits(shuffleRepetition(repetition, shuffleKey)) ^ shift;
}

/// The two keys of one fragment's stratified sequence (no repetition in them).
inline std::array<std::uint32_t, 2> stratifiedKeys(
  std::uint32_t pixelX, std::uint32_t pixelY, std::uint32_t cell, std::uint32_t seed)
{
  // A different fourth word from fragmentUniform's, so the streams differ.
  const auto words = hashPCG4D({ pixelX, pixelY, cell, (seed * 0x9E3779B9u) ^ 0x5bd1e995u });
  return { words[0], words[1] };
}

/// The top bit of the "cell" word: set for surface fragments, never for a
/// cell (cell numbers stay below 2^31).
constexpr std::uint32_t SurfaceStreamBit = 0x80000000u;

/// What the surfaces' seed is XORed with (see surfaceStream).
constexpr std::uint32_t SurfaceSeedKey = 0x2545F491u;

/**
 * The "cell" word of a translucent surface's triangle: triangles
 * are numbered over all of a render's surfaces, and the top bit sets their
 * numbers apart from every cell's, so no surface fragment ever draws a
 * cell's number. A difference in the top bit alone is not enough for PCG's
 * hash, which carries it upward only: the numbers of triangle k and of cell
 * k at one pixel came out correlated (0.26, Testing/Unit/TestSurfaceModel).
 * So surfaces also hash a different seed word (seed ^ SurfaceSeedKey:
 * surfaceFragmentUniform, surfaceStratifiedUniform), which differs in many
 * low bits and mixes through every word.
 */
inline std::uint32_t surfaceStream(std::uint32_t triangle)
{
  return SurfaceStreamBit | triangle;
}

/**
 * The first triangle number of rank `rank` of `ranks` under depth compositing
 * (0 serially): the 31-bit triangle numbers split into one range per rank, so
 * no two ranks' surfaces share random numbers (each rank numbers its own
 * triangles from here, and holds fewer than 2^31 / ranks). The ranges start
 * at multiples of (2^31 - 1) / ranks, numbers that differ from one another in
 * many low bits: PCG's hash would leave triangles k of two ranks correlated
 * if their numbers differed in a top bit only (see surfaceStream; for 2^30,
 * 0.06 plain, Testing/Unit/TestSurfaceModel).
 */
inline std::uint32_t firstSurfaceTriangle(int rank, int ranks)
{
  return ranks > 1 && rank > 0 && rank < ranks
    ? static_cast<std::uint32_t>(rank) * (0x7fffffffu / static_cast<std::uint32_t>(ranks))
    : 0u;
}

/// The mapper's stratified random number for one fragment and repetition.
inline float stratifiedUniform(std::uint32_t pixelX, std::uint32_t pixelY, std::uint32_t cell,
  std::uint32_t repetition, std::uint32_t seed)
{
  const auto keys = stratifiedKeys(pixelX, pixelY, cell, seed);
  return uniformFromHash(stratifiedPoint(repetition, keys[0], keys[1]));
}

/// The random number of a translucent surface's fragment (surfaceStream).
inline float surfaceFragmentUniform(std::uint32_t pixelX, std::uint32_t pixelY,
  std::uint32_t triangle, std::uint32_t repetition, std::uint32_t seed)
{
  return fragmentUniform(pixelX, pixelY, surfaceStream(triangle), repetition, seed ^ SurfaceSeedKey);
}

/// The stratified random number of a translucent surface's fragment (surfaceStream).
inline float surfaceStratifiedUniform(std::uint32_t pixelX, std::uint32_t pixelY,
  std::uint32_t triangle, std::uint32_t repetition, std::uint32_t seed)
{
  return stratifiedUniform(
    pixelX, pixelY, surfaceStream(triangle), repetition, seed ^ SurfaceSeedKey);
}
}

#endif
