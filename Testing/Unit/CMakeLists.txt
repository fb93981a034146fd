# Unit tests of the model's math (no GL), with GoogleTest.
add_executable(sptUnitTests
  TestOpticalModel.cxx)
target_link_libraries(sptUnitTests PRIVATE SPT::StochasticModel GTest::gtest_main)
gtest_discover_tests(sptUnitTests TEST_PREFIX "Unit." DISCOVERY_TIMEOUT 30)
