//VTK::System::Dec
// Translucent surfaces in the stochastic buffer, vertex stage:
// triangles with one RGBA per vertex (the actor's colours and opacity).

in vec3 vertexMC;
in vec4 colorMC;

uniform mat4 modelToEye; // model (shifted to the surface's centre) -> eye
uniform mat4 eyeToClip;  // the camera's projection, as the cells use it

out vec4 surfaceColor;

void main()
{
  surfaceColor = colorMC;
  gl_Position = eyeToClip * (modelToEye * vec4(vertexMC, 1.0));
}
