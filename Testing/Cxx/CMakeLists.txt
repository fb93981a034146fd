# Render and API tests, in one test driver per VTK convention
# (vtk_add_test_cxx + vtk_test_cxx_executable). The tests link
# SPT::RenderingStochasticOpenGL2 and its vtk.module's TEST_DEPENDS.
set(_vtk_build_test SPT::RenderingStochasticOpenGL2)

# Image tests run twice: through OSMesa with no X server (DISPLAY removed), and
# through VTK's GLX window under xvfb-run; both compare to the same baseline.
set(spt_image_tests
  TestProjectedTetrahedraSPX.cxx
  TestStochasticSPX,TestStochasticMapperScene.cxx
  TestStochasticBluntfinDensity,TestStochasticMapperScene.cxx
  TestStochasticBluntfinPressure,TestStochasticMapperScene.cxx
  TestStochasticNotchStress,TestStochasticMapperScene.cxx
  TestStochasticDiskOutRef,TestStochasticMapperScene.cxx
  TestStochasticCameraInside,TestStochasticMapperScene.cxx
  TestStochasticOpaqueSurface,TestStochasticMapperScene.cxx
  TestStochasticParallel,TestStochasticMapperScene.cxx
  TestStochasticTwoVolumes,TestStochasticMapperScene.cxx
  TestStochasticInterpenetrating,TestStochasticMapperScene.cxx
  TestStochasticTranslucentPlane,TestStochasticMapperScene.cxx
  TestStochasticClippedBlobs,TestStochasticMapperScene.cxx)
# The mapper's baselines: scene, width, repetitions (fixed seed), and the
# estimator the baseline was rendered with (named, never the mapper's default,
# which may change). Each is also compared strictly (sptStrictImageCompare.h).
set(_scenes "${CMAKE_SOURCE_DIR}/Examples/Scenes")
set(TestStochasticSPX_ARGS "${_scenes}/spx.json" 200 16 stratified-coverage)
set(TestStochasticBluntfinDensity_ARGS "${_scenes}/bluntfin.json" 200 16 stratified-coverage)
set(TestStochasticBluntfinPressure_ARGS "${_scenes}/bluntfin-pressure.json" 200 16 stratified-coverage)
set(TestStochasticNotchStress_ARGS "${_scenes}/notch_stress.json" 240 16 plain)
set(TestStochasticDiskOutRef_ARGS "${_scenes}/disk_out_ref.json" 200 16 plain)
set(TestStochasticCameraInside_ARGS "${_scenes}/bluntfin-inside.json" 200 16 stratified-coverage)
set(TestStochasticOpaqueSurface_ARGS "${_scenes}/bluntfin-surface.json" 200 16 stratified-coverage)
set(TestStochasticParallel_ARGS "${_scenes}/spx-parallel.json" 200 16 stratified-coverage)
set(TestStochasticTwoVolumes_ARGS "${_scenes}/bluntfin-density-pressure.json" 200 16 stratified-coverage)
set(TestStochasticInterpenetrating_ARGS "${_scenes}/bluntfin-post.json" 200 16 stratified-coverage)
set(TestStochasticTranslucentPlane_ARGS "${_scenes}/post_small-plane.json" 200 16 stratified-coverage)
set(TestStochasticClippedBlobs_ARGS "${_scenes}/coarse-blobs-clip.json" 200 16 stratified-coverage)
set(spt_api_tests
  TestStochasticMapperAPI.cxx,NO_VALID,NO_OUTPUT
  TestStochasticMapperBehaviour.cxx,NO_VALID,NO_OUTPUT
  TestStochasticEstimators.cxx,NO_VALID,NO_OUTPUT
  TestStochasticMapperSpecialization.cxx,NO_VALID,NO_OUTPUT
  TestStochasticShading.cxx,NO_VALID,NO_OUTPUT
  TestStochasticMapperResources.cxx,NO_VALID,NO_OUTPUT
  TestStochasticMultiVolumeAPI.cxx,NO_VALID,NO_OUTPUT
  TestStochasticBadInput.cxx,NO_VALID,NO_OUTPUT
  TestStochasticTranslucentSurfaces.cxx,NO_VALID,NO_OUTPUT
  TestStochasticClipping.cxx,NO_VALID,NO_OUTPUT
  TestStochasticDepthPeeling.cxx,NO_VALID
  TestStochasticRankFails.cxx,NO_VALID,NO_OUTPUT
  TestMapperRandomNumbers.cxx,NO_VALID,NO_OUTPUT
  TestStochasticTrackParallel.cxx,NO_VALID,NO_OUTPUT)

