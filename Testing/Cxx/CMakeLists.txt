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
# Shading through the mapper: spx shaded with cell normals (track-length),
# and the same cut by a plane (stratified-coverage).
list(APPEND spt_image_tests
  TestStochasticShadedSPX,TestStochasticMapperScene.cxx
  TestStochasticShadedClippedSPX,TestStochasticMapperScene.cxx)
set(TestStochasticShadedSPX_ARGS "${_scenes}/spx-shaded.json" 160 16 track-length)
set(TestStochasticShadedClippedSPX_ARGS "${_scenes}/spx-shaded-clip.json" 160 16 stratified-coverage)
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
# seed; see the test's header). Scene, image size and largest LR. Every scene
# runs with each estimator the mapper offers (test name suffix: none for
# stratified-coverage, the default when these names were given; "-plain",
# "-track-length" for today's default, ...), so each one is checked for
# consistency on each. (A cheaper 48 x 48, LR 64 run of the two halves of the
# default was tried: its bias floor estimate resolves only about 0.007 on
# the bright scenes, and one pair of seeds put stratified's on bluntfin-inside
# at 0.0075 while eight seeds put it at 0 +- 0.003.)
# Each case gives SIZE x LR per estimator, in the order of spt_estimators.
# The default and track-length (stratified numbers, analytic coverage) run at
# half the LR plain and stratified (sampled coverage) need: their bias floor
# estimate there is still resolved (2-sigma upper bound) to half the 1/255
# limit or better (measured: at most 0.00177 on the one-volume bluntfin scenes
# at LR 64, 0.00175 on the others at LR 128). What the floor resolves goes with
# LR x side where the pixels' noises are independent (the estimate's standard
# error falls about like 1 / (LR x side)), and a run costs LR x (the geometry
# + the pixels): on bluntfin's 187,395 cells a repetition is mostly geometry,
# so there a larger image at a smaller LR resolves as much for less CPU. The
# one-volume bluntfin scenes run the default and track-length at 96 x 96,
# LR 32 (floor upper bounds at most 0.00136 measured) and coverage at 96 x 96,
# LR 64 (at most 0.00163; slopes -0.52 to -0.54, inside [-0.6, -0.4] with more
# margin than at 64 x 64, LR 128: -0.468 on bluntfin-surface). Plain and
# stratified keep 64 x 64, LR 128: their noise is mostly each cell's own
# existence test, one draw for all the pixels the cell covers, so more pixels
# add little: at 128 x 128, LR 64
# (LR x side unchanged) stratified's floor estimate on bluntfin was 0.00455
# in blue, above the limit. The two scenes of two volumes, brighter, keep
# 64 x 64, LR 128 with every estimator but track-length: at LR 64 their upper
# bounds reached 0.0045, and 96 x 96 and 128 x 128 at LR 64 gave 0.0027 and
# 0.0024 (the default) against 0.0018. Track-length, whose noise there is a
# fraction of the others' (blue at LR 64: 0.0004 against stratified's 0.024),
# runs them at LR 32 (upper bounds at most 0.00126), and the smaller meshes at
# half the default's LR (at most 0.00112: spx-parallel). Measured:
# docs/testing-image-size.md (and docs/testing-tiers.md, "Time").
set(_scenes "${CMAKE_SOURCE_DIR}/Examples/Scenes")
set(spt_estimators "stratified-coverage" plain stratified coverage track-length)
# Name | scene | SIZExLR for each of spt_estimators | extra arguments.
set(_bluntfin_one_volume "96x32 64x128 64x128 96x64 96x32")
set(_bluntfin_two_volumes "64x128 64x128 64x128 64x128 64x32")
set(_small_meshes_96 "96x128 96x256 96x256 96x256 96x64")
set(_small_meshes_64 "64x128 64x256 64x256 64x256 64x64")
foreach (case IN ITEMS
    "spx|spx.json|${_small_meshes_96}|depth-modes"
    "post_small|post_small.json|${_small_meshes_96}|"
    "bluntfin|bluntfin.json|${_bluntfin_one_volume}|"
    "bluntfin-inside|bluntfin-inside.json|${_bluntfin_one_volume}|"
    "bluntfin-surface|bluntfin-surface.json|${_bluntfin_one_volume}|"
    "spx-parallel|spx-parallel.json|${_small_meshes_96}|"
    "notch_stress|notch_stress.json|64x128 64x128 64x128 64x128 64x64|"
    "disk_out_ref|disk_out_ref.json|${_small_meshes_64}|"
    "bluntfin-4-partitions|bluntfin.json|${_bluntfin_one_volume}|partitions;4"
    "bluntfin-density-pressure|bluntfin-density-pressure.json|${_bluntfin_two_volumes}|"
    "bluntfin-post|bluntfin-post.json|${_bluntfin_two_volumes}|"
    "coarse-blobs-inside|coarse-blobs-inside.json|${_small_meshes_64}|"
    "coarse-blobs-clip|coarse-blobs-clip.json|${_small_meshes_64}|")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 scene)
  list(GET parts 2 settings)
  list(SUBLIST parts 3 -1 modes) # extra arguments, if any
  string(REPLACE " " ";" settings "${settings}")
  foreach (estimator IN LISTS spt_estimators)
    set(suffix "-${estimator}")
    if (estimator STREQUAL "stratified-coverage")
      set(suffix "") # the default before track length
    endif ()
    list(FIND spt_estimators "${estimator}" index)
    list(GET settings ${index} setting)
    string(REPLACE "x" ";" setting "${setting}")
    list(GET setting 0 size)
    list(GET setting 1 repetitions)
    spt_add_driver_test("Convergence-${name}${suffix}" TestStochasticConvergence
      "${_scenes}/${scene}" ${size} ${repetitions} ${modes} estimator ${estimator})
  endforeach ()
