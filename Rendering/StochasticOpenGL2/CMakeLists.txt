# How to draw it on OpenGL: the override of vtkStochasticTetrahedraMapper that
# VTK's object factory returns once this module is loaded.
vtk_object_factory_declare(
  BASE     vtkStochasticTetrahedraMapper
  OVERRIDE vtkOpenGLStochasticTetrahedraMapper)
vtk_object_factory_configure(
  SOURCE_FILE  factory_source
  HEADER_FILE  factory_header
  EXPORT_MACRO SPTRENDERINGSTOCHASTICOPENGL2_EXPORT)

# Shaders live in glsl/ and are embedded as C strings at build time.
set(shader_files
  glsl/sptClipPlanes.glsl
  glsl/sptEnsembleAccumulateFS.glsl
  glsl/sptEnsembleCompositeFS.glsl
  glsl/sptRandomNumbers.glsl
  glsl/sptRasterLimitFS.glsl
  glsl/sptShadingFS.glsl
  glsl/sptStochasticTetrahedraFS.glsl
  glsl/sptStochasticTetrahedraVS.glsl
  glsl/sptTranslucentSurfaceFS.glsl
  glsl/sptTranslucentSurfaceVS.glsl
  glsl/sptTrackDepthFS.glsl
  glsl/sptTransferFunctionTableFS.glsl)
set(shader_sources)
set(shader_headers)
foreach (shader_file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${shader_file}"
    EXPORT_SYMBOL "SPTRENDERINGSTOCHASTICOPENGL2_NO_EXPORT"
    EXPORT_HEADER "sptRenderingStochasticOpenGL2Module.h"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(SPT::RenderingStochasticOpenGL2
  CLASSES
    vtkOpenGLStochasticTetrahedraMapper
  SOURCES
    ${factory_source}
    ${shader_sources}
    vtkOpenGLStochasticTetrahedraMapperFrame.cxx
    sptCellBuffers.cxx
    sptDepthPeelingCall.cxx
    sptDistributedEnsemble.cxx
    sptEnsembleBuffers.cxx
    sptEnsembleCoverage.cxx
    sptEnsembleTrack.cxx
    sptEnsembleDownload.cxx
    sptEnsembleOpaqueDepth.cxx
    sptEnsemblePasses.cxx
    sptEnsembleReadBack.cxx
    sptEnsembleTextures.cxx
    sptFramePlan.cxx
    sptGPUVolume.cxx
    sptGPUVolumes.cxx
    sptShaderVariant.cxx
    sptSurfaceBuffers.cxx
    sptTranslucentSurfaces.cxx
  HEADERS
    sptDepthPeelingCall.h
    sptScopedPassState.h
  PRIVATE_HEADERS
    ${factory_header}
    ${shader_headers}
    sptCellBuffers.h
    sptDistributedEnsemble.h
    sptEnsembleBuffers.h
    sptEnsembleKey.h
    sptEnsemblePasses.h
    sptEnsembleTextures.h
    sptFramePlan.h
    sptGPUVolume.h
    sptGPUVolumes.h
    sptShaderVariant.h
    sptSurfaceBuffers.h
    sptTranslucentSurfaces.h
    vtkOpenGLStochasticTetrahedraMapperInternals.h)
