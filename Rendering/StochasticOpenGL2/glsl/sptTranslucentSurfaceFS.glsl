//VTK::System::Dec
//VTK::Output::Dec
// Translucent surfaces in the stochastic buffer, fragment stage.
// A fragment of opacity a is, in each repetition, an opaque particle with
// probability a at its own depth (u < a), in the same depth test as every
// volume's particles, so surfaces and volumes need no order between them.
// Its u comes from the triangle's own stream (sptRandom.h, surfaceStream:
// never a cell's numbers, and uncorrelated with them), plain or, with
// SPT_STRATIFIED, stratified over the repetitions.
// SPT_OPAQUE_DEPTH: the opaque scene hides what lies behind it, as it ends
// the cells' segments. SPT_COVERAGE_PASS: the analytic-coverage pass adds the
// crossing's optical depth -ln(1 - a) (sptOpticalModel.h,
// surfaceOpticalDepth) and that times its colour, as a segment adds
// (tau_seg c, tau_seg). SPT_TRACK_PASS: the track-length estimator's pass
// adds (a c, a) for each repetition of the batch whose nearest particle lies
// at or behind the surface (its own particle included: the same triangle at
// the same window depth; Module/sptTrackLength.h).
//SPT::Defines

#ifdef SPT_OPAQUE_DEPTH
uniform sampler2D opaqueDepth; // the scene's depth under this viewport
#endif
#ifdef SPT_TRACK_PASS
uniform sampler2D particleDepths0; // the batch's nearest particles' window depths,
uniform sampler2D particleDepths1; // repetition k in texture k / 4, channel k % 4
uniform sampler2D particleDepths2;
uniform sampler2D particleDepths3;
uniform int trackCount;
#endif
uniform int triangleOffset;    // this draw's first triangle over all surfaces
uniform int repetition;
uniform int seed;

in vec4 surfaceColor;

//SPT::Random

// ---- sptOpticalModel.h --------------------------------------------------
const float MaximumUnitOpacity = 1.0 - 1e-6;

float surfaceOpticalDepth(float opacity)
{
  return -log(1.0 - clamp(opacity, 0.0, MaximumUnitOpacity));
}

// ---- the fragment ---------------------------------------------------------
void main()
{
  vec2 pixel = gl_FragCoord.xy;
#ifdef SPT_OPAQUE_DEPTH
  if (!(gl_FragCoord.z < texelFetch(opaqueDepth, ivec2(pixel), 0).r))
  {
    discard;
  }
#endif
  float opacity = clamp(surfaceColor.a, 0.0, 1.0);
#if defined(SPT_COVERAGE_PASS)
  float tau = surfaceOpticalDepth(opacity);
  gl_FragData[0] = vec4(tau * surfaceColor.rgb, tau);
#elif defined(SPT_TRACK_PASS)
  vec4 depths[4];
  depths[0] = texelFetch(particleDepths0, ivec2(pixel), 0);
  depths[1] = texelFetch(particleDepths1, ivec2(pixel), 0);
  depths[2] = texelFetch(particleDepths2, ivec2(pixel), 0);
  depths[3] = texelFetch(particleDepths3, ivec2(pixel), 0);
  float inFront = 0.0;
  for (int k = 0; k < trackCount; ++k)
  {
    inFront += gl_FragCoord.z <= depths[k / 4][k % 4] ? 1.0 : 0.0;
  }
  if (!(inFront > 0.0))
  {
    discard;
  }
  gl_FragData[0] = inFront * vec4(opacity * surfaceColor.rgb, opacity);
#else
  uint triangle = uint(triangleOffset + gl_PrimitiveID);
#ifdef SPT_STRATIFIED
  float u = surfaceStratifiedUniform(uint(pixel.x), uint(pixel.y), triangle, uint(repetition), uint(seed));
#else
  float u = surfaceFragmentUniform(uint(pixel.x), uint(pixel.y), triangle, uint(repetition), uint(seed));
#endif
  if (!(u < opacity))
  {
    discard;
  }
  gl_FragData[0] = vec4(surfaceColor.rgb, 1.0);
#endif
}
