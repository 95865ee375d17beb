# The rasterizer backend: headless OpenGL 4.5 core through EGL (libglvnd, no
# GLX/X11, no loader), deferred shading, one shadow map per light with the
# configurable biases, formats and filters of raster/shadow/shadow_options.h.
# Shadow filters: one .cpp and one .glsl each in shadow/filters/, registered in
# shadow/filters/shadow_filters.cpp; shadow techniques one .cpp each in
# shadow/techniques/, registered in shadow_techniques.cpp. Both are found
# here, so a new one needs no line in this file.
file(GLOB DUO_SHADOW_FILTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shadow/filters/*.cpp)
file(GLOB DUO_SHADOW_TECHNIQUE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shadow/techniques/*.cpp)
file(GLOB DUO_SHADOW_FILTER_GLSL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shadow/filters/*.glsl)
add_library(raster STATIC
  gl/debug.cpp
  gl/egl_context.cpp
  gl/framebuffer.cpp
  gl/program.cpp
  gl/target_cache.cpp
  gl/timer.cpp
  passes/gbuffer_pass.cpp
  passes/lighting_pass.cpp
  passes/moment_pass.cpp
  passes/planar_pass.cpp
  passes/readback.cpp
  passes/resolve_pass.cpp
  passes/shadow_pass.cpp
  shadow/cascades.cpp
  shadow/light_view.cpp
  shadow/shadow_options.cpp
  shadow/shadow_presets.cpp
  shadow/vsm_options.cpp
  ${DUO_SHADOW_FILTER_SOURCES}
  ${DUO_SHADOW_TECHNIQUE_SOURCES}
  camera_depth.cpp
  frustum_fit.cpp
  render_device.cpp
  scene_gpu.cpp
  uploaded_scene.cpp
  material_maps.cpp
  supersampling_options.cpp
  ao/ao_options.cpp
  ao/ao_techniques.cpp
  ao/baked_ao_technique.cpp
  ao/screen_space_ao_technique.cpp
  ao/baked_ao.cpp
  ao/baked_ao_directions.cpp
  ao/baked_ao_export.cpp
  ao/baked_ao_options.cpp
  ao/lightmap_atlas.cpp
  reflection/env_cube.cpp
  ibl/ibl_options.cpp
  ibl/ibl_techniques.cpp
  ibl/mean_ibl.cpp
  ibl/split_sum_ibl.cpp
  ibl/dfg_texture.cpp
  ibl/prefiltered_environment.cpp
  reflection/mirror_geometry.cpp
  reflection/reflection_frame.cpp
  reflection/reflection_options.cpp
  reflection/reflection_techniques.cpp
  reflection/environment_reflection.cpp
  reflection/cube_static_reflection.cpp
  reflection/cube_dynamic_reflection.cpp
  reflection/planar_reflection.cpp
  reflection/reflection_pass.cpp
  ao/screen_space_ao.cpp
  ao/screen_space_ao_pass.cpp
  frame_graph.cpp
  frame_passes.cpp
  raster_renderer.cpp
  raster_settings.cpp
)
target_include_directories(raster PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(raster PUBLIC common PRIVATE OpenGL::OpenGL OpenGL::EGL)

# Shaders are compiled into the library (one duo::glsl::<stem> per file, in the
# generated header raster_shaders.h), the shading contract among them, so the
# lighting pass evaluates exactly the formulas the ray tracer does.
duo_embed_glsl(raster raster_shaders
  ${PROJECT_SOURCE_DIR}/common/shading/shading.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/raster_shared.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/fullscreen_vs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/gbuffer_vs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/gbuffer_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/gbuffer_outputs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/gbuffer_unpack_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/shadow_vs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/shadow_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/shadow_slope_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/shadow_shared.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/shadow_map.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/shadow_receiver.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/shadow_disk.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/shadow_cascade.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/moments_shared.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/moments_vs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/moments_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/moments_blur_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/shadow_vsm.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/moment_lookup.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/planar_vs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/planar_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/reflection_shared.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/reflection_environment.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/reflection_apply_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/reflection_forward_vs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/reflection_forward_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/reflection_sky_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/lighting_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/materials.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/material_maps.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/resolve_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ao_bake_shared.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ao_bake_depth_vs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ao_bake_depth_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ao_bake_vertex_vs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ao_bake_vertex_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ao_bake_lightmap_vs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ao_bake_lightmap_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ao_bake_dilate_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ao_bake_apply_vs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ao_bake_apply_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/screen_space_ao_shared.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ao_noise.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ssao_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/gtao_fs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ao_blur_fs.glsl
  ${DUO_SHADOW_FILTER_GLSL}
)
