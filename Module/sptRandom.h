/**
 * @file sptRandom.h
 * @brief The counter-based random numbers of the stochastic mapper: a hash of
 *        (pixel x, pixel y, cell, repetition ^ seed) to a uniform in [0, 1).
 *
 * Every fragment gets an independent number with no state and no tiled
 * texture: PCG's 4-D hash (Jarzynski & Olano, "Hash Functions for GPU
 * Rendering", JCGT 2020). sptStochasticTetrahedraFS.glsl computes it line for
 * line; a test renders through the shader and compares with this function.
 *
 * The stratified estimators (vtkStochasticTetrahedraMapper::Estimator) draw
 * a fragment's numbers over the repetitions from a scrambled base-2
 * radical inverse instead: repetition r of one (pixel, cell) gets
 * u_r = reverse(nestedScramble(r, k1)) xor k2, with (k1, k2) hashed from the
 * pixel, the cell and the seed (not the repetition). The scramble is
 * Laine & Karras's hash-based approximation of an Owen scramble (in Burley's
 * form, "Practical Hash-based Owen Scrambling", JCGT 2020): bit j of its
 * output depends on bits 0..j of r only, and is a bijection on every such
 * prefix, so the first 2^m repetitions put exactly one u in each interval
 * [i / 2^m, (i + 1) / 2^m). The xor with k2 (a random digital shift) keeps
 * that and makes every single u exactly uniform over the hash's k2, so each
 * repetition stays an exact sample of the particle model. Each cell has its
 * own (k1, k2): the cells along a ray stay independent of each other.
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

/**
 * Laine-Karras permutation of x keyed by key: every step (multiplying by an
 * even constant and xor, adding, multiplying by an odd number) carries
 * information from low bits to high bits only, so bits 0..j of the result
 * are a bijection of bits 0..j of x.
 */
inline std::uint32_t nestedScramble(std::uint32_t x, std::uint32_t key)
{
  x ^= x * 0x3d20adeau;
  x += key;
  x *= (key >> 16u) | 1u;
  x ^= x * 0x05526c56u;
  x ^= x * 0x53a22864u;
  return x;
}

/// The two keys of one fragment's stratified sequence (no repetition in them).
inline std::array<std::uint32_t, 2> stratifiedKeys(
  std::uint32_t pixelX, std::uint32_t pixelY, std::uint32_t cell, std::uint32_t seed)
{
  // A different fourth word from fragmentUniform's, so the streams differ.
  const auto words = hashPCG4D({ pixelX, pixelY, cell, (seed * 0x9E3779B9u) ^ 0x5bd1e995u });
  return { words[0], words[1] };
}

/// The mapper's stratified random number for one fragment and repetition.
inline float stratifiedUniform(std::uint32_t pixelX, std::uint32_t pixelY, std::uint32_t cell,
  std::uint32_t repetition, std::uint32_t seed)
{
  const auto keys = stratifiedKeys(pixelX, pixelY, cell, seed);
  return uniformFromHash(reverseBits(nestedScramble(repetition, keys[0])) ^ keys[1]);
}
}

#endif
