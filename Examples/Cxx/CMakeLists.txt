# The command-line tools and the first example.
#   spt-volume   render one array of a grid offscreen to a PNG (scripts/demo)
#   spt-render   render a scene file with the reference, the mapper or VTK's mapper
#   spt-compare  error of one float image against another
#   spt-bench    error against frame time, per method (a table and a CSV)

# What the tools share: scene rendering with each method, and image files.
add_library(sptSceneTools STATIC
  sptImageFiles.cxx
  sptSceneRendering.cxx)
target_include_directories(sptSceneTools PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# SPT::RenderingHeadless goes first: it brings libOSMesa, whose GL entry points
# must precede VTK's libOpenGL in the executables (vtkOSMesaRenderWindow.h).
target_link_libraries(sptSceneTools
  PUBLIC
    SPT::RenderingHeadless
    SPT::RenderingStochasticOpenGL2
    SPT::RenderingExact
    SPT::RenderingReference
    SPT::RenderingScene
    SPT::StochasticModel
    VTK::CommonCore
    VTK::CommonSystem
    VTK::IOImage
    VTK::IOXML
    VTK::RenderingCore
    VTK::RenderingOpenGL2
    VTK::RenderingVolume
    VTK::RenderingVolumeOpenGL2)

# spt-bench's mesh refinement (--subdivide): pure, no GL; its unit test in
# Testing/Unit links it too.
add_library(sptBenchMesh STATIC sptTetrahedraSubdivision.cxx)
target_include_directories(sptBenchMesh PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sptBenchMesh
  PUBLIC VTK::CommonCore VTK::CommonDataModel
  PRIVATE VTK::FiltersGeneral)
# spt-bench's table, CSV, cost exponent and curve comparisons: pure, no GL;
# unit-tested in Testing/Unit too.
add_library(sptBenchReport STATIC sptBenchReport.cxx)
target_include_directories(sptBenchReport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sptBenchReport PUBLIC VTK::CommonCore)

# spt-bench's plot (VTK's charts, offscreen).
add_library(sptBenchPlot STATIC sptBenchPlot.cxx)
target_link_libraries(sptBenchPlot
  PUBLIC
    VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContext2D VTK::RenderingContextOpenGL2
    VTK::RenderingFreeType VTK::IOImage)

set(_spt_tools spt-volume spt-render spt-compare spt-bench)
add_executable(spt-volume RenderUnstructuredVolume.cxx)
add_executable(spt-render SceneRender.cxx)
add_executable(spt-compare ImageCompare.cxx)
add_executable(spt-bench
  Bench.cxx
  sptBenchExact.cxx
  sptBenchMethods.cxx
  sptBenchOptions.cxx
  sptBenchReference.cxx
  sptBenchResample.cxx)
foreach (tool IN LISTS _spt_tools)
  target_link_libraries(${tool} PRIVATE sptSceneTools)
endforeach ()
# After sptSceneTools, whose headless module must load libOSMesa before the
# libOpenGL the charts bring (check: ldd bin/spt-bench); so sptBenchPlot does
# not depend on the headless module itself: spt-bench hands it the window.
# vtk-resample's vtkResampleToImage (VTK::FiltersCore) and
# vtkGPUVolumeRayCastMapper come through sptSceneTools' VTK::RenderingVolume
# and VTK::RenderingVolumeOpenGL2, already after the headless module.
target_link_libraries(spt-bench PRIVATE sptBenchMesh sptBenchReport VTK::FiltersCore sptBenchPlot)

# The factories register where the headers are included: the tools and the
# library that creates the mappers.
vtk_module_autoinit(
  TARGETS sptSceneTools ${_spt_tools}
  MODULES SPT::RenderingStochasticOpenGL2 VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
# The plot's 2-D context and fonts.
vtk_module_autoinit(TARGETS sptBenchPlot
  MODULES VTK::RenderingContextOpenGL2 VTK::RenderingFreeType)
if (NOT _spt_examples_standalone)
  install(TARGETS ${_spt_tools} RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif ()
