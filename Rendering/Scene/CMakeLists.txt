# Scene files: the JSON contract of the command-line tools, parsed strictly
# (sptSceneDescription) and read into VTK objects (vtkStochasticScene).
vtk_module_add_module(SPT::RenderingScene
  CLASSES
    vtkStochasticScene
  SOURCES
    sptSceneCamera.cxx
    sptSceneData.cxx
    sptSceneDescription.cxx
  HEADERS
    sptSceneDescription.h
  PRIVATE_HEADERS
    sptSceneCamera.h
    sptSceneData.h)
# ${DATA} falls back to the data folder this build was configured with.
vtk_module_definitions(SPT::RenderingScene PRIVATE "SPT_DEFAULT_DATA_DIR=\"${SPT_DATA_DIR}\"")
