# Test tiers (docs/testing-tiers.md): every test of a directory gets ctest
# labels from its name, in one place, so that a new test lands in a tier
# without anyone remembering to label it.
#   fast         runs in seconds (at most about 20 s on 2 loaded cores);
#                `scripts/test --fast` = `ctest -L fast`
#   slow         everything else (the statistical convergence and overlap
#                runs, the install test)
#   statistical  a fixed-seed statistical check with a stated tolerance
#   gl           opens an OpenGL context (OSMesa, or GLX under Xvfb)
#   nongl        set where the test is added (also run by scripts/sanitize)
#   paraview     the ParaView plugin's tests (ParaView/Testing)
# A test may carry its own tier already (LABELS fast or slow where it is
# added); then only the other labels are added.

# Tests taking more than about 20 s on this 2-core machine (measured:
# docs/testing-tiers.md). Regexes on the full test name.
set(SPT_SLOW_TESTS
  "Cxx-Convergence-"
  "Cxx-Overlap-"
  "Cxx-TestStochasticStratification$"
  "Cxx-TestStochasticDepthPeeling$"
  "Cxx-TestStochastic(BluntfinDensity|BluntfinPressure|OpaqueSurface|TwoVolumes|Interpenetrating)$"
  "Cxx-TestStochasticTrackParallel$"
  "Cxx-ImageNegativeControl-TestStochastic(Bluntfin|OpaqueSurface|TwoVolumes)"
  "Cxx-EGL-(Convergence-|TestStochasticOpaqueSurface$|TestStochasticCameraInside$)"
  "^Install\\."
  "^ParaView\\.(Stochastic|DepthPeeling|DepthCompositing\\.np|DepthCompositing\\.Client|GUISmoke|Exact)"
  CACHE INTERNAL "")
# Fixed-seed statistical checks (a tolerance from a noise estimate).
set(SPT_STATISTICAL_TESTS
  "Cxx-Convergence-"
  "Cxx-Overlap-"
  "Cxx-EGL-Convergence-"
  "Cxx-Stability-"
  "Cxx-TestStochasticEstimators$"
  "Cxx-TestStochasticTranslucentSurfaces$"
  "Cxx-TestStochasticClipping$"
  "Cxx-TestStochasticStratification$"
  "Cxx-BiasNegativeControl-"
  "Cxx-ColorMaps-"
  "^ParaView\\.(StochasticVolume|StochasticParallel|DepthCompositing\\.np)"
  CACHE INTERNAL "")
# Tests without the nongl label that open no GL context either.
set(SPT_NO_GL_TESTS
  "^Python\\.ImportFromBuildTree$"
  "^Python\\.ParaViewDomains$"
  "^Tools\\.BenchGpu\\.No"
  "(^|\\.)Missing\\."
  CACHE INTERNAL "")

# What each long test costs, in seconds (cmake/SPTTestCosts.txt: "NAME
# SECONDS" lines, measured): ctest's COST, so that with --parallel the long
# tests start first on a fresh clone too, where ctest has no timings of its
# own yet (Testing/Temporary/CTestCostData.txt). Without it a fresh clone runs
# the tests in the order they were added, and a long test that starts late
# leaves a core idle while it finishes. A test not in the table costs 20 when
# slow, and ctest's default 0 otherwise.
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/SPTTestCosts.txt" _spt_cost_lines REGEX "^[^#]")
set(SPT_COST_NAMES)
set(SPT_COST_SECONDS)
foreach (_spt_line IN LISTS _spt_cost_lines)
  if (_spt_line MATCHES "^([^ ]+) +([0-9.]+)$")
    list(APPEND SPT_COST_NAMES "${CMAKE_MATCH_1}")
    list(APPEND SPT_COST_SECONDS "${CMAKE_MATCH_2}")
  endif ()
endforeach ()

function (_spt_matches_any out name)
  set(${out} OFF PARENT_SCOPE)
  foreach (pattern IN LISTS ARGN)
    if (name MATCHES "${pattern}")
      set(${out} ON PARENT_SCOPE)
      return ()
    endif ()
  endforeach ()
endfunction ()

# Labels every test added so far in the calling directory. extra: labels
# every one of them gets too (paraview).
function (spt_label_tests)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach (test IN LISTS tests)
    get_test_property("${test}" LABELS labels)
    if (NOT labels)
      set(labels)
    endif ()
    set(add ${ARGN})
    if (NOT "fast" IN_LIST labels AND NOT "slow" IN_LIST labels)
      _spt_matches_any(slow "${test}" ${SPT_SLOW_TESTS})
      if (slow)
        list(APPEND add slow)
      else ()
        list(APPEND add fast)
      endif ()
    endif ()
    _spt_matches_any(statistical "${test}" ${SPT_STATISTICAL_TESTS})
    if (statistical)
      list(APPEND add statistical)
    endif ()
    _spt_matches_any(nogl "${test}" ${SPT_NO_GL_TESTS})
    if (NOT "nongl" IN_LIST labels AND NOT nogl)
      list(APPEND add gl)
    endif ()
    if (add)
      set_property(TEST "${test}" APPEND PROPERTY LABELS ${add})
    endif ()
    get_test_property("${test}" COST cost)
    if (NOT cost)
      list(FIND SPT_COST_NAMES "${test}" index)
      if (index GREATER -1)
        list(GET SPT_COST_SECONDS ${index} cost)
        set_property(TEST "${test}" PROPERTY COST ${cost})
      elseif ("slow" IN_LIST labels OR "slow" IN_LIST add)
        set_property(TEST "${test}" PROPERTY COST 20)
      endif ()
    endif ()
  endforeach ()
endfunction ()

# gtest_discover_tests's PROPERTIES split a list (LABELS "nongl;fast" sets
# a property named fast), so several labels go on the discovered tests of
# target from a ctest include file, run after the one listing them
# (<target>_TESTS, gtest_discover_tests's default TEST_LIST).
#   spt_label_discovered_tests(target label...)
function (spt_label_discovered_tests target)
  set(file "${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake")
  file(WRITE "${file}" "foreach (spt_test IN LISTS ${target}_TESTS)\n"
    "  set_tests_properties(\"\${spt_test}\" PROPERTIES LABELS \"${ARGN}\")\n"
    "endforeach ()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${file}")
endfunction ()

# A test standing for a part of the suite that cannot run here (a program or
# a server missing): it fails naming what is missing, unless the user turned
# that part off with the environment variable skip_variable=1 (at test time:
# scripts/test passes it through), and then ctest counts it as skipped.
#   spt_add_missing_test(NAME what skip_variable)
function (spt_add_missing_test name what skip_variable)
  add_test(NAME "${name}"
    COMMAND sh -c "if [ \"\${${skip_variable}:-0}\" = 1 ]; then echo \"skipped (${skip_variable}=1): ${what}\"; exit 77; fi; echo \"ERROR: missing: ${what}; install it, or set ${skip_variable}=1 to skip these tests\"; exit 1")
  set_tests_properties("${name}" PROPERTIES SKIP_RETURN_CODE 77 LABELS "fast;missing")
endfunction ()
