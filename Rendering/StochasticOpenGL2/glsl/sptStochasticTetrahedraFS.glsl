//VTK::System::Dec
//VTK::Output::Dec
// Stochastic projected tetrahedra, fragment stage: one fragment per cell and
// pixel. It intersects the pixel's ray with its tetrahedron, clips the segment
// to the near plane and to the opaque scene, and applies the stochastic rule
// of docs/model.md section 4: a particle exists iff tau* = -ln(1 - u) < tau_seg,
// and lies at the depth selected by SPT_DEPTH_MODE. The functions mirror
// Module/sptOpticalModel.h, sptRandom.h and sptTransferFunctionTable.cxx
// line for line, with the same names (TableSegmentOpticalDepth is inlined
// in main, where its front entry also gives S(sFront)).
//
// Variants (sptShaderVariant.h), so a scene pays only for what it uses:
// SPT_DEPTH_MODE, SPT_PARALLEL_PROJECTION; SPT_OPAQUE_DEPTH when the renderer
// has opaque geometry (else nothing can end a segment before its exit face);
// SPT_CELL_SCALARS when the scalar is constant per cell (ds = 0: no
// interpolation, no table inversion); SPT_MULTI_VOLUME when several volumes
// share the repetition or one is drawn in several batches (each volume and
// batch numbers its cells from cellOffset); SPT_STRATIFIED when the
// estimator stratifies each fragment's numbers over the repetitions;
// SPT_COVERAGE_PASS for the analytic-coverage estimators' one additive pass per
// frame, which writes (tau_seg * colour at the segment's middle, tau_seg)
// for every segment, with no random number and no particle (sptEstimator.h);
// SPT_TRACK_PASS for the track-length estimator's pass after a batch of up to
// 16 repetitions, which writes, for every segment, the sum over the batch of
// the integral of (c sigma, sigma) from its entry up to each repetition's
// nearest particle (Module/sptTrackLength.h: trackClip, TableSegmentTrack),
// with no random number and no particle. SPT_SHADE and SPT_GRADIENT_OPACITY
// (sptShadingFS.glsl, spliced in below the uniforms) shade the colour and scale the
// extinction by the cell's gradient (docs/model.md section 8).
// SPT_CLIP_PLANES (their number) when the mapper has clipping planes: each
// segment is clipped to what they keep before anything is computed on it
// (sptClipPlanes.glsl, spliced at SPT::Clip). SPT_POINT_NORMALS: the normal at each
// point where a colour is taken, from the cell's vertex gradients.
//SPT::Defines

uniform samplerBuffer cells;        // 5 texels per cell: vertex 0 xyz (model, shifted) and the
                                    // sum of its edges' lengths, then per vertex k the gradient
                                    // of its barycentric coordinate (model axes) and its scalar
#ifdef SPT_OPAQUE_DEPTH
uniform sampler2D opaqueDepth;      // the scene's depth under this viewport
uniform mat4 clipToEye;
uniform vec2 viewportSize;
#endif
uniform sampler1D extinctionTable;  // per entry: S(s) - S(min) high float, sigma(s), rest of S, step of S
uniform sampler1D colorTable;       // per entry: r, g, b
#ifndef SPT_CELL_SCALARS
uniform sampler1D guideTable;       // per S cell: the entries the inverse's search spans
uniform float guideScale;           // S cells per unit of S
#endif
uniform mat4 modelToEye;
uniform mat3 eyeToModel;            // the inverse of modelToEye's linear part
uniform mat4 eyeToClip;
uniform float nearDistance;
uniform float tableMin;
uniform float tableSpan;
uniform int tableSize;
#ifndef SPT_CELL_SCALARS
uniform float switchWidth;
uniform vec2 extinctionEnds;        // sigma at the table's first and last entries
#endif
#ifdef SPT_TRACK_PASS
uniform sampler2D colorCumulativeTable; // rows: G_c(s) - G_c(min) high floats, rests, steps
uniform sampler2D particleDepths0;  // the batch's nearest particles' window depths (1: none),
uniform sampler2D particleDepths1;  // repetition k in texture k / 4, channel k % 4
uniform sampler2D particleDepths2;
uniform sampler2D particleDepths3;
uniform int trackCount;             // repetitions in the batch, 1 to 16
uniform mat4 depthToEye;            // clip to eye (as clipToEye, which only SPT_OPAQUE_DEPTH has)
uniform vec2 trackViewportSize;
#endif
#ifdef SPT_MULTI_VOLUME
uniform int cellOffset;             // this draw's first cell number in the random numbers
#endif
uniform int repetition;
uniform int seed;

