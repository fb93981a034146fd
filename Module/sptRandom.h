/**
 * @file sptRandom.h
 * @brief The counter-based random numbers of the stochastic mapper: a hash of
 *        (pixel x, pixel y, cell, repetition ^ seed) to a uniform in [0, 1).
 *
 * Every fragment gets an independent number with no state and no tiled
 * texture: PCG's 4-D hash (Jarzynski & Olano, "Hash Functions for GPU
 * Rendering", JCGT 2020). sptStochasticTetrahedraFS.glsl computes it line for
 * line; a test renders through the shader and compares with this function.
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
}

#endif
