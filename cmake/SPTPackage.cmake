# The CMake package `StochasticTetra`: find_package(StochasticTetra) gives the
# targets SPT::RenderingStochastic, SPT::RenderingStochasticOpenGL2, ... with
# VTK found the same way this build found it.
include(CMakePackageConfigHelpers)
set(_spt_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/StochasticTetra")

configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/StochasticTetraConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/${_spt_cmake_destination}/StochasticTetraConfig.cmake"
  INSTALL_DESTINATION "${_spt_cmake_destination}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${_spt_cmake_destination}/StochasticTetraConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(
  FILES
    "${CMAKE_BINARY_DIR}/${_spt_cmake_destination}/StochasticTetraConfig.cmake"
    "${CMAKE_BINARY_DIR}/${_spt_cmake_destination}/StochasticTetraConfigVersion.cmake"
  DESTINATION "${_spt_cmake_destination}")
