cmake_minimum_required(VERSION 3.25)
project(duorender VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# Position-independent code throughout: the static libraries are linked into
# the Python module (a shared object) as well as the executables.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# A clang build of `common` and the libFuzzer targets only (tests/fuzz, run by scripts/fuzz).
option(DUO_FUZZ "Build only common and the libFuzzer targets in tests/fuzz (needs clang)" OFF)
add_compile_options(-Wall -Wextra)
# GCC 12 warns -Wrestrict on plain std::string concatenation inlined from
# char_traits (a false positive, GCC bug 105329): silenced so real warnings show.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(ZLIB REQUIRED)
# The Python module is built for Debian's python3, whose packages
# (python3-numpy, python3-pytest) scripts/install-deps installs, not for
# another python3 that may come first on PATH.
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3)
endif()
find_package(pybind11 REQUIRED)

include(cmake/EmbedGlsl.cmake)

add_subdirectory(common)
if(DUO_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(raster)
add_subdirectory(raytrace)
add_subdirectory(suite)
add_subdirectory(serve)
add_subdirectory(app)
add_subdirectory(bench)
add_subdirectory(python)

enable_testing()
add_subdirectory(tests)
