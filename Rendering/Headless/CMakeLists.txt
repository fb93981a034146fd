# Offscreen render windows for tests and command-line tools (docs/headless.md).
# Debian's VTK 9.1 has only a GLX window; vtkOSMesaRenderWindow puts
# an OSMesa core-profile context behind vtkGenericOpenGLRenderWindow.
vtk_module_find_package(PACKAGE OSMesa)

vtk_module_add_module(SPT::RenderingHeadless
  CLASSES
    vtkOSMesaRenderWindow
    vtkOffscreenRenderWindowFactory
  SOURCES         sptOSMesaEntryPoints.cxx
  PRIVATE_HEADERS sptOSMesaEntryPoints.h)

# OSMesa is linked PUBLIC on purpose: its gl* entry points must come before
# libOpenGL's (GLVND) in every executable's symbol search order, or VTK's direct
# GL calls land in GLVND, which knows no OSMesa context and drops them.
vtk_module_link(SPT::RenderingHeadless PUBLIC OSMesa::OSMesa PRIVATE ${CMAKE_DL_LIBS})
