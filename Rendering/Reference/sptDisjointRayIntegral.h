/**
 * @file sptDisjointRayIntegral.h
 * @brief The exact integral along a ray whose segments do not overlap (one
 *        conforming mesh, or volumes apart along this ray): the same result
 *        as spt::IntegrateRay, at a fraction of its cost.
 *
 * On a piece where the opacity a(x) and the colour c(x) are linear (a
 * segment split at the transfer function's breakpoints), the emission
 * integral of one medium integrates by parts, since sigma exp(-tau) is the
 * derivative of F = 1 - exp(-tau):
 *
 *   E = integral_0^L c sigma exp(-tau) dx = c(L) F(L) - c' J,
 *   J = integral_0^L (1 - exp(-tau(x))) dx,
 *
 * tau(x) exact in closed form (meanExtinctionOfLinearOpacity). One scalar
 * integral, with an integrand of one exp and one log, replaces the RGB
 * integral of spt::IntegrateRay's general mixture (several media per piece);
 * it is integrated to the piece's share of the tolerance by a 4-point Gauss
 * rule where a proven bound on its error allows (thin pieces), else by
 * adaptive Gauss-Kronrod 3/7. Where segments overlap the caller falls back to
 * spt::IntegrateRay.
 */
#ifndef sptDisjointRayIntegral_h
#define sptDisjointRayIntegral_h

#include "sptRayIntegral.h"
#include "sptRenderingReferenceModule.h" // For export macro

#include <array>
#include <vector>

namespace spt
{
class TransferFunction;
class LinearTransferTable;

/// One medium on [0, Length] with a(x) linear from Opacity0 to Opacity1
/// (in [0, MaximumUnitOpacity]) and c(x) linear from Color0 to Color1.
struct LinearPiece
{
  double Length;
  double Opacity0, Opacity1;
  double InverseUnitDistance;
  std::array<double, 3> Color0, Color1;
};

/// tau(x) over [0, x] of piece: exact.
SPTRENDERINGREFERENCE_EXPORT double PieceOpticalDepthTo(const LinearPiece& piece, double x);

/// J = integral over [0, Length] of 1 - exp(-tau(x)), to tolerance (absolute):
/// the 4-point Gauss rule where PieceGaussErrorBound is within tolerance,
/// adaptive Gauss-Kronrod 3/7 elsewhere. tau: the piece's whole depth, if known.
SPTRENDERINGREFERENCE_EXPORT double PieceCoverageIntegral(const LinearPiece& piece, double tolerance);
SPTRENDERINGREFERENCE_EXPORT double PieceCoverageIntegral(
  const LinearPiece& piece, double tolerance, double tau);

/**
 * A proven bound on the error of the 4-point Gauss-Legendre rule for J
 * (PieceCoverageByGauss), from the analytic continuation of the integrand to
 * a disc around the piece (Cauchy's estimate; the proof is in the source);
 * infinite where the piece is too thick or its opacity too steep for it.
 * tau is the piece's depth, PieceOpticalDepthTo(piece, Length).
 */
SPTRENDERINGREFERENCE_EXPORT double PieceGaussErrorBound(const LinearPiece& piece, double tau);
/// J by the 4-point Gauss-Legendre rule (no error control of its own).
SPTRENDERINGREFERENCE_EXPORT double PieceCoverageByGauss(const LinearPiece& piece);

/// The emitted colour of piece relative to the transmittance at its start,
/// each channel to tolerance (absolute).
SPTRENDERINGREFERENCE_EXPORT std::array<double, 3> PieceEmission(
  const LinearPiece& piece, double tolerance);
/// The same, given the piece's depth tau (PieceOpticalDepthTo(piece, Length)).
SPTRENDERINGREFERENCE_EXPORT std::array<double, 3> PieceEmission(
  const LinearPiece& piece, double tolerance, double tau);

/// Adaptive Gauss-Kronrod 3/7 of f on [a, b] to tolerance (absolute);
/// exposed for its unit test.
template <typename Function>
double IntegrateAdaptively37(const Function& f, double a, double b, double tolerance, int depth = 0);

/**
 * The integral over [0, tEnd] of segments (sorted by TFront here) when no
 * two overlap by more than 1e-9 of tEnd: true with result; false, leaving
 * result alone, when some do (then use spt::IntegrateRay). Segments holding
 * no medium may be in the list. transferFunctions[m] belongs to volume m.
 */
SPTRENDERINGREFERENCE_EXPORT bool IntegrateDisjointSegments(std::vector<RaySegment>& segments,
  const std::vector<const TransferFunction*>& transferFunctions, double tEnd, double tolerance,
  RayIntegral& result);

/// The same with each volume's transfer function as a prepared table
/// (LinearTransferTable, built once per transfer function): what a renderer
/// that integrates many rays calls.
SPTRENDERINGREFERENCE_EXPORT bool IntegrateDisjointSegments(std::vector<RaySegment>& segments,
  const std::vector<const LinearTransferTable*>& tables, double tEnd, double tolerance,
  RayIntegral& result);

/**
 * The integral over [0, tEnd] of segments that may overlap: where no two
 * overlap (by more than 1e-9 of tEnd) as above, each cluster of overlapping
 * segments by the general mixture (spt::IntegrateRay) over the cluster's
 * stretch, to tolerance times the cluster's weight in the pixel (1 - exp(-tau)
 * of its exact depth), so that all errors still sum to at most tolerance.
 * tables[m] and transferFunctions[m] belong to volume m; cluster is scratch.
 */
SPTRENDERINGREFERENCE_EXPORT RayIntegral IntegrateSegments(std::vector<RaySegment>& segments,
  const std::vector<const LinearTransferTable*>& tables,
  const std::vector<const TransferFunction*>& transferFunctions, double tEnd, double tolerance,
  std::vector<RaySegment>& cluster);
}

#include "sptDisjointRayIntegral.txx"

#endif
