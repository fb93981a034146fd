# The plugin's tests: Python scripts run by pvpython, pvbatch and
# `mpiexec -np 2 pvbatch --mpi`. They need an X server (Debian's ParaView has
# no OSMesa): scripts/test-paraview runs ctest under one xvfb-run.
include("${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/SPTTestTiers.cmake")
find_program(SPT_PVBATCH NAMES pvbatch REQUIRED)

# pvbatch's Python modules: installed (python3-paraview), or unpacked in
# SPT_PARAVIEW_PYTHON_ROOT where python3-paraview cannot be installed next to
# python3-vtk9 (cmake/SPTParaViewWithoutPvpython.cmake).
set(_spt_pv_python "${ParaView_PREFIX_PATH}/${PARAVIEW_PYTHONPATH}")
set(_spt_pythonpath "")
set(SPT_PVPYTHON "")
if (NOT EXISTS "${_spt_pv_python}/paraview/simple.py")
  if (EXISTS "${SPT_PARAVIEW_PYTHON_ROOT}${_spt_pv_python}/paraview/simple.py")
    set(_spt_pythonpath "PYTHONPATH=${SPT_PARAVIEW_PYTHON_ROOT}${_spt_pv_python}")
    set(SPT_PVPYTHON "${SPT_PARAVIEW_PYTHON_ROOT}/usr/bin/pvpython")
  else ()
    message(FATAL_ERROR "ParaView's Python modules are neither in ${_spt_pv_python} nor in "
      "${SPT_PARAVIEW_PYTHON_ROOT}${_spt_pv_python}: install python3-paraview or unpack it "
      "there (scripts/test-paraview does), or configure with -DBUILD_TESTING=OFF.")
  endif ()
else ()
  find_program(SPT_PVPYTHON NAMES pvpython)
endif ()

