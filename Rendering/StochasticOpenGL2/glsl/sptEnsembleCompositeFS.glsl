//VTK::System::Dec
//VTK::Output::Dec
// The mean of the repetitions, premultiplied (alpha is the coverage), over
// what the renderer already drew: blended with ONE, ONE_MINUS_SRC_ALPHA.
uniform sampler2D ensembleSum;
uniform float inverseCount;
in vec2 texCoord;

void main()
{
  gl_FragData[0] = inverseCount * texture(ensembleSum, texCoord); // nearest filtering
}
