# The EGL window (vtkHeadlessEGLRenderWindow) on Mesa's EGL (llvmpipe), with no
# X server: image baselines and convergence of one scene per feature, the
# pixels against OSMesa's in one process, and the error paths. Label "gl"
# (these need libEGL and libegl-mesa0); "fast" where a run takes seconds.
# Included by Testing/Cxx/CMakeLists.txt (spt_add_driver_test, _spt_test_prefix).

function (spt_add_egl_test name labels)
  add_test(NAME "${_spt_test_prefix}EGL-${name}"
    COMMAND "$<TARGET_FILE:sptRenderingCxxTests>" ${ARGN})
  set_tests_properties("${_spt_test_prefix}EGL-${name}" PROPERTIES
    ENVIRONMENT "SPT_RENDER_WINDOW=egl;SPT_DATA_DIR=${SPT_DATA_DIR}"
    ENVIRONMENT_MODIFICATION "DISPLAY=unset:"
    FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|;Failed Image Test;instance(s)? still around"
    LABELS "${labels}"
    TIMEOUT 600)
endfunction ()

# Baselines through the EGL window: VTK's projected tetrahedra, and the mapper
# on one volume, an opaque surface, a camera inside, a parallel projection, a
# translucent surface (two volumes: the pixel comparisons below). Measured
# seconds on llvmpipe, 2 busy cores: 1, 8, 57, 28, 10, 7.
set(_spt_baselines "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline")
spt_add_egl_test(TestProjectedTetrahedraSPX "gl;fast" TestProjectedTetrahedraSPX
  -D "${SPT_DATA_DIR}" -T "${_vtk_build_TEST_OUTPUT_DIRECTORY}"
  -V "${_spt_baselines}/TestProjectedTetrahedraSPX.png")
foreach (case IN ITEMS "TestStochasticSPX|gl;fast" "TestStochasticOpaqueSurface|gl"
    "TestStochasticCameraInside|gl" "TestStochasticParallel|gl;fast"
    "TestStochasticTranslucentPlane|gl;fast")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 test_name)
  list(SUBLIST parts 1 -1 labels)
  spt_add_egl_test(${test_name} "${labels}" TestStochasticMapperScene ${${test_name}_ARGS}
    -D "${SPT_DATA_DIR}" -T "${_vtk_build_TEST_OUTPUT_DIRECTORY}"
    -V "${_spt_baselines}/${test_name}.png")
endforeach ()

# The same pixels as OSMesa's at the same seed (stricter than a baseline):
# one volume, an opaque surface, two volumes, a translucent surface.
foreach (case IN ITEMS
    "spx|spx.json|200|16"
    "bluntfin-surface|bluntfin-surface.json|96|4"
    "bluntfin-density-pressure|bluntfin-density-pressure.json|96|4"
    "post_small-plane|post_small-plane.json|200|16")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 scene)
  list(GET parts 2 size)
  list(GET parts 3 repetitions)
  spt_add_egl_test("SameAsOSMesa-${name}" "gl;fast" TestEGLWindow agree
    "${_scenes}/${scene}" ${size} ${repetitions})
endforeach ()

# Convergence to the exact reference through the EGL window: depth modes (spx),
# an opaque surface, two volumes with a translucent surface
# (stratified-coverage, which the convergence test names where a case names none). Measured seconds: 61, 127, 67 (bluntfin-density-pressure, 189 s,
# is left out: two volumes are here and in the pixel comparisons).
# Each at the LR of its OSMesa twin (Convergence-spx runs this estimator at
# 128): the same numbers to the digit (spx at LR 128: slope -0.623, floor
# 2-sigma upper bounds 0.00040 / 0.00037 / 0.00042, covered-pixel ratios
# 0.135 and 0.454 in both; 11.6 s CPU, half of LR 256's), so the EGL window
# is checked on what the OSMesa test resolves. bluntfin-surface follows its
# twin to 96 x 96 at LR 32 (docs/testing-image-size.md: 17.8 s CPU, floor
# upper bounds 0.00105 / 0.00057 / 0.00105).
foreach (case IN ITEMS
    "spx|spx.json|96|128|depth-modes"
    "bluntfin-surface|bluntfin-surface.json|96|32|"
    "bluntfin-post-plane|bluntfin-post-plane.json|64|64|")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 scene)
  list(GET parts 2 size)
  list(GET parts 3 repetitions)
  list(SUBLIST parts 4 -1 modes)
  spt_add_egl_test("Convergence-${name}" "gl" TestStochasticConvergence
    "${_scenes}/${scene}" ${size} ${repetitions} ${modes} estimator stratified-coverage)
endforeach ()

# Error paths: a device index beyond EGL's list, and no libEGL at all. The
# expected vtkErrorMacro is caught by the test, so any other ERROR still fails.
spt_add_egl_test(BadDevice "gl;fast" TestEGLWindow bad-device)
set_property(TEST "${_spt_test_prefix}EGL-BadDevice" APPEND PROPERTY ENVIRONMENT
  "SPT_EGL_DEVICE=99")
spt_add_egl_test(NoLibrary "gl;fast" TestEGLWindow no-library)
set_property(TEST "${_spt_test_prefix}EGL-NoLibrary" APPEND PROPERTY ENVIRONMENT
  "SPT_EGL_LIBRARY=${CMAKE_CURRENT_BINARY_DIR}/no-such-libEGL.so.1")