set(_spt_scripts "${CMAKE_CURRENT_SOURCE_DIR}/Python")
set(_spt_plugin "$<TARGET_FILE:StochasticTetra>")
set(_spt_out "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
set(_spt_env ${_spt_pythonpath} "SPT_DATA_DIR=${SPT_DATA_DIR}")
# An OpenGL error or a VTK error fails a test even where the image survives it
# (a failed depth blit, for one, leaves a plausible image).
set(_spt_fail_output "OpenGL errors detected" "ERR\\|" "Nothing is drawn")

# LoadPlugin in pvpython.
if (SPT_PVPYTHON)
  add_test(NAME ParaView.LoadPlugin.pvpython
    COMMAND "${SPT_PVPYTHON}" "${_spt_scripts}/TestLoadPlugin.py"
      --plugin "${_spt_plugin}" --data-dir "${SPT_DATA_DIR}" --output-dir "${_spt_out}/load")
  set_tests_properties(ParaView.LoadPlugin.pvpython PROPERTIES
    ENVIRONMENT "${_spt_env}" LABELS paraview TIMEOUT 300
    FAIL_REGULAR_EXPRESSION "${_spt_fail_output}")
  # The property panel: labels, domains, defaults and documentation of the
  # mapper's settings, read from the proxy's XML.
  add_test(NAME ParaView.PropertyPanel.pvpython
    COMMAND "${SPT_PVPYTHON}" "${_spt_scripts}/TestPropertyPanel.py"
      --plugin "${_spt_plugin}" --data-dir "${SPT_DATA_DIR}" --output-dir "${_spt_out}/panel")
  set_tests_properties(ParaView.PropertyPanel.pvpython PROPERTIES
    ENVIRONMENT "${_spt_env}" LABELS paraview TIMEOUT 300
    FAIL_REGULAR_EXPRESSION "${_spt_fail_output}")
else ()
  spt_add_missing_test(ParaView.Missing.pvpython
    "pvpython (package python3-paraview), for ParaView.LoadPlugin and ParaView.PropertyPanel"
    SPT_SKIP_PVPYTHON)
endif ()

# LoadPlugin in pvbatch; the baselines; its seed-1 and seed-2 images are the
# serial reference of the parallel test.
add_test(NAME ParaView.StochasticVolume
  COMMAND "${SPT_PVBATCH}" "${_spt_scripts}/TestStochasticVolume.py"
    --plugin "${_spt_plugin}" --data-dir "${SPT_DATA_DIR}" --output-dir "${_spt_out}/serial")
set_tests_properties(ParaView.StochasticVolume PROPERTIES
  ENVIRONMENT "${_spt_env}" LABELS paraview TIMEOUT 600
  FAIL_REGULAR_EXPRESSION "${_spt_fail_output}"
  FIXTURES_SETUP SPTParaViewSerialImages)

# A Stochastic Volume (and an Exact Volume) with a Contour at Opacity 0.4 under
# ParaView's default depth peeling (for volumes too): the image of the view
# without depth peeling for volumes (docs/depth-peeling.md).
add_test(NAME ParaView.DepthPeeling
  COMMAND "${SPT_PVBATCH}" "${_spt_scripts}/TestStochasticDepthPeeling.py"
    --plugin "${_spt_plugin}" --data-dir "${SPT_DATA_DIR}" --output-dir "${_spt_out}/peeling")
set_tests_properties(ParaView.DepthPeeling PROPERTIES
  ENVIRONMENT "${_spt_env}" LABELS "paraview;gl" TIMEOUT 600
  PASS_REGULAR_EXPRESSION "TestStochasticDepthPeeling: all checks passed"
  FAIL_REGULAR_EXPRESSION "FAIL: ;${_spt_fail_output}")

# A Contour at Opacity 0.4 drawn in the Stochastic Volume's buffer, against the
# exact reference of Examples/Scenes/bluntfin-isosurface.json; its negative
# controls; visibility, opacity, representation and second-volume toggles
# (ParaView/docs/translucent-surfaces.md).
add_test(NAME ParaView.TranslucentSurfaces
  COMMAND "${SPT_PVBATCH}" "${_spt_scripts}/TestStochasticTranslucentSurfaces.py"
    --plugin "${_spt_plugin}" --data-dir "${SPT_DATA_DIR}" --output-dir "${_spt_out}/translucent")
set_tests_properties(ParaView.TranslucentSurfaces PROPERTIES
  ENVIRONMENT "${_spt_env}" LABELS "paraview;gl;slow;statistical" TIMEOUT 600
  PASS_REGULAR_EXPRESSION "TestStochasticTranslucentSurfaces: all checks passed"
  FAIL_REGULAR_EXPRESSION "FAIL: ;${_spt_fail_output}")

# Shade and the lighting coefficients: the Stochastic Volume against the exact
# reference of Examples/Scenes/bluntfin-shaded.json within the noise, Shade
# off as its negative control, and the Exact Volume (CPU) to 2/255.
add_test(NAME ParaView.StochasticShading
  COMMAND "${SPT_PVBATCH}" "${_spt_scripts}/TestShadedVolume.py"
    --plugin "${_spt_plugin}" --data-dir "${SPT_DATA_DIR}" --output-dir "${_spt_out}/shading")
set_tests_properties(ParaView.StochasticShading PROPERTIES
  ENVIRONMENT "${_spt_env}" LABELS "paraview;gl;statistical" TIMEOUT 600
  PASS_REGULAR_EXPRESSION "TestShadedVolume: all checks passed"
  FAIL_REGULAR_EXPRESSION "FAIL: ;${_spt_fail_output}")

# Two MPI ranks on this machine (shared memory, the launcher on the loopback
# interface only); the plugin loaded from PV_PLUGIN_PATH on every rank.
if (NOT MPIEXEC_EXECUTABLE)
  find_program(MPIEXEC_EXECUTABLE NAMES mpiexec mpirun REQUIRED)
endif ()
if (NOT MPIEXEC_NUMPROC_FLAG)
  set(MPIEXEC_NUMPROC_FLAG -np)
endif ()
execute_process(COMMAND "${MPIEXEC_EXECUTABLE}" --version
  OUTPUT_VARIABLE _spt_mpi_version ERROR_QUIET)
set(_spt_mpi_flags)
set(_spt_mpi_env)
if (_spt_mpi_version MATCHES "Open MPI|OpenRTE")
  # As root (containers, CI) Open MPI needs --allow-run-as-root; 2 ranks may
  # exceed the cores it counts.
  set(_spt_mpi_flags --allow-run-as-root --oversubscribe)
  set(_spt_mpi_env OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none
    OMPI_MCA_oob_tcp_if_include=lo)
endif ()
get_filename_component(_spt_plugin_dir "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/StochasticTetra" ABSOLUTE)
add_test(NAME ParaView.StochasticParallel
  COMMAND "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} 2 ${_spt_mpi_flags}
    "${SPT_PVBATCH}" --mpi "${_spt_scripts}/TestStochasticParallel.py"
    --data-dir "${SPT_DATA_DIR}" --reference-dir "${_spt_out}/serial"
    --output-dir "${_spt_out}/parallel")
set_tests_properties(ParaView.StochasticParallel PROPERTIES
  ENVIRONMENT "${_spt_env};PV_PLUGIN_PATH=${_spt_plugin_dir};${_spt_mpi_env}"
  LABELS paraview TIMEOUT 600
  FAIL_REGULAR_EXPRESSION "${_spt_fail_output}"
  FIXTURES_REQUIRED SPTParaViewSerialImages)

# The GUI as users run it: the paraview executable, the plugin from
# PV_PLUGIN_PATH, a Python script (--script; Python comes from
# python3-paraview, installed or unpacked) that opens bluntfin, switches it to
# Stochastic Volume, saves a screenshot and compares it with the pvbatch
# baseline. The GUI exits 0 whatever the script does, so the script's own
# verdict decides (ParaView/docs/testing.md).
find_program(SPT_PARAVIEW_GUI NAMES paraview)
if (SPT_PARAVIEW_GUI)
  add_test(NAME ParaView.GUISmoke
    COMMAND "${SPT_PARAVIEW_GUI}" --dr "--script=${_spt_scripts}/TestGUISmoke.py" --exit)
  set_tests_properties(ParaView.GUISmoke PROPERTIES
    ENVIRONMENT "${_spt_env};PV_PLUGIN_PATH=${_spt_plugin_dir};SPT_GUI_SCRIPT_DIR=${_spt_scripts};SPT_GUI_OUTPUT_DIR=${_spt_out}/gui;SPT_GUI_BASELINE=${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline/StochasticVolumeBluntfin.png"
    LABELS paraview TIMEOUT 300
    PASS_REGULAR_EXPRESSION "TestGUISmoke: all checks passed"
    FAIL_REGULAR_EXPRESSION "FAIL: ;${_spt_fail_output}")
else ()
  message(WARNING "paraview (the GUI) not found: ParaView.GUISmoke is not added.")
  spt_add_missing_test(ParaView.Missing.paraview-gui
    "paraview (the GUI, package paraview), for ParaView.GUISmoke" SPT_SKIP_PARAVIEW_GUI)
endif ()

# ParaView's default colour map (not RGB) and a step in opacity, through both
# representations: no warning, and a clamped opacity is seen by the same capture.
add_test(NAME ParaView.DefaultColorMap
  COMMAND "${SPT_PVBATCH}" "${_spt_scripts}/TestDefaultColorMap.py"
    --plugin "${_spt_plugin}" --data-dir "${SPT_DATA_DIR}" --output-dir "${_spt_out}/colormap")
set_tests_properties(ParaView.DefaultColorMap PROPERTIES
  ENVIRONMENT "${_spt_env}" LABELS paraview TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "${_spt_fail_output}")

# "Exact Volume (CPU)": serially (its baseline; it leaves the serial image),
# then on two ranks against that image (exact up to 8-bit compositing).
add_test(NAME ParaView.ExactVolume
  COMMAND "${SPT_PVBATCH}" "${_spt_scripts}/TestExactVolume.py"
    --plugin "${_spt_plugin}" --data-dir "${SPT_DATA_DIR}" --output-dir "${_spt_out}/exact")
set_tests_properties(ParaView.ExactVolume PROPERTIES
  ENVIRONMENT "${_spt_env}" LABELS paraview TIMEOUT 600
  FAIL_REGULAR_EXPRESSION "${_spt_fail_output}"
  FIXTURES_SETUP SPTParaViewExactImage)
add_test(NAME ParaView.ExactParallel
  COMMAND "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} 2 ${_spt_mpi_flags}
    "${SPT_PVBATCH}" --mpi "${_spt_scripts}/TestExactVolume.py"
    --data-dir "${SPT_DATA_DIR}" --reference-dir "${_spt_out}/exact"
    --output-dir "${_spt_out}/exact-parallel")
set_tests_properties(ParaView.ExactParallel PROPERTIES
  ENVIRONMENT "${_spt_env};PV_PLUGIN_PATH=${_spt_plugin_dir};${_spt_mpi_env}"
  LABELS paraview TIMEOUT 600
  FAIL_REGULAR_EXPRESSION "${_spt_fail_output}"
  FIXTURES_REQUIRED SPTParaViewExactImage)

# Depth compositing (docs/depth-compositing.md): sub-domains kept as they are, on 2 and 3
# ranks (3 on 2 cores: oversubscribed), small images (96 x 96, LR 16) to keep
# the suite's time. Each run renders its own serial images (all cells on rank 0).
# The negative control, the same slabs failing in the ordered mode, is
# ParaView.StochasticParallel's (the same check, t.agreement); the case
# "slabs-ordered" repeats it here when run by hand.
foreach (_spt_np_cases IN ITEMS "2:96:slabs,two-volumes"
                                "3:64:modulo-all,empty-rank")
  string(REPLACE ":" ";" _spt_np_cases "${_spt_np_cases}")
  list(GET _spt_np_cases 0 _spt_np)
  list(GET _spt_np_cases 1 _spt_size)
  list(GET _spt_np_cases 2 _spt_cases)
  add_test(NAME ParaView.DepthCompositing.np${_spt_np}
    COMMAND "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} ${_spt_np} ${_spt_mpi_flags}
      "${SPT_PVBATCH}" --mpi "${_spt_scripts}/TestStochasticDepthCompositing.py"
      --data-dir "${SPT_DATA_DIR}" --cases "${_spt_cases}" --size ${_spt_size}
      --output-dir "${_spt_out}/depth-np${_spt_np}")
  set_tests_properties(ParaView.DepthCompositing.np${_spt_np} PROPERTIES
    ENVIRONMENT "${_spt_env};PV_PLUGIN_PATH=${_spt_plugin_dir};${_spt_mpi_env}"
    LABELS paraview TIMEOUT 600
    FAIL_REGULAR_EXPRESSION "${_spt_fail_output}")
endforeach ()

# A translucent Contour taken by a Stochastic Volume on 2 ranks, cells and
# surface pieces on both: depth compositing against the exact reference, a
# control with rank 1's pieces dropped, ordered compositing measured, and
# under ordered compositing of overlapping partitions the check failing and
# the representation's warning (ParaView/docs/translucent-surfaces.md).
add_test(NAME ParaView.TranslucentParallel
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/expect-output.sh"
    "the ranks' partitions overlap"
    "TestStochasticTranslucentParallel: all checks passed"
    --
    "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} 2 ${_spt_mpi_flags}
      "${SPT_PVBATCH}" --mpi "${_spt_scripts}/TestStochasticTranslucentParallel.py"
      --data-dir "${SPT_DATA_DIR}" --output-dir "${_spt_out}/translucent-parallel")
set_tests_properties(ParaView.TranslucentParallel PROPERTIES
  ENVIRONMENT "${_spt_env};PV_PLUGIN_PATH=${_spt_plugin_dir};${_spt_mpi_env}"
  LABELS "paraview;gl;slow;statistical" TIMEOUT 600
  FAIL_REGULAR_EXPRESSION "FAIL: ;${_spt_fail_output}")

# A rank that cannot render (no colour array): the error on every rank, no
# volume, no hang (the timeout would catch one). The driver requires the
# error in the output and the script's own checks.
add_test(NAME ParaView.DepthCompositing.RankFails
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/expect-output.sh"
    "holds cells but cannot render them"
    "TestStochasticDepthCompositing: all checks passed"
    --
    "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} 2 ${_spt_mpi_flags}
      "${SPT_PVBATCH}" --mpi "${_spt_scripts}/TestStochasticDepthCompositing.py"
      --data-dir "${SPT_DATA_DIR}" --cases rank-fails
      --output-dir "${_spt_out}/depth-fails")
set_tests_properties(ParaView.DepthCompositing.RankFails PROPERTIES
  ENVIRONMENT "${_spt_env};PV_PLUGIN_PATH=${_spt_plugin_dir};${_spt_mpi_env}"
  LABELS paraview TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "OpenGL errors detected")

# Client-server with depth compositing: pvserver on 2 ranks, a pvpython client over the
# loopback interface, depth compositing on the server's ranks.
find_program(SPT_PVSERVER NAMES pvserver)
if (SPT_PVPYTHON AND SPT_PVSERVER)
  string(REPLACE ";" " " _spt_mpi_flags_string "${_spt_mpi_flags}")
  add_test(NAME ParaView.DepthCompositing.ClientServer
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run-client-server.sh" 2 "${MPIEXEC_EXECUTABLE}"
      "${SPT_PVSERVER}" "${SPT_PVPYTHON}" "${_spt_scripts}/TestStochasticDepthCompositing.py"
      --plugin "${_spt_plugin}" --data-dir "${SPT_DATA_DIR}" --cases enclosed --size 64
      --output-dir "${_spt_out}/depth-client-server")
  set_tests_properties(ParaView.DepthCompositing.ClientServer PROPERTIES
    ENVIRONMENT "${_spt_env};SPT_MPI_FLAGS=${_spt_mpi_flags_string};${_spt_mpi_env}"
    LABELS paraview TIMEOUT 600
    FAIL_REGULAR_EXPRESSION "${_spt_fail_output}")
endif ()
if (NOT SPT_PVSERVER)
  spt_add_missing_test(ParaView.Missing.pvserver
    "pvserver (package paraview), for ParaView.DepthCompositing.ClientServer" SPT_SKIP_PVSERVER)
endif ()

# scripts/test-paraview runs ctest with --parallel: a test of N MPI ranks
# (or a server of N ranks and its client) holds N of its slots, so on two
# cores it runs alone, and the one-process tests (pvpython, pvbatch, the GUI)
# share the cores two at a time.
foreach (_spt_mpi_case IN ITEMS "ParaView.StochasticParallel|2" "ParaView.ExactParallel|2"
    "ParaView.DepthCompositing.np2|2" "ParaView.DepthCompositing.np3|3" "ParaView.TranslucentParallel|2"
    "ParaView.DepthCompositing.RankFails|2" "ParaView.DepthCompositing.ClientServer|3")
  string(REPLACE "|" ";" _spt_mpi_case "${_spt_mpi_case}")
  list(GET _spt_mpi_case 0 _spt_test)
  list(GET _spt_mpi_case 1 _spt_ranks)
  if (TEST "${_spt_test}")
    set_tests_properties("${_spt_test}" PROPERTIES PROCESSORS ${_spt_ranks})
  endif ()
endforeach ()

# Tiers (fast, slow, statistical, gl, paraview): cmake/SPTTestTiers.cmake.
spt_label_tests(paraview)
