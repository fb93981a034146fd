// The transfer function's tables, as sptTransferFunctionTable.cxx and
// sptTrackLength.cxx read them: look-ups, the guided inverse of S, a
// segment's optical depth and its colour track. Spliced into
// sptStochasticTetrahedraFS.glsl by the mapper (//SPT::Tables), after the
// tables' uniforms; SPT_CELL_SCALARS and SPT_TRACK_PASS as there.

// ---- sptTransferFunctionTable.cxx ---------------------------------------
void locate(float s, out int index, out float fraction)
{
  float x = clamp((s - tableMin) / tableSpan, 0.0, 1.0) * float(tableSize - 1);
  index = min(int(floor(x)), tableSize - 2);
  fraction = x - float(index);
}

float entryCumulative(int i)
{
  return texelFetch(extinctionTable, i, 0).r;
}

float tableExtinction(float s)
{
  int i;
  float f;
  locate(s, i, f);
  return mix(texelFetch(extinctionTable, i, 0).g, texelFetch(extinctionTable, i + 1, 0).g, f);
}

#ifndef SPT_CELL_SCALARS
// TableGuidedInverseCumulative: the binary search over the few entries the
// guide gives for the target's cell (not over all of them), one search for
// both directions: the same entry as the full search, so the same result.
// (Both branches of an if, and a loop to its longest lane, cost every
// fragment on a SIMD CPU: hence one search, and a short one.)
float tableInverseCumulative(float target, bool increasing)
{
  int last = tableSize - 1;
  float guideCell = floor(target * guideScale);
  int cell = guideCell >= 0.0 ? int(min(guideCell, float(last))) : 0; // NaN: cell 0
  vec2 range = texelFetch(guideTable, cell, 0).rg;
  int low = int(range.x);
  int high = int(range.y);
  while (low < high)
  {
    int middle = (low + high) / 2;
    float entry = entryCumulative(middle);
    if (increasing ? entry >= target : entry > target)
    {
      high = middle;
    }
    else
    {
      low = middle + 1;
    }
  }
  int first = increasing ? min(low, last) - 1 : max(low - 1, 0);
  if (increasing ? first < 0 : first == last)
  {
    return increasing ? tableMin : tableMin + tableSpan;
  }
  float s0 = entryCumulative(first);
  float s1 = entryCumulative(first + 1);
  float f = s1 > s0 ? (target - s0) / (s1 - s0) : (increasing ? 1.0 : 0.0);
  float entryScalar = float(first) + clamp(f, 0.0, 1.0);
  return tableMin + tableSpan * entryScalar / float(last);
}

// A segment's optical depth tau as TableSegmentOpticalDepth forms it
// (segmentOpticalDepth's value), with the table reads it took: one pair for
// either branch, the ends (a, b = sFront, sBack) or one switch width around
// the middle when |ds| is within it (limit); a SIMD lane pays for both
// branches of a select. The track pass reads its colour at the same entries,
// and the particle pass inverts from the front's entry.
struct SegmentDepth
{
  float tau;
  float ds;
  bool limit;
  float sMiddle;
  float a;
  float b;
  int i;
  int j;
  float fa;
  float fb;
  vec4 ea;
};

SegmentDepth tableSegmentDepth(float len, float sFront, float sBack)
{
  SegmentDepth d;
  d.ds = sBack - sFront;
  d.limit = abs(d.ds) <= switchWidth;
  d.sMiddle = 0.5 * (sFront + sBack);
  d.a = d.limit ? max(d.sMiddle - 0.5 * switchWidth, tableMin) : sFront;
  d.b = d.limit ? min(d.sMiddle + 0.5 * switchWidth, tableMin + tableSpan) : sBack;
  locate(d.a, d.i, d.fa);
  locate(d.b, d.j, d.fb);
  d.ea = texelFetch(extinctionTable, d.i, 0);
  vec4 eb = texelFetch(extinctionTable, d.j, 0);
  float difference = ((eb.r - d.ea.r) + (eb.b - d.ea.b)) + (d.fb * eb.a - d.fa * d.ea.a);
  d.tau = !d.limit ? len * max(difference / d.ds, 0.0)
    : d.b > d.a    ? len * (difference / (d.b - d.a))
                   : len * (d.sMiddle < tableMin ? extinctionEnds.x : extinctionEnds.y);
  return d;
}
#endif

vec3 tableColor(float s)
{
  int i;
  float f;
  locate(s, i, f);
  return mix(texelFetch(colorTable, i, 0).rgb, texelFetch(colorTable, i + 1, 0).rgb, f);
}

#ifdef SPT_TRACK_PASS
// ---- sptTrackLength.cxx ---------------------------------------------------
#ifdef SPT_CELL_SCALARS
// One scalar per cell: c sigma constant, the track is its length times it.
vec4 tableSegmentTrack(float len, float sCell, float sUnused)
{
  float tau = len * tableExtinction(sCell);
  return vec4(tau * tableColor(sCell), tau);
}
#else
// TableSegmentTrack: X_1 as TableSegmentOpticalDepth, X_c the same quotient
// (or limit) of G_c (TableColorCumulativeDifference), from one pair of scalars.
vec4 tableSegmentTrack(float len, float sFront, float sBack)
{
  SegmentDepth d = tableSegmentDepth(len, sFront, sBack);
  vec3 colorDifference =
    ((texelFetch(colorCumulativeTable, ivec2(d.j, 0), 0).rgb -
       texelFetch(colorCumulativeTable, ivec2(d.i, 0), 0).rgb) +
      (texelFetch(colorCumulativeTable, ivec2(d.j, 1), 0).rgb -
        texelFetch(colorCumulativeTable, ivec2(d.i, 1), 0).rgb)) +
    (d.fb * texelFetch(colorCumulativeTable, ivec2(d.j, 2), 0).rgb -
      d.fa * texelFetch(colorCumulativeTable, ivec2(d.i, 2), 0).rgb);
  vec3 track = !d.limit ? len * max(colorDifference / d.ds, vec3(0.0))
    : d.b > d.a         ? len * (colorDifference / (d.b - d.a))
                        : d.tau * tableColor(d.sMiddle < tableMin ? tableMin : tableMin + tableSpan);
  return vec4(track, d.tau);
}
#endif
#endif // SPT_TRACK_PASS
