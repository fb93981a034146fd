# Offscreen render windows for tests and command-line tools (docs/headless.md).
# Debian's VTK 9.1 has only a GLX window; vtkOSMesaRenderWindow puts
# an OSMesa core-profile context behind vtkGenericOpenGLRenderWindow.
# vtkHeadlessEGLRenderWindow puts an EGL context (a GPU without an X server)
# behind it the same way; libEGL is opened at run time, only its headers are
# needed here (Debian: libegl-dev).
vtk_module_find_package(PACKAGE OSMesa)
find_path(SPT_EGL_INCLUDE_DIR EGL/egl.h DOC "Where EGL/egl.h and EGL/eglext.h are")
if (NOT SPT_EGL_INCLUDE_DIR)
  message(FATAL_ERROR "EGL headers not found (Debian: libegl-dev; scripts/install-deps)")
endif ()

vtk_module_add_module(SPT::RenderingHeadless
  CLASSES
    vtkHeadlessEGLRenderWindow
    vtkHeadlessRenderWindow
    vtkOSMesaRenderWindow
    vtkOffscreenRenderWindowFactory
  SOURCES         sptEGLLibrary.cxx sptOSMesaEntryPoints.cxx
  PRIVATE_HEADERS sptEGLLibrary.h sptOSMesaEntryPoints.h)
vtk_module_include(SPT::RenderingHeadless PRIVATE "${SPT_EGL_INCLUDE_DIR}")

# OSMesa is linked PUBLIC on purpose: its gl* entry points must come before
# libOpenGL's (GLVND) in every executable's symbol search order, or VTK's direct
# GL calls land in GLVND, which knows no OSMesa context and drops them.
vtk_module_link(SPT::RenderingHeadless PUBLIC OSMesa::OSMesa PRIVATE ${CMAKE_DL_LIBS})
