/**
 * @file sptTrackLength.h
 * @brief The track-length estimator of docs/model.md section 7, as small pure
 *        functions: what sptStochasticTetrahedraFS.glsl's SPT_TRACK_PASS and
 *        sptTranslucentSurfaceFS.glsl's compute, line for line.
 *
 * One repetition's nearest particle lies at t* with P(t* > t) = T(t). Every
 * segment in front of t* then adds, per channel, the integral of c sigma dt
 * from its entry up to min(exit, t*) (X_c), and the integral of sigma dt
 * (X_1, c = 1); a translucent surface at depth d <= t* (its own particle
 * included) adds a c and a. E[X_c] = I and E[X_1] = 1 - T, so
 *
 *   I_hat = (1 - T) * sum_r X_c,r / sum_r X_1,r,
 *
 * T from the analytic-coverage pass, is consistent (bias O(1/LR)) and has
 * nearly no colour noise: the colour is integrated, not sampled.
 *
 * The segment integrals are exact from cumulative tables, as the particle's
 * inverse CDF is: with s linear along a segment of length L from s_f to s_b,
 * integral of c sigma dt = L (G_c(s_b) - G_c(s_f)) / (s_b - s_f), G_c the
 * cumulative colour (TransferFunction::CumulativeColor), and the small-ds
 * limit L * (the quotient over one switch width around the middle), as for
 * tau (TableSegmentOpticalDepth). X_1 is exactly TableSegmentOpticalDepth
 * of the clipped segment.
 *
 * On the GPU the batch's t* come back from the particles' window depths;
 * a segment within that depth's rounding of t* first checks whether t* is
 * its own particle (the same random number, fraction and written depth as
 * the particle pass) and then ends its track at the particle's exact
 * fraction, in every depth mode (as the particle estimators take its colour
 * there): exact however short the mean free path is next to the depth's
 * resolution. Other segments clip at t* (trackClip).
 *
 * Where sum_r X_1 = 0 but 1 - T > 0 (no segment of positive optical depth
 * in front of any repetition's t*: with probability 0 in exact arithmetic,
 * only by rounding a particle onto its segment's entry), the colour is the
 * coverage pass's optical-depth-weighted mean, as in the particle ratio
 * estimator (sptEstimator.h); where 1 - T = 0 the estimate is 0.
 */
#ifndef sptTrackLength_h
#define sptTrackLength_h

#include "sptEstimator.h"
#include "sptStochasticModelModule.h" // For export macro

#include <algorithm>

namespace spt
{
class TransferFunction;
struct TransferFunctionTable;

/// Fills table.ColorCumulative from tf over the table's scalars (exact at every entry).
SPTSTOCHASTICMODEL_EXPORT void BuildColorCumulativeTable(
  const TransferFunction& tf, TransferFunctionTable& table);

/**
 * G_c(b) - G_c(a) for channel c from the table's parts (high floats, rests,
 * steps), in TableCumulativeDifference's order of operations.
 */
SPTSTOCHASTICMODEL_EXPORT double TableColorCumulativeDifference(
  const TransferFunctionTable& table, double a, double b, int channel);

/**
 * One segment's track (X_c r, g, b and X_1) of length L from sFront to
 * sBack, as the shader forms it: X_1 = TableSegmentOpticalDepth, X_c the
 * same quotient (or limit) of G_c, from the same pair of scalars.
 */
SPTSTOCHASTICMODEL_EXPORT void TableSegmentTrack(const TransferFunctionTable& table,
  double length, double sFront, double sBack, double track[4]);

/**
 * The part of a segment [tIn, tOut] in front of the nearest particle tStar
 * (all along one ray): its length, clamped to [0, tOut - tIn], and the
 * scalar at its end, on the segment's linear scalar.
 */
template <typename Real>
inline void trackClip(Real tIn, Real tOut, Real tStar, Real sFront, Real sBack, Real& length,
  Real& sEnd)
{
  const Real full = tOut - tIn;
  length = std::min(std::max(tStar - tIn, Real(0)), full);
  const Real w = full > Real(0) ? length / full : Real(0);
  sEnd = sFront + w * (sBack - sFront);
}

/**
 * The premultiplied RGBA of one pixel: trackSum as the track passes leave it
 * (RGB sum of X_c, A sum of X_1), coverageSum as the analytic-coverage pass
 * leaves it (sptEstimator.h). The same arithmetic as the particle ratio
 * estimator, whose count m becomes the sum of X_1 (see the file's comment).
 */
inline void trackLengthEstimate(const float trackSum[4], const float coverageSum[4], float out[4])
{
  coverageRatioEstimate(trackSum, coverageSum, out);
}
}

#endif
