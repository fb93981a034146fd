# The ground truth: the exact emission-absorption integral on the CPU, with no
# code shared with the GPU path except the model's functions in Module/.
vtk_module_add_module(SPT::RenderingReference
  CLASSES
    vtkStochasticReferenceRenderer
  SOURCES
    sptBoundingVolumeHierarchy.cxx
    sptExactScene.cxx
    sptRayIntegral.cxx
  HEADERS
    sptBoundingVolumeHierarchy.h
    sptExactScene.h
    sptRayIntegral.h
  TEMPLATES
    sptRayIntegral.txx)
