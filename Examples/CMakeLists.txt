# Example programs. This folder builds inside the project and, on its own,
# against an installed StochasticTetra (`cmake -S Examples`), which is how the
# install test proves that find_package(StochasticTetra) works.
if (CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.16)
  project(StochasticTetraExamples LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  find_package(StochasticTetra REQUIRED)
  # spt-bench's plot (VTK's charts), beyond what the package's modules need.
  find_package(VTK REQUIRED COMPONENTS ChartsCore ViewsContext2D RenderingContext2D
    RenderingContextOpenGL2 RenderingFreeType)
  set(_spt_examples_standalone ON)
endif ()

add_subdirectory(Cxx)
