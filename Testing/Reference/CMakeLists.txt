# The reference renderer as a whole (cameras, cells, transforms, surfaces)
# against closed forms and against itself under exact equivalences. No GL.
add_executable(sptReferenceTests TestReferenceRenderer.cxx TestReferenceShading.cxx
  TestReferenceClipping.cxx TestReferencePointNormals.cxx)
target_link_libraries(sptReferenceTests
  PRIVATE
    SPT::RenderingReference
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonTransforms
    VTK::FiltersExtraction
    VTK::FiltersGeneral
    VTK::FiltersSources
    VTK::IOXML
    VTK::RenderingCore
    GTest::gtest)
target_compile_definitions(sptReferenceTests PRIVATE "SPT_TEST_DATA_DIR=\"${SPT_DATA_DIR}\"")
gtest_discover_tests(sptReferenceTests TEST_PREFIX "Reference." DISCOVERY_TIMEOUT 30
  PROPERTIES LABELS nongl)
spt_label_discovered_tests(sptReferenceTests nongl fast)

# Translucent surfaces against closed forms.
add_executable(sptReferenceSurfaceTests TestReferenceSurfaces.cxx)
target_link_libraries(sptReferenceSurfaceTests
  PRIVATE
    SPT::RenderingReference
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersSources
    VTK::RenderingCore
    GTest::gtest_main)
gtest_discover_tests(sptReferenceSurfaceTests TEST_PREFIX "Reference." DISCOVERY_TIMEOUT 30
  PROPERTIES LABELS nongl)
spt_label_discovered_tests(sptReferenceSurfaceTests nongl fast)
