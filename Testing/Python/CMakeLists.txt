# The Python package works from the build tree (the install test checks the
# installed one with the same script).
add_test(NAME Python.ImportFromBuildTree
  COMMAND "${SPT_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestImport.py")
set_tests_properties(Python.ImportFromBuildTree PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SPT_PYTHON_DESTINATION}")
