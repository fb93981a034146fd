# All tests of the project (docs/testing.md). VTK puts tests under each
# module's folder; here they live in one top-level Testing/ folder, so this file
# sets up what vtk_module_build would have set for a module's Testing/ folder.
find_package(GTest REQUIRED)
include(GoogleTest)
include(ExternalData)
include("${CMAKE_SOURCE_DIR}/cmake/SPTTestTiers.cmake")

# Baselines are real PNGs in Testing/Data/Baseline; ExternalData resolves the
# DATA{} references vtk_add_test_cxx makes to them in place.
# No content-addressed downloads: ExternalData only insists on a store.
set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")
set(_vtk_build_TEST_DATA_TARGET SPTTestData)
set(_vtk_build_TEST_OUTPUT_DATA_DIRECTORY "${SPT_DATA_DIR}")          # -D: datasets
set(_vtk_build_TEST_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary") # -T: outputs
file(MAKE_DIRECTORY "${_vtk_build_TEST_OUTPUT_DIRECTORY}")

find_program(SPT_XVFB_RUN xvfb-run DOC "xvfb-run, for the GLX variants of the render tests")

add_subdirectory(Unit)
add_subdirectory(Reference)
add_subdirectory(Cxx)
add_subdirectory(Exact)
if (SPT_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
add_subdirectory(Tools)
add_subdirectory(Install)

ExternalData_add_target(SPTTestData)
