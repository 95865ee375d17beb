include(GoogleTest)
add_subdirectory(support)
add_subdirectory(common)
add_subdirectory(raster)
add_subdirectory(raytrace)
add_subdirectory(comparison)
add_subdirectory(suite)
add_subdirectory(app)
add_subdirectory(bench)
# The Python module (python/module.cpp), by Debian's pytest, against the CLI.
add_test(NAME Python.Module COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(Python.Module PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;DUORENDER_CLI=$<TARGET_FILE:duorender>;PYTHONDONTWRITEBYTECODE=1"
  TIMEOUT 300)
