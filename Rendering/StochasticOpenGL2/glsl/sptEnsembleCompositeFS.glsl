//VTK::System::Dec
//VTK::Output::Dec
// The ensemble's image, premultiplied (alpha is the coverage), over what the
// renderer already drew: blended with ONE, ONE_MINUS_SRC_ALPHA.
// Plain and Stratified: the mean of the repetitions' particles.
// SPT_ANALYTIC_COVERAGE (Coverage, StratifiedCoverage): the ratio estimator of
// Module/sptEstimator.h, line for line: the particles' colour over their
// count, times the analytic coverage 1 - exp(-tau) of the coverage pass.
//SPT::Defines
uniform sampler2D ensembleSum;
#ifdef SPT_ANALYTIC_COVERAGE
uniform sampler2D coverageSum;
#else
uniform float inverseCount;
#endif
in vec2 texCoord;

#ifdef SPT_ANALYTIC_COVERAGE
float coverageOpacity(float tau)
{
  if (!(tau > 0.0))
  {
    return 0.0;
  }
  return tau < 1e-3 ? tau * (1.0 - 0.5 * tau * (1.0 - tau / 3.0)) : 1.0 - exp(-tau);
}
#endif

void main()
{
#ifdef SPT_ANALYTIC_COVERAGE
  vec4 particles = texture(ensembleSum, texCoord); // nearest filtering
  vec4 coverage = texture(coverageSum, texCoord);
  float tau = coverage.a;
  float alpha = coverageOpacity(tau);
  if (!(alpha > 0.0))
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  bool hasParticles = particles.a > 0.0;
  float scale = alpha / (hasParticles ? particles.a : tau);
  vec3 colourSum = hasParticles ? particles.rgb : coverage.rgb;
  gl_FragData[0] = vec4(colourSum * scale, alpha);
#else
  gl_FragData[0] = inverseCount * texture(ensembleSum, texCoord); // nearest filtering
#endif
}
