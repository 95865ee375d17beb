# The ray-tracing backend: Embree 3 for intersection, oneTBB for the tile loop.
add_library(raytrace STATIC
  embree/device.cpp
  embree/scene_build.cpp
  integrators/registry.cpp
  integrators/whitted.cpp
  integrators/ao.cpp
  integrators/path.cpp
  lights.cpp
  environment_light.cpp
  bsdf.cpp
  sampling/distribution.cpp
  surface.cpp
  render_loop.cpp
  tile_render.cpp
  raytrace_renderer.cpp
)
target_include_directories(raytrace PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(raytrace PUBLIC common PRIVATE embree TBB::tbb)