in vec3 eyePosition;

// ---- sptRandom.h: sptRandomNumbers.glsl, spliced in by the mapper -------
//SPT::Random
//SPT::Clip

//SPT::Shading
#if defined(SPT_TRACK_PASS) && !defined(SPT_CELL_GRADIENT)
vec4 trackPiece(vec4 track, float w) { return track; } // unshaded: as it is
#endif

// ---- sptOpticalModel.h --------------------------------------------------
float exponentialSample(float u)
{
  return -log(1.0 - u);
}

// ---- the tables: sptTransferFunctionTableFS.glsl, spliced in by the mapper
//SPT::Tables

#ifdef SPT_TRACK_PASS
// The particle pass's particle of this cell in repetition r, if any, when
// the depth it was written at (the depth mode's) is d: its exact fraction w
// along the segment, where its own track ends in every depth mode (as its
// colour is taken there in the particle estimators); else -1. The same
// arithmetic as main's particle.
float ownParticleFraction(vec2 pixel, uint randomCell, uint r, float tauSegment, float len,
  float sFront, float sBack, float tBase, float tIn, vec3 rayStart, vec3 direction, float d)
{
#ifdef SPT_STRATIFIED
  float u = stratifiedUniform(uint(pixel.x), uint(pixel.y), randomCell, r, uint(seed));
#else
  float u = fragmentUniform(uint(pixel.x), uint(pixel.y), randomCell, r, uint(seed));
#endif
  float tauStar = exponentialSample(u);
#ifdef SPT_GRADIENT_OPACITY
  tauStar /= sptExtinctionScale; // tau* < m tau_seg, and the inverse at tau* / m
#endif
  if (!(tauStar < tauSegment))
  {
    return -1.0;
  }
#ifdef SPT_CELL_SCALARS
  float w = clamp(tauStar / tauSegment, 0.0, 1.0);
#else
  float w;
  float ds = sBack - sFront;
  if (abs(ds) <= switchWidth)
  {
    w = tauStar / tauSegment;
  }
  else
  {
    int i;
    float fa;
    locate(sFront, i, fa);
    vec4 ea = texelFetch(extinctionTable, i, 0);
    float target = (ea.r + ea.b + fa * ea.a) + tauStar * ds / len;
    w = (tableInverseCumulative(target, ds > 0.0) - sFront) / ds;
  }
  w = clamp(w, 0.0, 1.0);
#endif
  float written = w;
#if SPT_DEPTH_MODE == 1
  written = 0.0;
#elif SPT_DEPTH_MODE == 2
  written = 0.5;
#elif SPT_DEPTH_MODE == 3
  written = 1.0;
#endif
  vec4 clip = eyeToClip * vec4(rayStart + (tBase + tIn + written * len) * direction, 1.0);
  return clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0) == d ? w : -1.0;
}
#endif

