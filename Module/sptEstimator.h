/**
 * @file sptEstimator.h
 * @brief The analytic-coverage ratio estimator of docs/model.md section 6, one
 *        pixel at a time: what sptEnsembleCompositeFS.glsl computes, line for
 *        line, and what GetLastImage() downloads.
 *
 * Inputs per pixel, after LR repetitions:
 * - the particle sum: RGB the sum of the nearest particles' colours, A the
 *   number m of repetitions that had a particle;
 * - the coverage sum of the one additive pass (no order needed): A the total
 *   optical depth tau of every segment of every volume along the ray (up to
 *   the opaque depth), RGB the sum of tau_seg times the colour at the
 *   segment's middle.
 *
 * The estimate is (1 - T) * (RGB / m) with T = exp(-tau) exact: the colour
 * of the particles, normalized by their count, times the analytic coverage. It
 * is consistent (its bias is O(1/LR)) and has no coverage noise. Where no
 * repetition had a particle (m = 0, probability T^LR) but 1 - T > 0, the
 * colour is the coverage pass's optical-depth-weighted mean colour
 * RGB_cov / tau: the thin-medium limit of the particle colour's mean, exact to
 * O(tau) where m = 0 is likely (T near 1), so those pixels are not left
 * black (which would bias faint regions low by up to 1 / (e (LR + 1))).
 * Where 1 - T is 0, the estimate is 0.
 */
#ifndef sptEstimator_h
#define sptEstimator_h

#include <cmath>

namespace spt
{
/**
 * 1 - exp(-tau) in float as the composite shader forms it (GLSL has no
 * expm1): a series below 1e-3, where 1 - exp(-tau) would lose digits.
 */
inline float coverageOpacity(float tau)
{
  if (!(tau > 0.0f))
  {
    return 0.0f;
  }
  return tau < 1e-3f ? tau * (1.0f - 0.5f * tau * (1.0f - tau / 3.0f)) : 1.0f - std::exp(-tau);
}

/**
 * The premultiplied RGBA of one pixel (see the file's comment): particleSum
 * and coverageSum as the two passes leave them, out the estimate.
 */
inline void coverageRatioEstimate(const float particleSum[4], const float coverageSum[4], float out[4])
{
  const float tau = coverageSum[3];
  const float alpha = coverageOpacity(tau);
  if (!(alpha > 0.0f))
  {
    out[0] = out[1] = out[2] = out[3] = 0.0f;
    return;
  }
  const bool particles = particleSum[3] > 0.0f;
  const float scale = alpha / (particles ? particleSum[3] : tau);
  const float* colourSum = particles ? particleSum : coverageSum;
  for (int c = 0; c < 3; ++c)
  {
    out[c] = colourSum[c] * scale;
  }
  out[3] = alpha;
}
}

#endif
