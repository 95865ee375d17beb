# `duorender serve`: the interactive explorer (serve/explorer.h) and its HTTP
# server (serve/server.h, Debian's cpp-httplib), with the page embedded at build time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(serve STATIC explorer.cpp server.cpp)
target_include_directories(serve PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(serve PUBLIC suite common raster raytrace PRIVATE PkgConfig::HTTPLIB)
target_compile_definitions(serve PRIVATE DUO_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
duo_embed_glsl(serve explorer_page ${CMAKE_CURRENT_SOURCE_DIR}/explorer.html)
