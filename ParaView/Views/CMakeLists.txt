# The ParaView side of the plugin: a volume representation whose mapper is
# vtkStochasticTetrahedraMapper, and the server-manager XML that offers it as
# the "Stochastic Volume" representation of unstructured grids.
vtk_module_add_module(SPT::RemotingStochasticViews
  CLASSES
    vtkExactVolumeRepresentation
    vtkStochasticVolumeRepresentation
    vtkTetrahedraVolumeRepresentation
  SOURCES
    sptRankBounds.cxx
    sptViewTranslucentSurfaces.cxx
  PRIVATE_HEADERS
    sptRankBounds.h
    sptViewTranslucentSurfaces.h)

paraview_add_server_manager_xmls(
  XMLS
    StochasticTetra.xml
    ExactTetra.xml)
