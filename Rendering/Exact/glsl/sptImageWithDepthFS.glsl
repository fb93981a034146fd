//VTK::System::Dec
//VTK::Output::Dec
// The exact mapper's image over what the renderer already drew, premultiplied
// (alpha is the coverage): blended with ONE, ONE_MINUS_SRC_ALPHA. Each pixel
// is written at the depth where its ray first meets the medium, so the depth
// test lets opaque geometry in front hide it. A coarse image (interactive
// frames) is stretched over the viewport: texCoordScale maps the viewport's
// [0, 1] to the part of the texture its blocks cover.
uniform sampler2D image;
uniform sampler2D imageDepth;
uniform vec2 texCoordScale;
in vec2 texCoord;

void main()
{
  vec2 at = texCoord * texCoordScale;
  vec4 colour = texture(image, at); // nearest filtering
  if (colour == vec4(0.0))
  {
    discard; // no medium on this ray
  }
  gl_FragDepth = texture(imageDepth, at).r;
  gl_FragData[0] = colour;
}
