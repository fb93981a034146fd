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
