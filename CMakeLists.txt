cmake_minimum_required(VERSION 3.16)
# C is required: Debian's VTK 9.1 exports an MPI target that enables C.
project(StochasticTetra VERSION 0.1.0 LANGUAGES C CXX)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# Wrapping and the ParaView plugin load our modules as shared libraries.
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(SPT_WRAP_PYTHON "Wrap the modules for Python (needs VTK's Python)" ON)
# Debian's VTK Python modules import only in the system interpreter.
set(SPT_PYTHON_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH "Python that can import vtkmodules")
include(CTest)

# The one place datasets are looked up; tests and benchmarks take their paths
# from here, so a user can point it at another copy of the data.
set(SPT_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data"
  CACHE PATH "Folder holding the datasets (spx.vtu, bluntfin.vtu, ...)")
get_filename_component(SPT_DATA_DIR "${SPT_DATA_DIR}" ABSOLUTE)

set(_spt_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem
  CommonTransforms FiltersCore FiltersGeneral FiltersGeometry IOImage IOXML IOLegacy
  ImagingCore jsoncpp ParallelCore
  RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2
  TestingCore TestingRendering InteractionStyle
  ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2 RenderingFreeType)
if (SPT_WRAP_PYTHON)
  list(APPEND _spt_vtk_components Python WrappingPythonCore)
endif ()
find_package(VTK 9.1 REQUIRED COMPONENTS ${_spt_vtk_components})
# VTK ships FindOSMesa.cmake; the headless module finds OSMesa with it.
list(APPEND CMAKE_MODULE_PATH "${VTK_DIR}")

# Installed binaries find our libraries next to them, and VTK's where it is.
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)
list(APPEND CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

vtk_module_find_modules(_spt_module_files "${CMAKE_CURRENT_SOURCE_DIR}")
vtk_module_scan(
  MODULE_FILES     ${_spt_module_files}
  REQUEST_MODULES  SPT::StochasticModel SPT::RenderingStochastic
                   SPT::RenderingStochasticOpenGL2 SPT::RenderingHeadless
                   SPT::RenderingReference SPT::RenderingScene
                   SPT::RenderingExact
  PROVIDES_MODULES _spt_modules
  ENABLE_TESTS     "${BUILD_TESTING}")  # TEST_DEPENDS; the tests live in Testing/

# Module headers of implementable modules expand VTK_MODULE_AUTOINIT; VTK's own
# build names the header that defines it this way, external modules must too.
set_property(GLOBAL PROPERTY _vtk_module_autoinit_include "\"vtkAutoInit.h\"")

vtk_module_build(
  MODULES             ${_spt_modules}
  PACKAGE             StochasticTetra
  INSTALL_EXPORT      StochasticTetra
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/StochasticTetra"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/StochasticTetra"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "1"
  TEST_DIRECTORY_NAME "NONE")

# Consumers re-find what our modules found (OSMesa) through this file.
vtk_module_export_find_packages(
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/StochasticTetra"
  FILE_NAME         "StochasticTetra-vtk-module-find-packages.cmake"
  MODULES           ${_spt_modules})

if (SPT_WRAP_PYTHON)
  include(cmake/SPTPython.cmake)
endif ()

include(cmake/SPTPackage.cmake)

add_subdirectory(Examples)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