vtk_add_test_cxx(sptRenderingCxxTests spt_tests ${spt_image_tests} ${spt_api_tests})
# Registered by hand below, but compiled into the same driver.
list(APPEND spt_tests TestOffscreenBackendsAgree.cxx TestStochasticConvergence.cxx
  TestStochasticOverlap.cxx TestStochasticStability.cxx TestStochasticExtremes.cxx
  TestStochasticSameImages.cxx TestEGLWindow.cxx TestStochasticStratification.cxx
  TestShaderRandomNumbers.cxx TestStochasticColorMaps.cxx)
list(REMOVE_DUPLICATES spt_tests)
vtk_test_cxx_executable(sptRenderingCxxTests spt_tests RENDERING_FACTORY)
# The strict baseline comparison reads the PNG (sptStrictImageCompare.h).
target_link_libraries(sptRenderingCxxTests PRIVATE VTK::IOImage)

set(_spt_test_prefix "${_vtk_build_test}Cxx-")
foreach (test_spec IN LISTS spt_image_tests spt_api_tests)
  string(REGEX REPLACE ",.*" "" test_name "${test_spec}")
  get_filename_component(test_name "${test_name}" NAME_WE)
  set_property(TEST "${_spt_test_prefix}${test_name}" APPEND PROPERTY
    ENVIRONMENT "SPT_RENDER_WINDOW=osmesa")
  set_property(TEST "${_spt_test_prefix}${test_name}" APPEND PROPERTY
    ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
  set_property(TEST "${_spt_test_prefix}${test_name}" APPEND PROPERTY
    ENVIRONMENT "SPT_DATA_DIR=${SPT_DATA_DIR}")
endforeach ()

if (SPT_XVFB_RUN)
  # The GLX variant of the harness's first image test (VTK's own mapper).
  foreach (test_name IN ITEMS TestProjectedTetrahedraSPX)
    add_test(NAME "${_spt_test_prefix}GLX-${test_name}"
      COMMAND "${SPT_XVFB_RUN}" -a -s "-screen 0 1280x1024x24"
              "$<TARGET_FILE:sptRenderingCxxTests>" "${test_name}"
              -D "${_vtk_build_TEST_OUTPUT_DATA_DIRECTORY}"
              -T "${_vtk_build_TEST_OUTPUT_DIRECTORY}"
              -V "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline/${test_name}.png")
    set_tests_properties("${_spt_test_prefix}GLX-${test_name}" PROPERTIES
      ENVIRONMENT "SPT_RENDER_WINDOW=glx"
      FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|;Failed Image Test;instance(s)? still around")
  endforeach ()
  add_test(NAME "${_spt_test_prefix}TestOffscreenBackendsAgree"
    COMMAND "${SPT_XVFB_RUN}" -a -s "-screen 0 1280x1024x24"
            "$<TARGET_FILE:sptRenderingCxxTests>" TestOffscreenBackendsAgree
            -D "${_vtk_build_TEST_OUTPUT_DATA_DIRECTORY}")
  set_tests_properties("${_spt_test_prefix}TestOffscreenBackendsAgree" PROPERTIES
    FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|")
else ()
  # Not silently: the test stands for the GLX variants (here and in Tools/).
  message(WARNING "xvfb-run not found: the GLX variants of the image tests are not added.")
  spt_add_missing_test("Missing.xvfb-run"
    "xvfb-run (package xvfb), for the GLX variants of the image tests" SPT_SKIP_GLX)
endif ()

# Inside VTK's dual depth peeling of volumes, both mappers (OpenGL).
set_property(TEST "${_spt_test_prefix}TestStochasticDepthPeeling" APPEND PROPERTY LABELS gl)

# A missing dataset must fail, naming the path it looked for: a non-zero
# exit and the message (ExpectRun.cmake checks both; a PASS_REGULAR_EXPRESSION
# alone would pass on exit 0).
add_test(NAME "${_spt_test_prefix}MissingDatasetIsAnError"
  COMMAND "${CMAKE_COMMAND}"
          "-DCOMMAND=$<TARGET_FILE:sptRenderingCxxTests>;TestProjectedTetrahedraSPX;-D;${CMAKE_CURRENT_BINARY_DIR}/no-such-data-dir;-T;${_vtk_build_TEST_OUTPUT_DIRECTORY}"
          -DEXPECT_SUCCESS=OFF "-DEXPECT_OUTPUT=no-such-data-dir/spx.vtu"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/../Tools/ExpectRun.cmake")
set_tests_properties("${_spt_test_prefix}MissingDatasetIsAnError" PROPERTIES
  ENVIRONMENT "SPT_RENDER_WINDOW=osmesa")

# A statistical or stability test of the driver, run through OSMesa with no X
# server: name, then the driver's test function and its arguments.
function (spt_add_driver_test name)
  add_test(NAME "${_spt_test_prefix}${name}"
    COMMAND "$<TARGET_FILE:sptRenderingCxxTests>" ${ARGN})
  set_tests_properties("${_spt_test_prefix}${name}" PROPERTIES
    ENVIRONMENT "SPT_RENDER_WINDOW=osmesa;SPT_DATA_DIR=${SPT_DATA_DIR}"
    ENVIRONMENT_MODIFICATION "DISPLAY=unset:"
    FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|"
    TIMEOUT 600)
endfunction ()

# Convergence to the exact reference: slope and bias floor (statistical, fixed
# seed; see the test's header). Scene, image size, largest LR. Every scene
# runs with each estimator the mapper offers (test name suffix: none for
# stratified-coverage, the default when these names were given; "-plain",
# "-track-length" for today's default, ...), so each one is checked for consistency on each,
# at the same size and LR. (A cheaper 48 x 48, LR 64 run of the two halves of
# the default was tried: its bias floor estimate resolves only about 0.007 on
# the bright scenes, and one pair of seeds put stratified's on bluntfin-inside
# at 0.0075 while eight seeds put it at 0 +- 0.003.)
# "A/B" (LR): the default and track-length (stratified numbers, analytic
# coverage) run at A, half the LR the others need (spt_estimators_at_second_lr):
# their bias floor estimate at A is still resolved (2-sigma upper bound) to
# half the 1/255 limit or better (measured: at most 0.00177 on the one-volume
# bluntfin scenes at LR 64, 0.00175 on the others at LR 128). The two scenes of two
# volumes, brighter, keep LR 128 with every estimator: at LR 64 their upper
# bounds reached 0.0045, above the limit, and one floor estimate (stratified)
# failed it (docs/testing-tiers.md, "Time").
set(_scenes "${CMAKE_SOURCE_DIR}/Examples/Scenes")
set(spt_estimators "stratified-coverage" plain stratified coverage track-length)
# The estimators that run a case at its second LR ("A/B" below): those whose
# coverage is sampled (plain, stratified), whose noise on a bright scene is
# many times the others' (bluntfin Density + Pressure at LR 64, blue:
# stratified 0.024, track-length 0.0004), so the whole-image bias floor needs
# the longer run to be resolved below 1/255; and those with independent
# numbers (plain, coverage), whose slope window [-0.6, -0.4] is narrow for a
# fit over five points (bluntfin-surface, coverage: -0.426 at LR 64, -0.468 at
# LR 128). An estimator not listed (stratified and with analytic coverage)
# runs at the first LR.
set(spt_estimators_at_second_lr plain stratified coverage)
foreach (case IN ITEMS
    "spx|spx.json|96|128/256|depth-modes"
    "post_small|post_small.json|96|128/256|"
    "bluntfin|bluntfin.json|64|64/128|"
    "bluntfin-inside|bluntfin-inside.json|64|64/128|"
    "bluntfin-surface|bluntfin-surface.json|64|64/128|"
    "spx-parallel|spx-parallel.json|96|128/256|"
    "notch_stress|notch_stress.json|64|128|"
    "disk_out_ref|disk_out_ref.json|64|128/256|"
    "bluntfin-4-partitions|bluntfin.json|64|64/128|partitions;4"
    "bluntfin-density-pressure|bluntfin-density-pressure.json|64|128|"
    "bluntfin-post|bluntfin-post.json|64|128|"
    "coarse-blobs-inside|coarse-blobs-inside.json|64|128/256|"
    "coarse-blobs-clip|coarse-blobs-clip.json|64|128/256|")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 scene)
  list(GET parts 2 size)
  list(GET parts 3 repetitions)
  list(SUBLIST parts 4 -1 modes) # extra arguments, if any
  # "A/B": LR B for spt_estimators_at_second_lr, A for the others.
  string(REPLACE "/" ";" repetitions "${repetitions}")
  list(GET repetitions 0 first_repetitions)
  list(GET repetitions -1 second_repetitions)
  foreach (estimator IN LISTS spt_estimators)
    set(suffix "-${estimator}")
    if (estimator STREQUAL "stratified-coverage")
      set(suffix "") # the default before track length
    endif ()
    set(repetitions ${first_repetitions})
    if (estimator IN_LIST spt_estimators_at_second_lr)
      set(repetitions ${second_repetitions})
    endif ()
    spt_add_driver_test("Convergence-${name}${suffix}" TestStochasticConvergence
      "${_scenes}/${scene}" ${size} ${repetitions} ${modes} estimator ${estimator})
  endforeach ()
endforeach ()

# Shading (cell normals) and gradient opacity on bluntfin (docs/model.md
# section 8): stratified-coverage, and track length for the shaded one, at
# LR 64 as the other one-volume bluntfin scenes with these two estimators.
foreach (case IN ITEMS "bluntfin-shaded|" "bluntfin-shaded|-track-length"
    "bluntfin-gradient-opacity|")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 suffix)
  set(estimator "stratified-coverage")
  if (suffix)
    string(SUBSTRING "${suffix}" 1 -1 estimator)
  endif ()
  spt_add_driver_test("Convergence-${name}${suffix}" TestStochasticConvergence
    "${_scenes}/${name}.json" 64 64 estimator ${estimator})
endforeach ()

# Point normals on the shaded bluntfin (docs/model.md section 8) against the
# reference, which integrates them exactly: the particles' colour is the one
# at the particle (no bias of its own); track length shades each piece with
# the normal at its middle (measured floor about 0.0014, 2-sigma upper 0.0016
# of the limit 1/255). Sizes and LR resolve the floor at about 15 s of CPU each.
foreach (case IN ITEMS "stratified-coverage|80" "track-length|64")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 estimator)
  list(GET parts 1 size)
  spt_add_driver_test("Convergence-bluntfin-shaded-point-${estimator}" TestStochasticConvergence
    "${_scenes}/bluntfin-shaded-point.json" ${size} 32 estimator ${estimator})
endforeach ()

# Stratified numbers must lower the noise at the same LR, one scene per
# family (tetrahedra of three meshes, hexahedra and wedges, hexahedra, the
# coarse blobs): each estimator with stratified numbers against the same one
# without (the test's header; measured ratios in docs/testing-tiers.md).
spt_add_driver_test("TestStochasticStratification" TestStochasticStratification
  "${_scenes}" 32 64 0.9 spx.json post_small.json bluntfin.json notch_stress.json
  disk_out_ref.json coarse-blobs.json)

# Negative controls of the covered-pixel bias check: the mapper's extinction
# alone x 0.97 (the unit distance / 0.97 once the reference is rendered) must
# fail it, with every estimator, on a scene of moderate thickness (post_small:
# 8,750 cells, cheap). Measured margins (worst |bias| / limit): docs/testing-tiers.md.
foreach (estimator IN LISTS spt_estimators)
  spt_add_driver_test("BiasNegativeControl-post_small-${estimator}" TestStochasticConvergence
    "${_scenes}/post_small.json" 64 128 negative-control 0.97 estimator ${estimator})
endforeach ()

# ParaView's default colour map (Diverging) and a sharp opacity through both
# mappers against the reference, and negative controls with the nodes read
# linearly (the test's header): the default estimator and track-length, which
# reads the cumulative colour table.
foreach (estimator IN ITEMS stratified-coverage track-length)
  spt_add_driver_test("ColorMaps-post_small-${estimator}" TestStochasticColorMaps
    "${_scenes}/post_small.json" 48 32 estimator ${estimator})
endforeach ()

# The shaders' random numbers equal sptRandom.h's bit for bit (read back
# from a float framebuffer; the test's header).
spt_add_driver_test("TestShaderRandomNumbers" TestShaderRandomNumbers
  "${PROJECT_SOURCE_DIR}/Rendering/StochasticOpenGL2/glsl/sptRandomNumbers.glsl")

# Negative controls of the mapper's baselines: the same test with twice the
# volumes' extinction must fail its strict comparison with the baseline (the
# test passes only then). Measured margins: docs/testing-tiers.md.
foreach (test_spec IN LISTS spt_image_tests)
  string(REGEX REPLACE ",.*" "" test_name "${test_spec}")
  if (NOT test_spec MATCHES "TestStochasticMapperScene")
    continue () # VTK's own mapper: no estimator, no extinction to double
  endif ()
  spt_add_driver_test("ImageNegativeControl-${test_name}" TestStochasticMapperScene
    ${${test_name}_ARGS} extinction 2
    -D "${SPT_DATA_DIR}" -T "${_vtk_build_TEST_OUTPUT_DIRECTORY}"
    -V "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline/${test_name}.png")
endforeach ()

# Translucent surfaces in the volumes' buffer: an isosurface of
# bluntfin's Density at opacity 0.4 inside bluntfin, and a plane at opacity
# 0.5 through post_small inside bluntfin. The default estimator only (each
# run costs about half a minute on llvmpipe; every estimator is checked on
# closed forms in TestStochasticTranslucentSurfaces, and the others were run
# on these scenes by hand: docs/translucent-surfaces.md).
foreach (case IN ITEMS
    "bluntfin-isosurface|bluntfin-isosurface.json|64|64"
    "bluntfin-post-plane|bluntfin-post-plane.json|64|64")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 scene)
  list(GET parts 2 size)
  list(GET parts 3 repetitions)
  spt_add_driver_test("Convergence-${name}" TestStochasticConvergence
    "${_scenes}/${scene}" ${size} ${repetitions} estimator stratified-coverage)
