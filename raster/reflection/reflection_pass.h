#pragma once
// The reflection passes (raster/reflection/reflection_options.h): their GL
// programs and draws. Each writes into one RGBA32F target at the G-buffer's
// size, rgb = the radiance a mirror pixel sends back via its mirror
// (reflectance × L along the reflected ray), 0 where no mirror is.
//
//   apply_environment: L = the environment, analytically (reflection_apply_fs.glsl).
//   apply_cube:        L = a cube map by the reflected direction, optionally
//                      parallax corrected against a proxy box.
//   capture_cube:      the scene rendered into a cube from a probe: the
//                      environment, then the forward shading of
//                      reflection_forward_fs.glsl (unshadowed; other mirrors
//                      show the environment along their reflected ray).
//   planar:            for one planar mirror, its pixels marked in the stencil
//                      (with the environment along the reflected ray beneath),
//                      then the scene reflected about its plane, clipped to the
//                      plane's front and drawn only where the stencil is set
//                      (the mirrored-object method; Kilgard, "Improving Shadows
//                      and Reflections via the Stencil Buffer", NVIDIA 1999).
#include <optional>

#include "common/scene/scene.h"
#include "raster/gl/program.h"
#include "raster/passes/gbuffer_pass.h"
#include "raster/reflection/env_cube.h"
#include "raster/reflection/mirror_geometry.h"
#include "raster/scene_gpu.h"

namespace duo::raster {

struct Reflection {
  int width = 0, height = 0;
  gl::Texture radiance;       // RGBA32F, rgb W/(m²·sr); 0 off mirrors
  gl::Texture depth_stencil;  // DEPTH32F_STENCIL8: the planar draws' depth and marks
  gl::Framebuffer framebuffer;
};

struct CubeLookup {
  GLuint cube = 0;     // GL_TEXTURE_CUBE_MAP, world axes
  glm::vec3 probe{0};  // where it was captured, world units
  std::optional<Bounds3> parallax_box;  // set: correct lookups against this box
};

class ReflectionPass {
 public:
  ReflectionPass();  // compiles the programs; checks the texture-unit limit
  // A zeroed target (with depth-stencil) at the G-buffer's size.
  Reflection begin(const GBuffer& gbuffer) const;
  // object_id 0: every mirror pixel; else that mesh's only.
  void apply_environment(const GBuffer& gbuffer, const Scene& scene, Reflection& out, std::uint32_t object_id) const;
  void apply_cube(const GBuffer& gbuffer, const Scene& scene, const CubeLookup& cube, Reflection& out,
                  std::uint32_t object_id) const;
  // `size` texels per face edge; throws InputError naming reflection.resolution beyond GL_MAX_CUBE_MAP_TEXTURE_SIZE.
  // own_object: the mirror the cube is for, left out of it (0: none).
  gl::Texture capture_cube(const GpuScene& gpu, const Scene& scene, glm::vec3 probe, int size,
                           std::uint32_t own_object) const;
  void planar(const GpuScene& gpu, const GBuffer& gbuffer, const Scene& scene, const Mirror& mirror,
              Reflection& out) const;

 private:
  // The forward program's lights, ambient and (for metallic-roughness
  // surfaces) the DFG table on DUO_UNIT_DFG.
  void set_shading(const Scene& scene, const gl::Program& program) const;
  // The forward program for the scene: with its texture maps' lookups when it has any (built on first use).
  const gl::Program& forward(const GpuScene& gpu) const;
  void draw_apply() const;  // the apply program over the bound target, then every unit and the target unbound
  gl::Program apply_, forward_, sky_;
  mutable gl::Program forward_mapped_;
  mutable gl::Texture dfg_;
  gl::VertexArray no_vertices_;
};

// The cube as a GL_TEXTURE_CUBE_MAP (RGB32F, bilinear, no mipmaps).
gl::Texture upload_cube(const CubeImage& cube);
// Throws InputError naming reflection.resolution when `size` exceeds GL_MAX_CUBE_MAP_TEXTURE_SIZE.
void require_cube_size(int size);

}  // namespace duo::raster
