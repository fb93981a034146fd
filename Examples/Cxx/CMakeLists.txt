# spt-volume: render an unstructured grid offscreen to a PNG.
add_executable(spt-volume RenderUnstructuredVolume.cxx)
# SPT::RenderingHeadless goes first: it brings libOSMesa, whose GL entry points
# must precede VTK's libOpenGL in the executable (vtkOSMesaRenderWindow.h).
target_link_libraries(spt-volume
  PRIVATE
    SPT::RenderingHeadless
    SPT::RenderingStochasticOpenGL2
    VTK::CommonCore
    VTK::CommonSystem
    VTK::IOImage
    VTK::IOXML
    VTK::RenderingCore
    VTK::RenderingOpenGL2
    VTK::RenderingVolume
    VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(
  TARGETS spt-volume
  MODULES SPT::RenderingStochasticOpenGL2 VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
if (NOT _spt_examples_standalone)
  install(TARGETS spt-volume RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif ()
