# The Python module `duorender` (pybind11), built into build/python: with
# PYTHONPATH=build/python, `import duorender` (python/module.cpp), for the
# python3 the top-level CMakeLists.txt picks (Debian's).
add_library(duorender_python MODULE module.cpp channel_views.cpp)
target_link_libraries(duorender_python PRIVATE pybind11::module common raster raytrace suite)
target_compile_definitions(duorender_python PRIVATE DUO_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
set_target_properties(duorender_python PROPERTIES OUTPUT_NAME duorender PREFIX "" SUFFIX "${PYTHON_MODULE_EXTENSION}"
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python CXX_VISIBILITY_PRESET hidden)
# `cmake --install build` puts it where Debian's python3 finds modules of
# its prefix (/usr/local/lib/python3.11/dist-packages by default).
install(TARGETS duorender_python LIBRARY DESTINATION lib/python${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}/dist-packages)
