# The renderer-independent API: what to draw. The OpenGL implementation in
# ../StochasticOpenGL2 overrides vtkStochasticTetrahedraMapper::New().
vtk_module_add_module(SPT::RenderingStochastic
  CLASSES
    vtkStochasticMultiVolume
    vtkStochasticTetrahedraMapper
    vtkTetrahedraVolumeMapper
  SOURCES
    sptRendererQueries.cxx
  HEADERS
    sptDrawnInput.h
    sptRendererQueries.h)
