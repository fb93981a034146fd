/**
 * @file sptTransferFunctionTable.h
 * @brief The per-transfer-function tables the GPU samples: cumulative
 *        extinction S(s), extinction sigma(s) and colour c(s) at Size evenly
 *        spaced scalars over [ScalarMin, ScalarMax] (docs/model.md sections 3-4).
 *
 * S is exact at every entry (spt::TransferFunction::CumulativeExtinction) and
 * stored relative to S(ScalarMin), so float keeps its digits where the data
 * is. Between entries the shader interpolates linearly, and inverts that same
 * piecewise-linear S when it samples a particle's depth.
 */
#ifndef sptTransferFunctionTable_h
#define sptTransferFunctionTable_h

#include "sptStochasticModelModule.h" // For export macro

#include <vector>

namespace spt
{
class TransferFunction;

struct TransferFunctionTable
{
  double ScalarMin = 0.0, ScalarMax = 1.0;
  int Size = 0;
  /// Size x 4: S(s_i) - S(min) as a float, sigma(s_i), the rest of S(s_i) - S(min)
  /// below that float, and S(s_{i+1}) - S(s_i).
  std::vector<float> Extinction;
  std::vector<float> Color;      ///< Size x 4: r, g, b, 1
  /**
   * The track-length estimator's cumulative colour G_c(s) - G_c(min)
   * (sptTrackLength.h), empty unless BuildColorCumulativeTable filled it:
   * three rows of Size x 4 (r, g, b, 0), row 0 the high floats, row 1 the
   * rests below them, row 2 the steps to the next entry, as Extinction's S.
   */
  std::vector<float> ColorCumulative;
  /**
   * A guide to the inverse of S (TableGuidedInverseCumulative): Size cells
   * of equal width in S (cell = floor(target * GuideScale) in float, clamped);
   * per cell, the range [first, last] of entries (as floats) in which the
   * binary search of any float target of that cell ends, in either direction.
   * It narrows the search from all entries to a few, with the same result.
   */
  std::vector<float> Guide;
  float GuideScale = 0.0f;

  /// Scalar of entry i.
  double ScalarAt(int i) const
  {
    return this->ScalarMin + (this->ScalarMax - this->ScalarMin) * i / (this->Size - 1);
  }
};

///@{
/**
 * The table as the shader reads it (sptTransferFunctionTableFS.glsl mirrors
 * these line for line): S and sigma interpolated linearly between entries,
 * scalars clamped to the table's range.
 */
SPTSTOCHASTICMODEL_EXPORT double TableCumulative(const TransferFunctionTable& table, double s);
SPTSTOCHASTICMODEL_EXPORT double TableExtinction(const TransferFunctionTable& table, double s);
///@}

/**
 * S(b) - S(a) from the table's parts (high floats, their rests, the steps),
 * so that it keeps its digits where S is large and sigma small; the shader's
 * tableCumulativeDifference in the same order of operations.
 */
SPTSTOCHASTICMODEL_EXPORT double TableCumulativeDifference(
  const TransferFunctionTable& table, double a, double b);

/**
 * Inverse of the table's S: the scalar where S reaches target first when
 * walking the scalars upwards (increasing) or downwards; in flat stretches
 * (zero opacity) that is the stretch's near end, seen along the ray.
 */
SPTSTOCHASTICMODEL_EXPORT double TableInverseCumulative(
  const TransferFunctionTable& table, double target, bool increasing);

/**
 * TableInverseCumulative as the shader computes it, for a float target: the
 * binary search starts from the guide's range for the target's cell instead
 * of from every entry, and both directions share one search (the first
 * entry with S >= target upwards, with S > target downwards). The same entry,
 * hence the same result, as TableInverseCumulative (unit-tested).
 */
SPTSTOCHASTICMODEL_EXPORT double TableGuidedInverseCumulative(
  const TransferFunctionTable& table, float target, bool increasing);

/// Fills table.Guide and GuideScale from table.Extinction's S (BuildTransferFunctionTable calls it).
SPTSTOCHASTICMODEL_EXPORT void BuildInverseGuide(TransferFunctionTable& table);

/// The guide cell of a float target, as the shader computes it (float arithmetic).
SPTSTOCHASTICMODEL_EXPORT int TableGuideCell(const TransferFunctionTable& table, float target);

/// Scalar width below which a segment uses the small-ds limit (docs/model.md section 5):
/// one table entry, where float differences of S still keep their digits.
SPTSTOCHASTICMODEL_EXPORT double LimitSwitchWidth(const TransferFunctionTable& table);

/**
 * The extinction the small-ds limit uses at scalar s: the table's S over one
 * switch width centred on s (clamped to the table), (S(s + h/2) - S(s - h/2)) / h.
 * It is the difference quotient of a segment one switch width long, so the
 * limit joins the quotient continuously, and it keeps a transfer-function
 * peak narrower than an entry (sigma sampled at the entries would miss it).
 */
SPTSTOCHASTICMODEL_EXPORT double TableLimitExtinction(const TransferFunctionTable& table, double s);

/**
 * The pair of scalars a segment from sFront to sBack reads the table at:
 * where |sBack - sFront| is at most LimitSwitchWidth (the small-ds limit;
 * returns true), one switch width around the middle, clamped to the table
 * (TableLimitExtinction's interval); otherwise the segment's ends. Shared by
 * the optical depth and the track-length colour (sptTrackLength.h).
 */
SPTSTOCHASTICMODEL_EXPORT bool TableSegmentScalars(
  const TransferFunctionTable& table, double sFront, double sBack, double& a, double& b);

/**
 * tau_seg of a segment of length L from sFront to sBack as the shader forms
 * it: segmentOpticalDepth (sptOpticalModel.h) with
 * TableCumulativeDifference(sFront, sBack) and
 * TableLimitExtinction((sFront + sBack) / 2), value for value, but reading
 * the table at one pair of scalars whichever branch applies (the ends, or
 * one switch width around the middle), since a SIMD lane pays for both
 * branches. cumulativeFront is S there at the first of the pair: S(sFront)
 * where the quotient applies (what the particle's inversion needs).
 */
SPTSTOCHASTICMODEL_EXPORT double TableSegmentOpticalDepth(const TransferFunctionTable& table,
  double length, double sFront, double sBack, double& cumulativeFront);

/**
 * The stochastic rule for one fragment (docs/model.md section 4): a segment of
 * length L whose scalar goes from sFront to sBack gets a particle iff
 * tau* = -ln(1 - u) < tau_seg; then w in [0, 1] is where it lies (fraction of
 * the segment from the front). Returns false when there is no particle.
 */
SPTSTOCHASTICMODEL_EXPORT bool SampleParticleFraction(const TransferFunctionTable& table,
  double length, double sFront, double sBack, double u, double& w);

/**
 * Tabulates tf over the scalar range [low, high] (the data's range). A zero
 * range is widened a little around the value so the table stays well formed.
 */
SPTSTOCHASTICMODEL_EXPORT TransferFunctionTable BuildTransferFunctionTable(
  const TransferFunction& tf, double low, double high, int size);
}

#endif
