# The Python package works from the build tree (the install test checks the
# installed one with the same script).
add_test(NAME Python.ImportFromBuildTree
  COMMAND "${SPT_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestImport.py")
set_tests_properties(Python.ImportFromBuildTree PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SPT_PYTHON_DESTINATION}"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:;SPT_RENDER_WINDOW=unset:")

# Headless Python (docs/headless.md): with DISPLAY unset and
# nothing preloaded, the mapper renders spx through `import vtkspt` and a
# plain vtkRenderWindow and the factory's window, against the C++ baseline
# of TestStochasticSPX; the ensemble is read into numpy.
set(_spt_python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/${SPT_PYTHON_DESTINATION}"
  "SPT_DATA_DIR=${SPT_DATA_DIR}")
add_test(NAME Python.HeadlessMapper
  COMMAND "${SPT_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestHeadlessMapper.py"
    "${CMAKE_SOURCE_DIR}/Examples/Scenes/spx.json"
    "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline/TestStochasticSPX.png"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/Python")
set_tests_properties(Python.HeadlessMapper PROPERTIES
  ENVIRONMENT "${_spt_python_env}"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:;SPT_RENDER_WINDOW=unset:"
  FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|;Segmentation"
  TIMEOUT 300)

# The same through the EGL window (Mesa's llvmpipe here: the same baseline).
add_test(NAME Python.HeadlessMapperEGL
  COMMAND "${SPT_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestHeadlessMapper.py"
    "${CMAKE_SOURCE_DIR}/Examples/Scenes/spx.json"
    "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline/TestStochasticSPX.png"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/PythonEGL")
set_tests_properties(Python.HeadlessMapperEGL PROPERTIES
  ENVIRONMENT "${_spt_python_env};SPT_RENDER_WINDOW=egl"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:"
  FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|;Segmentation"
  LABELS "gl"
  TIMEOUT 300)

# Orders and conditions that cannot give a GL context: clear errors, no crash
# (each case in its own interpreter; the VTK errors are expected there).
add_test(NAME Python.HeadlessErrors
  COMMAND "${SPT_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestHeadlessErrors.py")
set_tests_properties(Python.HeadlessErrors PROPERTIES
  ENVIRONMENT "${_spt_python_env}"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:;SPT_RENDER_WINDOW=unset:"
  TIMEOUT 300)

# The Python example, run as a user runs it (docs/python.md).
add_test(NAME Python.ExampleRenderVolume
  COMMAND "${SPT_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestExampleRenderVolume.py"
    "${CMAKE_SOURCE_DIR}/Examples/Python/render_volume.py" "${SPT_DATA_DIR}/spx.vtu"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/Python")
set_tests_properties(Python.ExampleRenderVolume PROPERTIES
  ENVIRONMENT "${_spt_python_env}"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:;SPT_RENDER_WINDOW=unset:"
  FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|;Segmentation"
  TIMEOUT 300)

# The ParaView panel's domains and defaults are the mapper's (no ParaView needed).
add_test(NAME Python.ParaViewDomains
  COMMAND "${SPT_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestParaViewDomains.py"
    "${CMAKE_SOURCE_DIR}/ParaView/Views/StochasticTetra.xml")
set_tests_properties(Python.ParaViewDomains PROPERTIES
  ENVIRONMENT "${_spt_python_env}"
  FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|")

# The mapper keeps drawing after its window is resized.
add_test(NAME Python.MapperResize
  COMMAND "${SPT_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestMapperResize.py"
    "${CMAKE_SOURCE_DIR}/Examples/Scenes/spx.json")
set_tests_properties(Python.MapperResize PROPERTIES
  ENVIRONMENT "${_spt_python_env}"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:;SPT_RENDER_WINDOW=unset:"
  FAIL_REGULAR_EXPRESSION "(\n|^)ERROR;ERR\\|;Segmentation")

# Tiers (fast, slow, statistical, gl): cmake/SPTTestTiers.cmake.
spt_label_tests()
