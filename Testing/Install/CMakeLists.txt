# Install the project into a scratch prefix, build Examples/ against it with
# find_package(StochasticTetra), run the example, and import the installed
# Python package.
add_test(NAME Install.ConsumeInstalledPackage
  COMMAND "${CMAKE_COMMAND}"
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DDATA_DIR=${SPT_DATA_DIR}
    -DPYTHON=${SPT_PYTHON_EXECUTABLE}
    -DPYTHON_DESTINATION=${SPT_PYTHON_DESTINATION}
    -DCONFIG=$<CONFIG>
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ConsumeInstalledPackage.cmake")
set_tests_properties(Install.ConsumeInstalledPackage PROPERTIES TIMEOUT 600)

# Tiers (fast, slow, statistical, gl): cmake/SPTTestTiers.cmake.
spt_label_tests()