// ---- the fragment ---------------------------------------------------------
void main()
{
  int cell = gl_PrimitiveID / 4; // in this volume's cell buffer
  int texel = 5 * cell;           // sptCellBuffers: TexelsPerCell
  // The cell in a frame at its vertex 0 (model axes), where its barycentric
  // gradients were computed in double at upload: exact to float's relative
  // precision however thin the cell is next to its distance from the camera.
  vec4 first = texelFetch(cells, texel);
  vec4 corner = modelToEye * vec4(first.xyz, 1.0);
  vec3 cornerEye = corner.xyz / corner.w;

#ifdef SPT_PARALLEL_PROJECTION
  vec3 rayStart = vec3(eyePosition.xy, 0.0);
  vec3 direction = vec3(0.0, 0.0, -1.0);
  float tNear = nearDistance;
#else
  vec3 rayStart = vec3(0.0);
  vec3 direction = normalize(eyePosition);
  float tNear = nearDistance / max(-direction.z, 1e-20);
#endif
  // Ray parameters are measured from the ray's point nearest the cell
  // (tBase from the camera), so that the segment's length is a difference
  // of small numbers: a cell 1e-6 thick at distance 1e3 keeps its length.
  // The ray then goes into the cell's frame (the eye's t is kept: the map
  // is linear): origin and direction in model axes.
  float tBase = dot(cornerEye - rayStart, direction);
  vec3 origin = eyeToModel * (rayStart + tBase * direction - cornerEye);
  vec3 along = eyeToModel * direction;
  // The cell's edges (summed) in units of t: exact for a rigid or uniformly
  // scaled matrix, as the edges measured in eye space were.
  float extent = first.w / length(along);

  // The segment: clip the ray by the four inward face planes, where vertex
  // k's barycentric coordinate is g_k . x + [k == 0] along the ray.
  float tIn = tNear - tBase;
  float tOut = 3.0e38;
  vec4 weightAtOrigin;
  vec4 weightRate;
  float s[4];
#ifdef SPT_CELL_GRADIENT
  vec3 gradientModel = vec3(0.0); // sum of (s_k - s_0) g_k: exactly 0 for cell scalars
#endif
  for (int k = 0; k < 4; ++k)
  {
    vec4 plane = texelFetch(cells, texel + 1 + k);
    s[k] = plane.w; // the same four times for cell scalars
#ifdef SPT_CELL_GRADIENT
    gradientModel += (plane.w - s[0]) * plane.xyz;
#endif
    float inside = dot(plane.xyz, origin) + (k == 0 ? 1.0 : 0.0);
    float rate = dot(plane.xyz, along);
    weightAtOrigin[k] = inside;
    weightRate[k] = rate;
    // A ray in (or within rounding of) a face's plane: the rasterizer gave
    // this pixel to this cell or its neighbour across that face, not both,
    // so the face must not clip it away on a rounding error's sign.
    const float parallel = 1e-6;
    if (abs(rate) * extent <= parallel)
    {
      if (inside < -parallel)
      {
        discard;
      }
      weightRate[k] = 0.0;
    }
    else if (rate > 0.0)
    {
      tIn = max(tIn, -inside / rate);
    }
    else
    {
      tOut = min(tOut, -inside / rate);
    }
  }

#ifdef SPT_CLIP_PLANES
  // The clipping planes keep one piece of the segment (or none).
  if (!clipSegmentToHalfSpaces(rayStart + tBase * direction, direction, tIn, tOut))
  {
    discard;
  }
#endif

  vec2 pixel = gl_FragCoord.xy;
#ifdef SPT_OPAQUE_DEPTH
  // The opaque scene ends the segment.
  float depth = texelFetch(opaqueDepth, ivec2(pixel), 0).r;
  vec4 opaqueEye = clipToEye * vec4(2.0 * pixel / viewportSize - 1.0, 2.0 * depth - 1.0, 1.0);
  float opaqueZ = opaqueEye.z / opaqueEye.w;
#ifdef SPT_PARALLEL_PROJECTION
  tOut = min(tOut, -opaqueZ - tBase);
#else
  tOut = min(tOut, opaqueZ / direction.z - tBase);
#endif
#endif
  if (!(tOut > tIn))
  {
    discard;
  }
  // One fragment per cell and pixel: the one on the face the ray leaves
  // through (its barycentric coordinate falls along the ray). The exit face
  // lies beyond the near plane whenever any of the segment does, so cells
  // around or behind the camera are never lost.
  if (!(weightRate[gl_PrimitiveID % 4] < 0.0))
  {
    discard;
  }

  float len = tOut - tIn;
#ifdef SPT_CELL_GRADIENT
  setCellShading(gradientModel, eyeToModel);
  if (!(sptExtinctionScale > 0.0))
  {
    discard; // no medium here: no particle, no optical depth
  }
#endif
#ifdef SPT_POINT_NORMALS
  setVertexGradients(
    cell, eyeToModel, weightAtOrigin + tIn * weightRate, weightAtOrigin + tOut * weightRate);
#endif
#ifdef SPT_MULTI_VOLUME
  uint randomCell = uint(cell + cellOffset);
#else
  uint randomCell = uint(cell);
#endif
#ifdef SPT_TRACK_PASS
  // The batch's repetitions: those whose particle lies behind the segment
  // add all of it (computed once), those in front nothing, and those inside
  // (the particle's own cell, and overlapping volumes' cells) the part up to
  // it: the sum over the batch of trackClip + TableSegmentTrack.
#ifdef SPT_CELL_SCALARS
  float sIn = s[0];
  float sOut = s[0];
#else
  float sIn = dot(weightAtOrigin + tIn * weightRate, vec4(s[0], s[1], s[2], s[3]));
  float sOut = dot(weightAtOrigin + tOut * weightRate, vec4(s[0], s[1], s[2], s[3]));
#endif
  vec4 depths[4];
  depths[0] = texelFetch(particleDepths0, ivec2(pixel), 0);
  depths[1] = texelFetch(particleDepths1, ivec2(pixel), 0);
  depths[2] = texelFetch(particleDepths2, ivec2(pixel), 0);
  depths[3] = texelFetch(particleDepths3, ivec2(pixel), 0);
  // The eye z of a window depth d at this pixel: (z0 + z1 (2d - 1)) / (w0 + w1 (2d - 1)).
  vec2 ndc = 2.0 * pixel / trackViewportSize - 1.0;
  float z0 = depthToEye[0].z * ndc.x + depthToEye[1].z * ndc.y + depthToEye[3].z;
  float w0 = depthToEye[0].w * ndc.x + depthToEye[1].w * ndc.y + depthToEye[3].w;
  vec4 whole = tableSegmentTrack(len, sIn, sOut);
  float behind = 0.0;
  vec4 partial = vec4(0.0);
  for (int k = 0; k < trackCount; ++k)
  {
    float d = depths[k / 4][k % 4];
    if (!(d < 1.0))
    {
      behind += 1.0; // no particle
      continue;
    }
    // t* back from the window depth, and how far a few of its ulps move it.
    float zc = 2.0 * d - 1.0;
    float z = (z0 + depthToEye[2].z * zc) / (w0 + depthToEye[2].w * zc);
    float zcNext = 2.0 * min(d + 1.0e-6, 1.0) - 1.0;
    float zNext = (z0 + depthToEye[2].z * zcNext) / (w0 + depthToEye[2].w * zcNext);
#ifdef SPT_PARALLEL_PROJECTION
    float tStar = -z - tBase;
    float tolerance = abs(zNext - z);
#else
    float tStar = z / direction.z - tBase;
    float tolerance = abs((zNext - z) / direction.z);
#endif
    if (tStar - tolerance >= tOut)
    {
      behind += 1.0;
      continue;
    }
    if (tStar + tolerance <= tIn)
    {
      continue;
    }
    // Within the depth's rounding of this segment: is it this cell's own
    // particle (the same number, fraction and depth as the particle pass)?
    // Then its track ends exactly there, however thin the medium's mean
    // free path is next to the depth's resolution (stiff media), and in
    // every depth mode at the particle's exact fraction. With exact depths,
    // only where the rounding is worth an optical depth of 1e-4 (else the
    // depth's t* is as good, and the check, a particle's whole sampling,
    // is skipped).
#if SPT_DEPTH_MODE == 0
    bool check = whole.a * tolerance > 1.0e-4 * len;
#else
    bool check = true;
#endif
    float w = -1.0;
    if (check)
    {
      w = ownParticleFraction(pixel, randomCell, uint(repetition + k), whole.a, len, sIn, sOut,
        tBase, tIn, rayStart, direction, d);
    }
    if (w >= 0.0)
    {
      partial += trackPiece(tableSegmentTrack(w * len, sIn, mix(sIn, sOut, w)), w);
    }
    else if (tStar >= tOut)
    {
      behind += 1.0;
    }
    else if (tStar > tIn)
    {
      float clipped = tStar - tIn;
      partial += trackPiece(
        tableSegmentTrack(clipped, sIn, sIn + (clipped / len) * (sOut - sIn)), clipped / len);
    }
  }
  vec4 track = partial + behind * trackPiece(whole, 1.0);
#ifdef SPT_CELL_GRADIENT
  track = shadedTrackSum(track);
#endif
  if (!(track.a > 0.0) && !(dot(track.rgb, vec3(1.0)) > 0.0))
  {
    discard;
  }
  gl_FragData[0] = track;
#else // the particle and coverage passes
#if defined(SPT_COVERAGE_PASS)
  // (No random number: the coverage pass is the same for every repetition.)
#elif defined(SPT_STRATIFIED)
  float u = stratifiedUniform(uint(pixel.x), uint(pixel.y), randomCell, uint(repetition), uint(seed));
#else
  float u = fragmentUniform(uint(pixel.x), uint(pixel.y), randomCell, uint(repetition), uint(seed));
#endif
#ifndef SPT_COVERAGE_PASS
  float tauStar = exponentialSample(u);
#ifdef SPT_GRADIENT_OPACITY
  tauStar /= sptExtinctionScale; // tau* < m tau_seg, and the inverse at tau* / m
#endif
#endif
#ifdef SPT_RANDOM_NUMBERS_OUT
  // Tests only (vtkOpenGLStochasticTetrahedraMapper::RandomNumberMode): the
  // number and the words it came from, read back by the test.
  gl_FragDepth = gl_FragCoord.z;
  gl_FragData[0] = vec4(u, float(randomCell), float(repetition), 1.0);
  return;
#endif

#ifdef SPT_CELL_SCALARS
  // One scalar per cell: ds = 0, so tau_seg and the particle take the
  // limits of segmentOpticalDepth and of the inversion (docs/model.md section 3).
  float sParticle = s[0];
  float tauSegment = len * tableExtinction(sParticle);
#ifdef SPT_COVERAGE_PASS
#ifdef SPT_CELL_GRADIENT
  gl_FragData[0] = shadedCoverage(tauSegment, tableColor(sParticle));
#else
  gl_FragData[0] = vec4(tauSegment * tableColor(sParticle), tauSegment);
#endif
  return;
#else
  if (!(tauStar < tauSegment))
  {
    discard;
  }
  float w = clamp(tauStar / tauSegment, 0.0, 1.0);
#endif
#else
  vec4 weightIn = weightAtOrigin + tIn * weightRate;
  vec4 weightOut = weightAtOrigin + tOut * weightRate;
  float sFront = dot(weightIn, vec4(s[0], s[1], s[2], s[3]));
  float sBack = dot(weightOut, vec4(s[0], s[1], s[2], s[3]));

  // tau_seg as TableSegmentOpticalDepth forms it; the front's entry gives
  // S(sFront) for the inversion.
  SegmentDepth segment = tableSegmentDepth(len, sFront, sBack);
  float ds = segment.ds;
  bool limit = segment.limit;
  float sMiddle = segment.sMiddle;
  float fa = segment.fa;
  vec4 ea = segment.ea;
  float tauSegment = segment.tau;
#ifdef SPT_COVERAGE_PASS
#ifdef SPT_CELL_GRADIENT
  gl_FragData[0] = shadedCoverage(tauSegment, tableColor(sMiddle));
#else
  gl_FragData[0] = vec4(tauSegment * tableColor(sMiddle), tauSegment);
#endif
  return;
#else
  if (!(tauStar < tauSegment))
  {
    discard;
  }

  // Where the nearest particle lies (docs/model.md section 4): its scalar gives
  // the colour in every depth mode.
  float w;
  if (limit)
  {
    w = tauStar / tauSegment;
  }
  else
  {
    float target = (ea.r + ea.b + fa * ea.a) + tauStar * ds / len; // tableCumulative(sFront)
    w = (tableInverseCumulative(target, ds > 0.0) - sFront) / ds;
  }
  w = clamp(w, 0.0, 1.0);
  float sParticle = mix(sFront, sBack, w);
#ifdef SPT_POINT_NORMALS
  setPointShading(w); // the normal at the particle
#endif
#endif
#endif

#ifndef SPT_COVERAGE_PASS
  // The depth it is written at: there (Exact), or at a fixed point of the
  // segment as the original SPT does (Front, Middle, Back).
#if SPT_DEPTH_MODE == 1
  w = 0.0;
#elif SPT_DEPTH_MODE == 2
  w = 0.5;
#elif SPT_DEPTH_MODE == 3
  w = 1.0;
#endif
  vec4 clip = eyeToClip * vec4(rayStart + (tBase + tIn + w * len) * direction, 1.0);
  gl_FragDepth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);
#ifdef SPT_SHADE
  gl_FragData[0] = vec4(shadeColor(tableColor(sParticle)), 1.0);
#else
  gl_FragData[0] = vec4(tableColor(sParticle), 1.0);
#endif
#endif
#endif
}
