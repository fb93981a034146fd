/**
 * @file sptPieceCoverageSeries.h
 * @brief The coverage integral J of one linear piece (sptDisjointRayIntegral.h)
 *        by the 4-point Gauss rule without an exp or a log at its nodes.
 *
 * The rule needs 1 - exp(-tau(x)) at four nodes; computed directly that is a
 * logarithm (the closed-form depth) and an exponential per node, most of what
 * the exact mapper spends on a ray. Here, with v = x / L - 1/2 in [-1/2, 1/2],
 * the opacity a = a_m + da v, r = da / (1 - a_m), lambda = L / u:
 *
 *   -ln(1 - a(v)) = g + sum_k r^k v^k / k          (g = -ln(1 - a_m)),
 *   tau(v) = lambda [g (v + 1/2) + sum_k r^k (v^(k+1) - (-1/2)^(k+1)) / (k (k+1))],
 *
 * a polynomial in v once truncated at k = K, with g taken from the piece's
 * exact depth (tau(1/2) = lambda [g + sum_(k even) r^k / (k (k+1) 2^k)]), so
 * no logarithm is needed; and 1 - exp(-tau) at each node is its Taylor
 * polynomial of degree N. Both truncations have proven remainders (in the
 * source); K and N are the smallest that fit in what the rule's own bound
 * (PieceGaussErrorBound) leaves of the tolerance.
 */
#ifndef sptPieceCoverageSeries_h
#define sptPieceCoverageSeries_h

#include "sptRenderingReferenceModule.h" // For export macro

namespace spt
{
struct LinearPiece;

/// Orders the series path chose (for tests and tuning).
struct PieceSeriesOrders
{
  int DepthTerms = 0;  ///< K: powers of r kept in tau(v)
  int TaylorDegree = 0; ///< N: degree of 1 - exp(-tau)'s Taylor polynomial
};

/**
 * J = integral over [0, Length] of 1 - exp(-tau(x)) by the 4-point Gauss rule
 * with tau and 1 - exp(-tau) at the nodes from truncated series, its whole
 * error (the rule's bound gaussBound, both truncations, rounding) within
 * tolerance (absolute). tau is the piece's exact depth
 * (PieceOpticalDepthTo(piece, Length)). Returns false, leaving coverage alone,
 * where no truncation up to the highest orders fits (thick pieces, steep
 * opacity): then integrate the nodes directly.
 */
SPTRENDERINGREFERENCE_EXPORT bool PieceCoverageBySeries(const LinearPiece& piece, double tau,
  double gaussBound, double tolerance, double& coverage, PieceSeriesOrders* orders = nullptr);

/**
 * A proven bound on |tau_K(v) - tau(v)| over the piece, for the series of
 * tau truncated after r^K (g taken from the exact depth): at most
 * 2 lambda q^(K+1) / ((K+1) (K+2) (1 - q)), q = |r| / 2 (infinite for q >= 1).
 */
SPTRENDERINGREFERENCE_EXPORT double PieceDepthSeriesBound(const LinearPiece& piece, int terms);

/// tau_K(x), x in [0, Length]: the depth's series truncated after r^terms
/// (terms <= 12), g from the exact depth tau; for the test of its bound.
SPTRENDERINGREFERENCE_EXPORT double PieceDepthBySeries(
  const LinearPiece& piece, double tau, int terms, double x);
}

#endif
