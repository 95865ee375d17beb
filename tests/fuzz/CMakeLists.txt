# libFuzzer targets for the loaders of untrusted input (issue 10): the scene
# JSON, OBJ and glTF import, and the image reader. Configured only with
# -DDUO_FUZZ=ON and clang (scripts/fuzz); such a build holds the loaders and
# these four targets, nothing that needs a GL context or Embree.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DUO_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()

# The loaders under test, compiled again from the source lists of `common`'s
# lower layers: its scene/, image/ and util/ files, instrumented for coverage and checked by ASan
# and UBSan (UB aborts, so the fuzzer keeps the input that caused it). The rest
# of `common` is not needed, and clang 14 cannot build all of it
# (shading/shading.cpp uses C++20 parenthesised aggregate initialisation, which
# clang has only from version 16), so `common` itself is left out of this build.
set(duo_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
set(duo_fuzz_compile ${duo_fuzz_sanitizers} -fsanitize=fuzzer-no-link -fno-omit-frame-pointer -g)
set(loader_sources "")
set(loader_libraries "")
foreach(layer common_util common_image common_scene)
  get_target_property(layer_sources ${layer} SOURCES)
  get_target_property(layer_libraries ${layer} LINK_LIBRARIES)
  list(APPEND loader_sources ${layer_sources})
  list(APPEND loader_libraries ${layer_libraries})
endforeach()
list(FILTER loader_sources INCLUDE REGEX "^(scene|image|util)/")
list(TRANSFORM loader_sources PREPEND ${PROJECT_SOURCE_DIR}/common/)
list(FILTER loader_libraries EXCLUDE REGEX "^common_")
list(REMOVE_DUPLICATES loader_libraries)
add_library(duo_fuzz_loaders STATIC ${loader_sources})
target_include_directories(duo_fuzz_loaders PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(duo_fuzz_loaders PUBLIC ${loader_libraries})
target_compile_options(duo_fuzz_loaders PRIVATE ${duo_fuzz_compile})
set_target_properties(common_util common_image common_scene common_render common_metrics common_report
                      PROPERTIES EXCLUDE_FROM_ALL TRUE)

foreach(target fuzz_scene fuzz_obj fuzz_gltf fuzz_image)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE ${duo_fuzz_compile})
  target_link_options(${target} PRIVATE ${duo_fuzz_sanitizers} -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE duo_fuzz_loaders)
endforeach()
# The scene target's source directory holds copies of these seeds (fuzz_scene.cpp).
target_compile_definitions(fuzz_scene PRIVATE DUO_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
