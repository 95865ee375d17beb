include(GoogleTest)
add_subdirectory(common)
add_subdirectory(raster)
add_subdirectory(raytrace)
