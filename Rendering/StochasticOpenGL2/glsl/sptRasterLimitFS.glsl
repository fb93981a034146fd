//VTK::System::Dec
//VTK::Output::Dec
// Benchmark aid (vtkOpenGLStochasticTetrahedraMapper::RasterLimitMode): the
// same exit faces, depth test and repetitions as sptStochasticTetrahedraFS.glsl,
// with no work per fragment, so a frame costs what rasterization alone costs.
// It still writes gl_FragDepth, as the real shader does, so that early depth
// testing is off in both and the comparison is fair. The image is meaningless.

in vec3 eyePosition;

void main()
{
  gl_FragDepth = gl_FragCoord.z;
  gl_FragData[0] = vec4(1.0, 0.0, 1.0, 1.0);
}
