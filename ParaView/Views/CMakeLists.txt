# The ParaView side of the plugin: a volume representation whose mapper is
# vtkStochasticTetrahedraMapper, and the server-manager XML that offers it as
# the "Stochastic Volume" representation of unstructured grids.
vtk_module_add_module(SPT::RemotingStochasticViews
  CLASSES
    vtkExactVolumeRepresentation
    vtkStochasticVolumeRepresentation
    vtkTetrahedraVolumeRepresentation
  SOURCES
    sptViewTranslucentSurfaces.cxx
  PRIVATE_HEADERS
    sptViewTranslucentSurfaces.h)

paraview_add_server_manager_xmls(
  XMLS
    StochasticTetra.xml
    ExactTetra.xml)