endforeach ()

# Shading (cell normals) and gradient opacity on bluntfin (docs/model.md
# section 8): stratified-coverage, and track length for the shaded one, at
# 96 x 96, LR 32 as the other one-volume bluntfin scenes with these two
# estimators (measured: floor upper bounds at most 0.00151, covered ratios at
# most 0.215; docs/testing-image-size.md).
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
    "${_scenes}/${name}.json" 96 32 estimator ${estimator})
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

# The shaded and clipped baselines see their shading and their planes: the
# same test unshaded ("shade off") or without the scene's planes ("clip off")
# must fail its strict comparison with the baseline.
foreach (case IN ITEMS
    "TestStochasticShadedSPX|shade"
    "TestStochasticShadedClippedSPX|shade"
    "TestStochasticShadedClippedSPX|clip"
    "TestStochasticClippedBlobs|clip")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 test_name)
  list(GET parts 1 feature)
  spt_add_driver_test("ImageNegativeControl-${test_name}-${feature}-off" TestStochasticMapperScene
    ${${test_name}_ARGS} ${feature} off
    -D "${SPT_DATA_DIR}" -T "${_vtk_build_TEST_OUTPUT_DIRECTORY}"
    -V "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline/${test_name}.png")
endforeach ()

# Translucent surfaces in the volumes' buffer: an isosurface of
# bluntfin's Density at opacity 0.4 inside bluntfin, and a plane at opacity
# 0.5 through post_small inside bluntfin. The default estimator only (each
# run costs about half a minute on llvmpipe; every estimator is checked on
# closed forms in TestStochasticTranslucentSurfaces, and the others were run
# on these scenes by hand: docs/translucent-surfaces.md). The isosurface in
# one volume at 96 x 96, LR 32 as the one-volume bluntfin scenes; the plane
# through two volumes, bright, keeps 64 x 64, LR 64 with the default (on the
# two-volume scenes a larger image at half the LR resolved less: above).
foreach (case IN ITEMS
    "bluntfin-isosurface|bluntfin-isosurface.json|96|32"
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
# (its surfaces' track: docs/model.md section 7). It keeps LR 64: at LR 32
# its floor upper bound was 0.00261 against 0.00198 at LR 64 (a floor of
# about 0.001 is resolved there, the plane's).
spt_add_driver_test("Convergence-bluntfin-post-plane-track-length" TestStochasticConvergence
  "${_scenes}/bluntfin-post-plane.json" 64 64 estimator track-length)

# Where volumes overlap: Exact's bias floor stays below 1/255 and below VTK's
# per-prop (or per-partition) compositing; on the coarse scenes Front, Middle
# and Back keep a clear bias (see the test's header). With the track-length
# estimator, which integrates the colour up to the (fixed) particle depth,
# Middle's bias on coarse-blobs is 0.0014 (2-sigma upper 0.0016): real but
# below the test's margin (3x Exact's upper bound, 0.00065 at LR 512, and 2/255), so
# that case checks Front and Back. Scene, image size, LR,
# depth modes, extra arguments.
# LR 256 where it resolves what is asserted with room (measured at 256,
# docs/suite-time.md): -coincident, Exact's floor 0.00112 (limit 1/255),
# the fixed modes' 0.0476, over 2/255 by 6.1 and over 3x Exact's upper bound
# (0.00308) by 5.2; -track-length, Front's 0.0128 over 2/255 by 1.6 (a bias,
# the same at any LR) and over 3x Exact's upper bound (0.00111) by 3.8. The
# default estimator keeps 512: at 256 Middle's 0.0137 was over 3x Exact's
# upper bound (0.00314) by only 1.46.
foreach (case IN ITEMS
    "coarse-blobs|coarse-blobs.json|64|512|sampled,front,middle,back|artifact"
    "coarse-blobs-track-length|coarse-blobs.json|64|256|sampled,front,back|artifact|estimator|track-length"
    "coarse-blobs-coincident|coarse-blobs-coincident.json|64|256|sampled,front,middle,back|artifact"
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
    "Stability-shading|TestStochasticStability|shading"
    "Stability-shading-track-length|TestStochasticStability|shading|estimator|track-length"
    "Stability-clipping|TestStochasticStability|clipping"
    "Stability-clipping-track-length|TestStochasticStability|clipping|estimator|track-length"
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
