# Runs COMMAND (a ;-list) and checks its exit status and output:
#   -DCOMMAND=... -DEXPECT_SUCCESS=ON|OFF [-DEXPECT_OUTPUT=regex] [-DEXPECT_FILES=a|b]
#   [-DCOMPARE=spt-compare -DEXPECT_CLOSE=TEST.(vti|png)|REFERENCE.vti|MAX_RMSE]
# EXPECT_CLOSE checks the image's content: spt-compare's colour RMSE against
# the reference at most MAX_RMSE, and the reference covers pixels (its alpha
# as a mask has some), so an all-black image fails (its RMSE is the
# reference's own RMS, measured several times MAX_RMSE: docs/testing-tiers.md).
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if (EXPECT_SUCCESS AND NOT status EQUAL 0)
  message(FATAL_ERROR "expected success, got exit status ${status}:\n${all}")
endif ()
if (NOT EXPECT_SUCCESS AND status EQUAL 0)
  message(FATAL_ERROR "expected a failure, but it succeeded:\n${all}")
endif ()
if (NOT EXPECT_SUCCESS AND NOT status MATCHES "^[0-9]+$")
  message(FATAL_ERROR "expected a clean non-zero exit, got '${status}' (a crash?):\n${all}")
endif ()
if (DEFINED EXPECT_OUTPUT AND NOT all MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "output does not match '${EXPECT_OUTPUT}':\n${all}")
endif ()
string(REPLACE "|" ";" EXPECT_FILES "${EXPECT_FILES}")
foreach (file IN LISTS EXPECT_FILES)
  if (NOT EXISTS "${file}")
    message(FATAL_ERROR "expected output file ${file} is missing:\n${all}")
  endif ()
  file(SIZE "${file}" size)
  if (size EQUAL 0)
    message(FATAL_ERROR "output file ${file} is empty")
  endif ()
endforeach ()
if (DEFINED EXPECT_CLOSE)
  string(REPLACE "|" ";" close "${EXPECT_CLOSE}")
  list(GET close 0 test_image)
  list(GET close 1 reference_image)
  list(GET close 2 max_rmse)
  execute_process(COMMAND "${COMPARE}" "${test_image}" "${reference_image}"
                          --mask "${reference_image}"
    RESULT_VARIABLE compare_status OUTPUT_VARIABLE compare_out ERROR_VARIABLE compare_err)
  if (NOT compare_status EQUAL 0
      OR NOT compare_out MATCHES "colour RMSE \\(R, G, B together\\): ([0-9.eE+-]+)")
    message(FATAL_ERROR "spt-compare failed (${compare_status}):\n${compare_out}${compare_err}")
  endif ()
  set(rmse "${CMAKE_MATCH_1}")
  if (NOT compare_out MATCHES "mask \\(([0-9]+) pixels\\)" OR CMAKE_MATCH_1 EQUAL 0)
    message(FATAL_ERROR "the reference ${reference_image} covers no pixel:\n${compare_out}")
  endif ()
  # if() compares decimal numbers as doubles.
  if (NOT rmse LESS_EQUAL max_rmse)
    message(FATAL_ERROR "${test_image}: colour RMSE ${rmse} against ${reference_image} "
                        "exceeds ${max_rmse}:\n${compare_out}")
  endif ()
  message(STATUS "content: colour RMSE ${rmse} against the reference (limit ${max_rmse})")
endif ()
message(STATUS "ok (${status}):\n${all}")
