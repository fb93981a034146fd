# Run by the Install.ConsumeInstalledPackage test; see CMakeLists.txt here.
function (run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if (NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}")
  endif ()
  message(STATUS "${what}: ok")
endfunction ()

set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
run("cmake --install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")

foreach (installed IN ITEMS
    "include/StochasticTetra/vtkStochasticTetrahedraMapper.h"
    "lib/cmake/StochasticTetra/StochasticTetraConfig.cmake"
    "bin/spt-volume"
    "bin/spt-render"
    "bin/spt-compare")
  if (NOT EXISTS "${prefix}/${installed}")
    message(FATAL_ERROR "not installed: ${installed}")
  endif ()
endforeach ()

run("configure Examples/ against the install"
  "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/Examples" -B "${WORK_DIR}/consumer"
  "-DStochasticTetra_DIR=${prefix}/lib/cmake/StochasticTetra" -DCMAKE_BUILD_TYPE=Release)
run("build Examples/" "${CMAKE_COMMAND}" --build "${WORK_DIR}/consumer" --parallel 2)

set(image "${WORK_DIR}/consumer-spx.png")
run("run the consumer" "${CMAKE_COMMAND}" -E env --unset=DISPLAY SPT_RENDER_WINDOW=osmesa
  "${WORK_DIR}/consumer/bin/spt-volume" "${DATA_DIR}/spx.vtu" density "${image}" --size 128x128)
file(SIZE "${image}" image_size)
if (image_size LESS 1000)
  message(FATAL_ERROR "the consumer wrote a suspiciously small image (${image_size} bytes)")
endif ()

if (PYTHON)
  # No DISPLAY: the import must find the installed OSMesa bridge (TestImport.py).
  run("import the installed Python package" "${CMAKE_COMMAND}" -E env --unset=DISPLAY
    --unset=SPT_RENDER_WINDOW "PYTHONPATH=${prefix}/${PYTHON_DESTINATION}"
    "${PYTHON}" "${SOURCE_DIR}/Testing/Python/TestImport.py")
endif ()
