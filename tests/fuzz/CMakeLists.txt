# libFuzzer targets for the loaders of untrusted input (issue 10): the scene
# JSON, OBJ and glTF import, and the image reader. Configured only with
# -DDUO_FUZZ=ON and clang (scripts/fuzz); such a build holds the loaders and
# these four targets, nothing that needs a GL context or Embree.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DUO_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()

# The loaders under test, compiled again from `common`'s own source list: its
# scene/, image/ and util/ files, instrumented for coverage and checked by ASan
# and UBSan (UB aborts, so the fuzzer keeps the input that caused it). The rest
# of `common` is not needed, and clang 14 cannot build all of it
# (shading/shading.cpp uses C++20 parenthesised aggregate initialisation, which
# clang has only from version 16), so `common` itself is left out of this build.
set(duo_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
set(duo_fuzz_compile ${duo_fuzz_sanitizers} -fsanitize=fuzzer-no-link -fno-omit-frame-pointer -g)
get_target_property(loader_sources common SOURCES)
list(FILTER loader_sources INCLUDE REGEX "^(scene|image|util)/")
list(TRANSFORM loader_sources PREPEND ${PROJECT_SOURCE_DIR}/common/)
get_target_property(loader_libraries common LINK_LIBRARIES)
add_library(duo_fuzz_loaders STATIC ${loader_sources})
target_include_directories(duo_fuzz_loaders PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(duo_fuzz_loaders PUBLIC ${loader_libraries})
target_compile_options(duo_fuzz_loaders PRIVATE ${duo_fuzz_compile})
set_target_properties(common PROPERTIES EXCLUDE_FROM_ALL TRUE)

foreach(target fuzz_scene fuzz_obj fuzz_gltf fuzz_image)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE ${duo_fuzz_compile})
  target_link_options(${target} PRIVATE ${duo_fuzz_sanitizers} -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE duo_fuzz_loaders)
endforeach()
# The scene target's source directory holds copies of these seeds (fuzz_scene.cpp).
target_compile_definitions(fuzz_scene PRIVATE DUO_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
