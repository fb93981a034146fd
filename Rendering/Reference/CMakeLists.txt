# The ground truth: the exact emission-absorption integral on the CPU, with no
# code shared with the GPU path except the model's functions in Module/.
vtk_module_add_module(SPT::RenderingReference
  CLASSES
    vtkStochasticReferenceRenderer
  SOURCES
    sptBoundingVolumeHierarchy.cxx
    sptDisjointRayIntegral.cxx
    sptExactScene.cxx
    sptLinearTransferTable.cxx
    sptPieceCoverageSeries.cxx
    sptRayIntegral.cxx
    sptSurfaceCrossings.cxx
    sptTetrahedralWalk.cxx
    sptTetrahedronCells.cxx
  HEADERS
    sptBoundingVolumeHierarchy.h
    sptDisjointRayIntegral.h
    sptExactScene.h
    sptLinearTransferTable.h
    sptPieceCoverageSeries.h
    sptRayIntegral.h
    sptSurfaceCrossings.h
    sptTetrahedralWalk.h
    sptTetrahedronCells.h
  TEMPLATES
    sptDisjointRayIntegral.txx
    sptRayIntegral.txx)
