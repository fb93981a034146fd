# The exact integrator (../Reference, sptExactScene) as a volume mapper for
# machines without a GPU: rays on the CPU, the image drawn with its depth by a
# small GL piece (sptImageWithDepth) whose shader lives in glsl/.
set(shader_files
  glsl/sptImageWithDepthFS.glsl)
set(shader_sources)
set(shader_headers)
foreach (shader_file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${shader_file}"
    EXPORT_SYMBOL "SPTRENDERINGEXACT_NO_EXPORT"
    EXPORT_HEADER "sptRenderingExactModule.h"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(SPT::RenderingExact
  CLASSES
    vtkExactTetrahedraMapper
  SOURCES
    ${shader_sources}
    sptExactSurfaces.cxx
    sptImageWithDepth.cxx
  PRIVATE_HEADERS
    ${shader_headers}
    sptExactSurfaces.h
    sptImageWithDepth.h)
