# The project's modules, from the same sources as the main build (which builds
# them against Debian's VTK 9.1), plus the ParaView representation in ../Views.
# The headless and scene modules are tools of the main build and are not
# needed here; the reference module is, for the exact CPU mapper.
set(_spt_root "${CMAKE_CURRENT_SOURCE_DIR}/../..")
set(_spt_module_files
  "${_spt_root}/Module/vtk.module"
  "${_spt_root}/Rendering/Stochastic/vtk.module"
  "${_spt_root}/Rendering/StochasticOpenGL2/vtk.module"
  "${_spt_root}/Rendering/Reference/vtk.module"
  "${_spt_root}/Rendering/Exact/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/../Views/vtk.module")
set(_spt_plugin_modules
  SPT::StochasticModel
  SPT::RenderingStochastic
  SPT::RenderingStochasticOpenGL2
  SPT::RenderingReference
  SPT::RenderingExact
  SPT::RemotingStochasticViews)

vtk_module_scan(
  MODULE_FILES            ${_spt_module_files}
  REQUEST_MODULES         ${_spt_plugin_modules}
  PROVIDES_MODULES        _spt_modules
  ENABLE_TESTS            OFF
  HIDE_MODULES_FROM_CACHE ON)

# Static libraries inside the plugin: one self-contained file to load, and no
# clash with the main build's shared libraries of the same names (VTK 9.1).
set(BUILD_SHARED_LIBS OFF)
vtk_module_build(
  MODULES         ${_spt_modules}
  PACKAGE         StochasticTetraParaView
  INSTALL_HEADERS OFF)
set(BUILD_SHARED_LIBS ON)

paraview_add_plugin(StochasticTetra
  VERSION           "${PROJECT_VERSION}"
  MODULES           ${_spt_modules}
  XML_DOCUMENTATION OFF)
