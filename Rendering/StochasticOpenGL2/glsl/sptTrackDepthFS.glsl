//VTK::System::Dec
//VTK::Output::Dec
// The track-length estimator's batch: copies one repetition's nearest-particle
// window depth (1 where none) into the channel of the batch's depth texture
// that the colour mask leaves writable (repetition k: texture k / 4, channel
// k % 4), so one track pass reads up to 16 repetitions' depths.
uniform sampler2D particleDepth;
in vec2 texCoord;

void main()
{
  gl_FragData[0] = vec4(texture(particleDepth, texCoord).r); // nearest: one texel per pixel
}