endforeach ()
# The track-length estimator on the translucent plane through two volumes
# (its surfaces' track: docs/model.md section 7).
spt_add_driver_test("Convergence-bluntfin-post-plane-track-length" TestStochasticConvergence
  "${_scenes}/bluntfin-post-plane.json" 64 64 estimator track-length)

# Where volumes overlap: Exact's bias floor stays below 1/255 and below VTK's
# per-prop (or per-partition) compositing; on the coarse scenes Front, Middle
# and Back keep a clear bias (see the test's header). With the track-length
# estimator, which integrates the colour up to the (fixed) particle depth,
# Middle's bias on coarse-blobs is 0.0014 (2-sigma upper 0.0016): real but
# below the test's margin (3x Exact's upper bound 0.00065, and 2/255), so
# that case checks Front and Back. Scene, image size, LR,
# depth modes, extra arguments.
foreach (case IN ITEMS
    "coarse-blobs|coarse-blobs.json|64|512|sampled,front,middle,back|artifact"
    "coarse-blobs-track-length|coarse-blobs.json|64|512|sampled,front,back|artifact|estimator|track-length"
    "coarse-blobs-coincident|coarse-blobs-coincident.json|64|512|sampled,front,middle,back|artifact"
    "bluntfin-post|bluntfin-post.json|64|64|sampled|"
    "bluntfin-4-partitions|bluntfin.json|64|64|sampled|partitions;4")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 scene)
  list(GET parts 2 size)
  list(GET parts 3 repetitions)
  list(GET parts 4 modes)
  list(SUBLIST parts 5 -1 extra)
  spt_add_driver_test("Overlap-${name}" TestStochasticOverlap
    "${_scenes}/${scene}" ${size} ${repetitions} ${modes} ${extra})
