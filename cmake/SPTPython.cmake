# Python wrapping for Debian's python3-vtk9: the package `vtkspt` holds one
# extension module per wrapped VTK module and an __init__.py that imports them
# all, so `vtkspt.vtkStochasticTetrahedraMapper()` returns the OpenGL override.
vtk_module_python_default_destination(SPT_PYTHON_DESTINATION)
# The extension modules sit in <python destination>/vtkspt and load our
# libraries from the library folder.
file(RELATIVE_PATH _spt_python_to_lib "/prefix/${SPT_PYTHON_DESTINATION}/vtkspt"
  "/prefix/${CMAKE_INSTALL_LIBDIR}")
list(APPEND CMAKE_INSTALL_RPATH "$ORIGIN/${_spt_python_to_lib}")

vtk_module_wrap_python(
  MODULES             ${_spt_modules}
  TARGET              SPT::sptPython
  WRAPPED_MODULES     _spt_wrapped_modules
  INSTALL_EXPORT      StochasticTetraPython
  PYTHON_PACKAGE      "vtkspt"
  MODULE_DESTINATION  "${SPT_PYTHON_DESTINATION}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/StochasticTetra"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  BUILD_STATIC        OFF
  INSTALL_HEADERS     OFF)

set(_spt_python_module_names)
foreach (_spt_module IN LISTS _spt_wrapped_modules)
  _vtk_module_get_module_property("${_spt_module}"
    PROPERTY "library_name"
    VARIABLE _spt_library_name)
  list(APPEND _spt_python_module_names "${_spt_library_name}")
endforeach ()
list(JOIN _spt_python_module_names "\", \"" SPT_PYTHON_MODULES)
set(SPT_PYTHON_MODULES "\"${SPT_PYTHON_MODULES}\"")

# __init__.py loads the headless library into the global symbol scope before
# VTK's OpenGL library (docs/headless.md): by its file name (the
# soname), relative to the package, as the extension modules' RPATH finds it.
set(SPT_PYTHON_TO_LIB "${_spt_python_to_lib}")
_vtk_module_get_module_property(SPT::RenderingHeadless
  PROPERTY "library_name"
  VARIABLE _spt_headless_library_name)
set(SPT_HEADLESS_LIBRARY
  "${CMAKE_SHARED_LIBRARY_PREFIX}${_spt_headless_library_name}${CMAKE_SHARED_LIBRARY_SUFFIX}.1")
# Where VTK was built with OSMesa or EGL, its own window is headless and the
# bridge stays unused (vtkOffscreenRenderWindowFactory makes the same choice).
set(SPT_VTK_HAS_HEADLESS_WINDOW False)
get_target_property(_spt_vtk_gl_includes VTK::RenderingOpenGL2 INTERFACE_INCLUDE_DIRECTORIES)
foreach (_spt_dir IN LISTS _spt_vtk_gl_includes)
  if (EXISTS "${_spt_dir}/vtkRenderingOpenGLConfigure.h")
    file(STRINGS "${_spt_dir}/vtkRenderingOpenGLConfigure.h" _spt_headless_defines
      REGEX "^#define VTK_OPENGL_HAS_(OSMESA|EGL)")
    if (_spt_headless_defines)
      set(SPT_VTK_HAS_HEADLESS_WINDOW True)
    endif ()
  endif ()
endforeach ()

configure_file(
  "${CMAKE_CURRENT_LIST_DIR}/vtkspt__init__.py.in"
  "${CMAKE_BINARY_DIR}/${SPT_PYTHON_DESTINATION}/vtkspt/__init__.py"
  @ONLY)
install(
  FILES       "${CMAKE_BINARY_DIR}/${SPT_PYTHON_DESTINATION}/vtkspt/__init__.py"
  DESTINATION "${SPT_PYTHON_DESTINATION}/vtkspt")

install(
  EXPORT      StochasticTetraPython
  NAMESPACE   SPT::
  FILE        StochasticTetraPython-targets.cmake
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/StochasticTetra")
