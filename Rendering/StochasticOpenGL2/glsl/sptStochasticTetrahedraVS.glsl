//VTK::System::Dec
// Stochastic projected tetrahedra, vertex stage: the back faces of every
// tetrahedron are drawn; each fragment then finds its own ray's segment
// through the cell (sptStochasticTetrahedraFS.glsl).

in vec3 vertexMC;

uniform mat4 modelToEye; // model (shifted to the data's centre) -> eye
uniform mat4 eyeToClip;  // the camera's projection

out vec3 eyePosition; // a point of the fragment's ray, in eye coordinates

void main()
{
  vec4 eye = modelToEye * vec4(vertexMC, 1.0);
  eyePosition = eye.xyz / eye.w;
  gl_Position = eyeToClip * eye;
}