endforeach ()

# Fixed-seed ensembles against the float images of the shader before its
# optimization (docs/mapper.md, "The fragment stage's cost"): what is
# computed must not change (tolerance in the test's header).
# "TestStochasticSameImages write DIR SCENES" rewrites them.
spt_add_driver_test("TestStochasticSameImages" TestStochasticSameImages
  "${CMAKE_CURRENT_SOURCE_DIR}/../Data/SameImages" "${_scenes}")

# Numerical stability on stiff and extreme cases, against the reference or a
# closed form (see each test's header for what its cases assert).
foreach (case IN ITEMS
    "Stability-stiff|TestStochasticStability|stiff"
    "Stability-thin-thick|TestStochasticStability|thin-thick"
    "Stability-near-constant|TestStochasticStability|near-constant"
    "Stability-transfer-functions|TestStochasticStability|transfer-functions"
    "Stability-stiff-track-length|TestStochasticStability|stiff|estimator|track-length"
    "Stability-thin-thick-track-length|TestStochasticStability|thin-thick|estimator|track-length"
    "Stability-near-constant-track-length|TestStochasticStability|near-constant|estimator|track-length"
    "Stability-transfer-functions-track-length|TestStochasticStability|transfer-functions|estimator|track-length"
    "Extremes-geometry|TestStochasticExtremes|geometry"
    "Extremes-camera|TestStochasticExtremes|camera"
    "Extremes-scale|TestStochasticExtremes|scale")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 test)
  list(SUBLIST parts 2 -1 arguments)
  spt_add_driver_test("${name}" ${test} ${arguments})
endforeach ()

include("${CMAKE_CURRENT_SOURCE_DIR}/EGLTests.cmake")

# Tiers (fast, slow, statistical, gl): cmake/SPTTestTiers.cmake.
spt_label_tests()
