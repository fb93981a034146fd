// ---- sptClipping.h: spliced in by the mapper only under SPT_CLIP_PLANES ----
// The mapper's clipping planes in eye coordinates, unit normals: what is kept
// is dot(plane.xyz, x) + plane.w >= 0 (vtkAbstractMapper's planes keep the
// side their normal points to, as VTK's volume mappers do).
uniform vec4 clipPlanes[SPT_CLIP_PLANES];

// ClipSegmentToHalfSpaces: clips [tIn, tOut] of the ray base + t direction
// to every plane; false when nothing is left. The kept part of a line is one
// interval, so the segment keeps one piece, and everything after (the
// scalars at its ends, tau_seg, the particle, the track) is that piece's.
// Selects rather than branches and no return inside the loop: a SIMD CPU
// (llvmpipe) pays for every branch of every lane, and masks a loop's early
// exit. A plane parallel to the ray (rate 0) moves neither end: its
// crossing is not selected, and it keeps nothing if base is on its clipped side.
bool clipSegmentToHalfSpaces(vec3 base, vec3 direction, inout float tIn, inout float tOut)
{
  bool kept = true;
  for (int k = 0; k < SPT_CLIP_PLANES; ++k)
  {
    float at = dot(clipPlanes[k].xyz, base) + clipPlanes[k].w;
    float rate = dot(clipPlanes[k].xyz, direction);
    float crossing = -at / rate;
    tIn = rate > 0.0 ? max(tIn, crossing) : tIn;
    tOut = rate < 0.0 ? min(tOut, crossing) : tOut;
    kept = kept && (rate != 0.0 || at >= 0.0);
  }
  return kept && tOut > tIn;
}
