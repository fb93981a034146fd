//VTK::System::Dec
//VTK::Output::Dec
// Adds one repetition's particles (opaque colour, alpha 1 where a particle
// won the depth test, 0 elsewhere) to the float ensemble sum.
uniform sampler2D particles;
in vec2 texCoord;

void main()
{
  gl_FragData[0] = texture(particles, texCoord); // nearest: one texel per pixel
}
