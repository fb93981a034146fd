# Unit tests of the non-GL code (model math, transfer functions, the exact ray
# integral, the scene parser, the OpenGL mapper's frame plan), with GoogleTest.
# The frame plan is pure code of the OpenGL module: its sources are compiled
# in, so that the tests need no GL library.
set(_spt_gl_dir "${CMAKE_SOURCE_DIR}/Rendering/StochasticOpenGL2")
add_executable(sptUnitTests
  TestClipping.cxx
  TestDisjointRayIntegral.cxx
  TestDepthComposite.cxx
  TestEstimator.cxx
  TestFramePlan.cxx
  TestOpticalModel.cxx
  TestLinearTransferTable.cxx
  TestMixedRayIntegral.cxx
  TestPieceCoverageSeries.cxx
  TestPiecewiseLinearSampling.cxx
  TestRayIntegral.cxx
  TestSceneDescription.cxx
  TestSceneParserFuzz.cxx
  TestSceneShading.cxx
  TestScreenBounds.cxx
  TestShading.cxx
  TestSurfaceModel.cxx
  TestSurfaceTriangles.cxx
  TestTetrahedralMesh.cxx
  TestTetrahedralWalk.cxx
  TestTetrahedronCells.cxx
  TestTrackLength.cxx
  TestTransferFunction.cxx
  TestTransferFunctionNodes.cxx
  "${_spt_gl_dir}/sptFramePlan.cxx"
  "${_spt_gl_dir}/sptShaderVariant.cxx")
target_include_directories(sptUnitTests PRIVATE "${_spt_gl_dir}")
target_link_libraries(sptUnitTests
  PRIVATE
    SPT::StochasticModel
    SPT::RenderingStochastic
    SPT::RenderingReference
    SPT::RenderingScene
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::RenderingCore
    GTest::gtest_main)
# The fuzz test mutates the example scenes in the source tree.
target_compile_definitions(sptUnitTests PRIVATE "SPT_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
# Label "nongl": also run under AddressSanitizer/UBSan by scripts/sanitize.
gtest_discover_tests(sptUnitTests TEST_PREFIX "Unit." DISCOVERY_TIMEOUT 30
  PROPERTIES LABELS nongl)
spt_label_discovered_tests(sptUnitTests nongl fast)

# spt-bench's pure parts (Examples/Cxx): the mesh refinement and the report's
# fits. Their own executable, without the "nongl" label: scripts/sanitize
# builds a fixed list of targets, and these live with the examples.
if (TARGET sptBenchMesh AND TARGET sptBenchReport)
  add_executable(sptBenchTests TestTetrahedraSubdivision.cxx TestBenchReport.cxx)
  target_link_libraries(sptBenchTests PRIVATE sptBenchMesh sptBenchReport GTest::gtest_main)
  gtest_discover_tests(sptBenchTests TEST_PREFIX "Unit." DISCOVERY_TIMEOUT 30
    PROPERTIES LABELS fast)
endif ()
