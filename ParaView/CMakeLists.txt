cmake_minimum_required(VERSION 3.16)
# A second build of the project's modules, against the VTK 9.2 that ParaView
# 5.11 bundles, packaged as a ParaView plugin. C is required: ParaView's
# exported MPI target enables C.
project(StochasticTetraParaView VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
include(GNUInstallDirs)

include(cmake/SPTParaViewWithoutPvpython.cmake)
# Only what the plugin uses: asking for all of ParaView would need Qt's
# development files too.
find_package(ParaView 5.11 REQUIRED
  COMPONENTS RemotingCore RemotingServerManager RemotingViews)
# ParaView's own VTK (9.2): the modules the project's modules depend on.
find_package(VTK REQUIRED
  COMPONENTS CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem
             FiltersCore FiltersGeneral ParallelCore RenderingCore RenderingOpenGL2 RenderingVolume)
spt_redirect_missing_paraview_hierarchies()
if (NOT PARAVIEW_USE_PYTHON)
  message(WARNING "ParaView was built without Python: the tests need pvbatch with Python.")
endif ()

# The plugin is a loadable module; the project's modules are linked into it
# statically (Plugin/CMakeLists.txt), so they need position-independent code.
set(BUILD_SHARED_LIBS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Module headers of implementable modules expand VTK_MODULE_AUTOINIT; VTK's own
# build names the header that defines it this way, external modules must too.
set_property(GLOBAL PROPERTY _vtk_module_autoinit_include "\"vtkAutoInit.h\"")

# Datasets for the tests, as in the main build (default: ../shared/data next
# to the checkout).
set(SPT_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../shared/data"
  CACHE PATH "Folder holding the datasets (bluntfin.vtu, ...)")
get_filename_component(SPT_DATA_DIR "${SPT_DATA_DIR}" ABSOLUTE)

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  spt_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)

paraview_plugin_build(
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS              ${spt_plugins}
  INSTALL_HEADERS      OFF)

include(CTest)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
