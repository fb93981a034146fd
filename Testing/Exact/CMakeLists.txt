# vtkExactTetrahedraMapper's tests (docs/testing.md, docs/exact-mapper.md), in their
# own VTK test driver linking SPT::RenderingExact and its TEST_DEPENDS.
set(_vtk_build_test SPT::RenderingExact)

set(spt_exact_image_tests
  TestExactBluntfin,TestExactMapperScene.cxx
  TestExactTwoVolumes,TestExactMapperScene.cxx
  TestExactOpaqueSurface,TestExactMapperScene.cxx
  TestExactBluntfinShaded,TestExactMapperScene.cxx
  TestExactBluntfinShadedPoint,TestExactMapperScene.cxx
  TestExactBluntfinGradientOpacity,TestExactMapperScene.cxx)
set(_scenes "${CMAKE_SOURCE_DIR}/Examples/Scenes")
set(TestExactBluntfin_ARGS "${_scenes}/bluntfin.json" 96)
set(TestExactTwoVolumes_ARGS "${_scenes}/bluntfin-post.json" 96)
set(TestExactOpaqueSurface_ARGS "${_scenes}/bluntfin-surface.json" 96)
set(TestExactBluntfinShaded_ARGS "${_scenes}/bluntfin-shaded.json" 96)
set(TestExactBluntfinShadedPoint_ARGS "${_scenes}/bluntfin-shaded-point.json" 96)
set(TestExactBluntfinGradientOpacity_ARGS "${_scenes}/bluntfin-gradient-opacity.json" 96)
set(TestExactMapperBehaviour_ARGS "${_scenes}/bluntfin.json")
set(TestExactTranslucentSurfaces_ARGS "${_scenes}/bluntfin-isosurface.json" 64)
set(spt_exact_api_tests
  TestExactMapperBehaviour.cxx,NO_VALID,NO_OUTPUT
  TestExactClosedForms.cxx,NO_VALID,NO_OUTPUT
  TestExactTranslucentSurfaces.cxx,NO_VALID,NO_OUTPUT)

vtk_add_test_cxx(sptExactCxxTests spt_exact_tests ${spt_exact_image_tests} ${spt_exact_api_tests})
list(REMOVE_DUPLICATES spt_exact_tests)
vtk_test_cxx_executable(sptExactCxxTests spt_exact_tests RENDERING_FACTORY)

set(_spt_test_prefix "${_vtk_build_test}Cxx-")
foreach (test_spec IN LISTS spt_exact_image_tests spt_exact_api_tests)
  string(REGEX REPLACE ",.*" "" test_name "${test_spec}")
  get_filename_component(test_name "${test_name}" NAME_WE)
  set_property(TEST "${_spt_test_prefix}${test_name}" APPEND PROPERTY
    ENVIRONMENT "SPT_RENDER_WINDOW=osmesa")
  set_property(TEST "${_spt_test_prefix}${test_name}" APPEND PROPERTY
    ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
  set_property(TEST "${_spt_test_prefix}${test_name}" APPEND PROPERTY
    ENVIRONMENT "SPT_DATA_DIR=${SPT_DATA_DIR}")
endforeach ()

# Tiers (fast, slow, statistical, gl): cmake/SPTTestTiers.cmake.
spt_label_tests()
