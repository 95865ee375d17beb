#include "raster/ao/baked_ao.h"

#include <algorithm>
#include <chrono>
#include <cstdint>

#include <glm/gtc/matrix_transform.hpp>

#include "common/util/error.h"
#include "raster/ao/baked_ao_directions.h"
#include "raster/ao/baked_ao_export.h"
#include "raster/ao/baked_ao_shared.h"
#include "raster/ao/lightmap_atlas.h"
#include "raster/gl/framebuffer.h"
#include "raster/passes/pass_scope.h"
#include "raster/shaders/shader_sources.h"

namespace duo::raster {
namespace {

using Clock = std::chrono::steady_clock;
using namespace ao_bake;

// Gutter around every lightmap chart, texels: bilinear lookups reach one
// texel past a chart's last covered centre; two leave a texel of margin.
constexpr int kLightmapPadding = 2;

struct BakeVertex {
  glm::vec3 position;  // world units
  glm::vec3 normal;    // unit
  glm::vec2 lightmap;  // atlas texels (lightmap storage; else 0)
};

// The scene's triangles as the baker draws them: the scene's own vertices
// (vertex storage: gl_VertexID is the vertex's bake point) or three corners
// per triangle with their atlas positions (lightmap storage).
struct BakeMesh {
  std::vector<BakeVertex> vertices;
  std::vector<std::uint32_t> indices;
  LightmapAtlas atlas;
  gl::Buffer vertex_buffer, index_buffer;
  gl::VertexArray vertex_array;

  void upload() {
    if (vertices.empty()) return;
    vertex_buffer = gl::create_buffer();
    index_buffer = gl::create_buffer();
    glNamedBufferStorage(vertex_buffer.get(), GLsizeiptr(vertices.size() * sizeof(BakeVertex)), vertices.data(), 0);
    glNamedBufferStorage(index_buffer.get(), GLsizeiptr(indices.size() * sizeof(std::uint32_t)), indices.data(), 0);
    vertex_array = gl::create_vertex_array();
    const GLuint vao = vertex_array.get();
    glVertexArrayVertexBuffer(vao, 0, vertex_buffer.get(), 0, sizeof(BakeVertex));
    glVertexArrayElementBuffer(vao, index_buffer.get());
    auto attribute = [&](int location, GLint size, std::size_t offset) {
      glEnableVertexArrayAttrib(vao, GLuint(location));
      glVertexArrayAttribFormat(vao, GLuint(location), size, GL_FLOAT, GL_FALSE, GLuint(offset));
      glVertexArrayAttribBinding(vao, GLuint(location), 0);
    };
    attribute(shared::DUO_ATTRIBUTE_POSITION, 3, offsetof(BakeVertex, position));
    attribute(shared::DUO_ATTRIBUTE_NORMAL, 3, offsetof(BakeVertex, normal));
    attribute(DUO_AO_BAKE_ATTRIBUTE_LIGHTMAP, 2, offsetof(BakeVertex, lightmap));
  }
  void draw_triangles() const {
    if (indices.empty()) return;
    glBindVertexArray(vertex_array.get());
    glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
  }
  void draw_points() const {
    if (vertices.empty()) return;
    glBindVertexArray(vertex_array.get());
    glDrawArrays(GL_POINTS, 0, GLsizei(vertices.size()));
    glBindVertexArray(0);
  }
};

// ao.lightmap_texels_per_unit's default: this many texels across the scene's diagonal.
constexpr float kAutoLightmapTexels = 256.0f;

LightmapAtlas lightmap_atlas(const Scene& scene, const Bounds3& bounds, const BakedAoOptions& options) {
  if (options.storage != AoStorage::Lightmap) return {};
  const float diagonal = bounds.empty() ? 1.0f : std::max(glm::length(bounds.extent()), 1e-6f);
  const float density = options.lightmap_texels_per_unit > 0.0f ? options.lightmap_texels_per_unit
                                                                 : kAutoLightmapTexels / diagonal;
  return pack_lightmap_atlas(scene.meshes, density, kLightmapPadding);
}

// `scene`'s triangles with `atlas`'s corners (lightmap storage), or its
// vertices in order (vertex storage): the bake pose's to bake, the frame's
// (the same topology, posed) to apply.
BakeMesh build_mesh(const Scene& scene, const LightmapAtlas& atlas, AoStorage storage) {
  BakeMesh mesh;
  mesh.atlas = atlas;
  std::size_t triangle = 0;
  for (const TriangleMesh& m : scene.meshes) {
    const auto base = std::uint32_t(mesh.vertices.size());
    if (storage == AoStorage::Vertex) {
      for (std::size_t i = 0; i < m.positions.size(); ++i)
        mesh.vertices.push_back({m.positions[i], glm::normalize(m.normals[i]), glm::vec2(0.0f)});
      for (glm::uvec3 t : m.triangles) mesh.indices.insert(mesh.indices.end(), {base + t.x, base + t.y, base + t.z});
      continue;
    }
    for (glm::uvec3 t : m.triangles) {
      for (int k = 0; k < 3; ++k) {
        mesh.indices.push_back(std::uint32_t(mesh.vertices.size()));
        mesh.vertices.push_back({m.positions[t[k]], glm::normalize(m.normals[t[k]]), mesh.atlas.corners[3 * triangle + std::size_t(k)]});
      }
      ++triangle;
    }
  }
  return mesh;
}

// The bake pose must be the frame's meshes moved, not remeshed: the bake's
// vertices and atlas are addressed by the frame's vertex and triangle order.
void require_same_topology(const Scene& frame, const Scene& pose) {
  bool same = frame.meshes.size() == pose.meshes.size();
  for (std::size_t i = 0; same && i < frame.meshes.size(); ++i)
    same = frame.meshes[i].positions.size() == pose.meshes[i].positions.size() &&
           frame.meshes[i].triangles.size() == pose.meshes[i].triangles.size();
  if (!same)
    throw InputError(frame.source.string() + ": a baked technique bakes at frame 0, whose meshes differ from this "
                     "frame's: an animation may move shapes, not remesh them");
}

// Every map spans the scene's bounding sphere (2% larger, and larger by the
// bias offset, so an offset point stays inside), centre `centre`, radius `radius`.
struct MapFrame {
  glm::vec3 centre{0.0f};
  float radius = 1.0f;
  float texel = 0.0f;  // world units per map texel
};

MapFrame map_frame(const Bounds3& bounds, const BakedAoOptions& options) {
  MapFrame f;
  if (bounds.empty()) return f;
  f.centre = bounds.center();
  const float r = std::max(0.5f * glm::length(bounds.extent()) * 1.02f, 1e-3f);
  f.radius = r * (1.0f + 2.0f * options.bias / float(options.map_resolution));
  f.texel = 2.0f * f.radius / float(options.map_resolution);
  return f;
}

// World → map clip space for direction d: orthographic, eye at centre + d·R
// looking back along −d, z from 0 (eye) to 1 (2R behind it), as glClipControl(ZERO_TO_ONE) keeps.
glm::mat4 map_matrix(const MapFrame& f, glm::vec3 d) {
  const glm::vec3 up = std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  const glm::mat4 view = glm::lookAtRH(f.centre + d * f.radius, f.centre, up);
  return glm::orthoRH_ZO(-f.radius, f.radius, -f.radius, f.radius, 0.0f, 2.0f * f.radius) * view;
}

gl::Program build(const char* name, std::initializer_list<gl::SourcePart> vs, std::initializer_list<gl::SourcePart> fs) {
  auto with_shared = [](std::initializer_list<gl::SourcePart> files) {
    std::vector<gl::SourcePart> parts{{"ao_bake_shared.glsl", glsl::ao_bake_shared}};
    parts.insert(parts.end(), files.begin(), files.end());
    return parts;
  };
  gl::Stage v = shader_stage(GL_VERTEX_SHADER, {}), f = shader_stage(GL_FRAGMENT_SHADER, {});
  for (const gl::SourcePart& p : with_shared(vs)) v.parts.push_back(p);
  for (const gl::SourcePart& p : with_shared(fs)) f.parts.push_back(p);
  return gl::Program::build(name, {v, f});
}

// An RGBA32F texture's texels, rows bottom-up.
std::vector<glm::vec4> read_texture_rgba(GLuint texture, int width, int height) {
  std::vector<glm::vec4> texels(std::size_t(width) * std::size_t(height));
  glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, GLsizei(texels.size() * sizeof(glm::vec4)), texels.data());
  return texels;
}

GLint query(GLenum limit) {
  GLint value = 0;
  glGetIntegerv(limit, &value);
  return value;
}

}  // namespace

BakedAoPass::BakedAoPass()
    : depth_(build("ao_bake depth", {{"ao_bake_depth_vs.glsl", glsl::ao_bake_depth_vs}},
                   {{"ao_bake_depth_fs.glsl", glsl::ao_bake_depth_fs}})),
      vertex_(build("ao_bake vertex", {{"ao_bake_vertex_vs.glsl", glsl::ao_bake_vertex_vs}},
                    {{"ao_bake_vertex_fs.glsl", glsl::ao_bake_vertex_fs}})),
      lightmap_(build("ao_bake lightmap", {{"ao_bake_lightmap_vs.glsl", glsl::ao_bake_lightmap_vs}},
                      {{"ao_bake_lightmap_fs.glsl", glsl::ao_bake_lightmap_fs}})),
      dilate_(build("ao_bake dilate", {{"fullscreen_vs.glsl", glsl::fullscreen_vs}},
                    {{"ao_bake_dilate_fs.glsl", glsl::ao_bake_dilate_fs}})),
      apply_(build("ao_apply", {{"ao_bake_apply_vs.glsl", glsl::ao_bake_apply_vs}},
                   {{"ao_bake_apply_fs.glsl", glsl::ao_bake_apply_fs}})),
      no_vertices_(gl::create_vertex_array()) {
  // A batch's matrices and directions: 16 × (16 + 4) uniform components per
  // stage, plus a few scalars; GL 4.5 guarantees 1024, but say so if a driver has fewer.
  const GLint needed = DUO_AO_BAKE_BATCH * 20 + 16;
  if (query(GL_MAX_VERTEX_UNIFORM_COMPONENTS) < needed || query(GL_MAX_FRAGMENT_UNIFORM_COMPONENTS) < needed)
    throw RuntimeFailure("ao.technique=baked: the GL has fewer than " + std::to_string(needed) +
                         " uniform components per stage");
}

gl::Texture BakedAoPass::render(gl::ErrorLog& errors, gl::PassTimer& timer, const Scene& scene, const GBuffer& gbuffer,
                                const BakedAoOptions& options, glm::dvec3 world_origin) const {
  const VisibilityBake bake{.directions = bake_directions(options.direction_set, options.directions),
                            .setup = "ao_bake_setup", .bake = "ao_bake", .dilate = "ao_bake_dilate", .apply = "ao_apply",
                            .what = "ao.technique=baked", .map_resolution_key = "ao.map_resolution"};
  return bake_and_apply(errors, timer, scene, gbuffer, bake, options, world_origin);
}

gl::Texture BakedAoPass::bake_and_apply(gl::ErrorLog& errors, gl::PassTimer& timer, const Scene& scene,
                                        const GBuffer& gbuffer, const VisibilityBake& bake,
                                        const BakedAoOptions& options, glm::dvec3 world_origin) const {
  const bool lightmap = options.storage == AoStorage::Lightmap;
  // setup: everything the GPU passes need, made on the CPU.
  errors.check();
  errors.set_pass(bake.setup);
  const Clock::time_point setup_start = Clock::now();
  gl::require_render_target_size("--set " + bake.map_resolution_key, options.map_resolution, options.map_resolution);
  const Scene& pose = scene.bake_pose ? *scene.bake_pose : scene;
  require_same_topology(scene, pose);
  const std::vector<glm::vec3>& directions = bake.directions;
  const Bounds3 bounds = pose.bounds();
  const MapFrame frame = map_frame(bounds, options);
  BakeMesh mesh = build_mesh(pose, lightmap_atlas(pose, bounds, options), options.storage);
  mesh.upload();
  // The frame's surfaces, drawn by the apply step: the baked mesh itself when the frame is the pose.
  BakeMesh posed;
  const BakeMesh* frame_mesh = &mesh;
  if (&pose != &scene) {
    posed = build_mesh(scene, mesh.atlas, options.storage);
    posed.upload();
    frame_mesh = &posed;
  }

  const int batch = std::min(DUO_AO_BAKE_BATCH, int(query(GL_MAX_ARRAY_TEXTURE_LAYERS)));
  const gl::Texture maps = gl::create_target_layers(GL_TEXTURE_2D_ARRAY, GL_DEPTH_COMPONENT32F, options.map_resolution, batch);
  std::vector<gl::Framebuffer> map_targets;
  map_targets.reserve(std::size_t(batch));
  for (int k = 0; k < batch; ++k) map_targets.push_back(gl::create_framebuffer("ao_bake map", {}, maps.get(), k));

  // The sums: one texel per vertex, rows as wide as the GL allows, or the atlas.
  glm::ivec2 sums_size;
  if (lightmap) {
    sums_size = {mesh.atlas.width, mesh.atlas.height};
    gl::require_render_target_size("--set ao.lightmap_texels_per_unit (" + options.to_string() + "): the lightmap atlas",
                                   sums_size.x, sums_size.y);
  } else {
    const int count = std::max<int>(1, int(mesh.vertices.size()));
    const int width = std::min(count, int(query(GL_MAX_TEXTURE_SIZE)));
    sums_size = {width, (count + width - 1) / width};
    gl::require_render_target_size(bake.what + ": " + std::to_string(count) + " vertices as texels", sums_size.x,
                                   sums_size.y);
  }
  const gl::Texture sums = gl::create_target_2d(GL_RGBA32F, sums_size.x, sums_size.y);
  gl::Texture texel_position, texel_normal;  // lightmap storage with ao.export: each texel's point
  std::vector<GLuint> attachments{sums.get()};
  if (lightmap && !options.export_path.empty()) {
    texel_position = gl::create_target_2d(GL_RGBA32F, sums_size.x, sums_size.y);
    texel_normal = gl::create_target_2d(GL_RGBA32F, sums_size.x, sums_size.y);
    attachments.insert(attachments.end(), {texel_position.get(), texel_normal.get()});
  }
  const gl::Framebuffer sums_target = gl::create_framebuffer("ao_bake sums", attachments, 0);
  const float zero[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < attachments.size(); ++i)
    glClearNamedFramebufferfv(sums_target.get(), GL_COLOR, GLint(i), zero);
  const gl::Program& accumulate = lightmap ? lightmap_ : vertex_;
  accumulate.set("u_offset", options.bias * frame.texel);
  glProgramUniform2i(accumulate.get(), glGetUniformLocation(accumulate.get(), "u_sums_size"), sums_size.x, sums_size.y);
  accumulate.set("u_atlas_size", glm::vec2(sums_size));
  errors.check();
  timer.add(bake.setup, std::chrono::duration<double, std::milli>(Clock::now() - setup_start).count());

  // bake: batches of depth maps, each followed by one accumulation draw.
  run_pass(errors, timer, bake.bake, [&] {
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glDisable(GL_CULL_FACE);  // scene quads are one-sided surfaces that occlude from either side
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_PROGRAM_POINT_SIZE);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
    std::vector<glm::mat4> matrices;
    std::vector<glm::vec3> batch_directions;
    for (std::size_t first = 0; first < directions.size(); first += std::size_t(batch)) {
      const std::size_t count = std::min(std::size_t(batch), directions.size() - first);
      matrices.clear();
      batch_directions.assign(directions.begin() + std::ptrdiff_t(first), directions.begin() + std::ptrdiff_t(first + count));
      glViewport(0, 0, options.map_resolution, options.map_resolution);
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_LESS);
      glDepthMask(GL_TRUE);
      glDisable(GL_BLEND);
      glUseProgram(depth_.get());
      for (std::size_t k = 0; k < count; ++k) {
        matrices.push_back(map_matrix(frame, batch_directions[k]));
        const float far_depth = 1.0f;
        glClearNamedFramebufferfv(map_targets[k].get(), GL_DEPTH, 0, &far_depth);
        glBindFramebuffer(GL_FRAMEBUFFER, map_targets[k].get());
        depth_.set("u_map", matrices.back());
        mesh.draw_triangles();
      }
      // Accumulate: additive on the sums, the export's position and normal overwritten.
      glBindFramebuffer(GL_FRAMEBUFFER, sums_target.get());
      glViewport(0, 0, sums_size.x, sums_size.y);
      glDisable(GL_DEPTH_TEST);
      glEnablei(GL_BLEND, 0);
      for (GLuint i = 1; i < attachments.size(); ++i) glDisablei(GL_BLEND, i);
      const GLuint p = accumulate.get();
      glProgramUniformMatrix4fv(p, glGetUniformLocation(p, "u_map_matrix"), GLsizei(count), GL_FALSE, &matrices[0][0][0]);
      glProgramUniform3fv(p, glGetUniformLocation(p, "u_map_direction"), GLsizei(count), &batch_directions[0][0]);
      accumulate.set("u_map_count", int(count));
      glBindTextureUnit(GLuint(shared::DUO_UNIT_AO_BAKE_MAPS), maps.get());
      glUseProgram(p);
      lightmap ? mesh.draw_triangles() : mesh.draw_points();
    }
    glDisable(GL_BLEND);
    glDisable(GL_PROGRAM_POINT_SIZE);
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  });

  // dilate: the lightmap's values, gutters filled.
  gl::Texture lightmap_ao;
  if (lightmap)
    run_pass(errors, timer, bake.dilate, [&] {
      lightmap_ao = gl::create_target_2d(GL_R32F, sums_size.x, sums_size.y);
      glTextureParameteri(lightmap_ao.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTextureParameteri(lightmap_ao.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      const gl::Framebuffer target = gl::create_framebuffer("ao_bake_dilate", {lightmap_ao.get()}, 0);
      gl::bind_fullscreen_target(target.get(), sums_size.x, sums_size.y);
      dilate_.set("u_radius", kLightmapPadding);
      glBindTextureUnit(GLuint(shared::DUO_UNIT_AO_BAKE_SUMS), sums.get());
      glUseProgram(dilate_.get());
      glBindVertexArray(no_vertices_.get());
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glBindVertexArray(0);
      glUseProgram(0);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
    });

  // ao_bake_export: the bake points read back and written (wall clock: readback and file).
  if (!options.export_path.empty()) {
    errors.check();
    errors.set_pass("ao_bake_export");
    const Clock::time_point export_start = Clock::now();
    std::vector<BakedAoPoint> points;
    const auto world = [&](glm::vec3 p) { return glm::vec3(glm::dvec3(p) + world_origin); };
    const std::vector<glm::vec4> s = read_texture_rgba(sums.get(), sums_size.x, sums_size.y);
    if (lightmap) {
      const std::vector<glm::vec4> p = read_texture_rgba(texel_position.get(), sums_size.x, sums_size.y);
      const std::vector<glm::vec4> n = read_texture_rgba(texel_normal.get(), sums_size.x, sums_size.y);
      for (std::size_t i = 0; i < s.size(); ++i)
        if (s[i].b > 0.0f) points.push_back({world(glm::vec3(p[i])), glm::vec3(n[i]), s[i].g > 0.0f ? s[i].r / s[i].g : 1.0f});
    } else {
      for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
        points.push_back({world(mesh.vertices[i].position), mesh.vertices[i].normal, s[i].g > 0.0f ? s[i].r / s[i].g : 1.0f});
    }
    write_baked_ao_points(options.export_path, options.to_string(), points);
    errors.check();
    timer.add("ao_bake_export", std::chrono::duration<double, std::milli>(Clock::now() - export_start).count());
  }

  // apply: the frame's values, the G-buffer's surfaces drawn again from its camera.
  gl::Texture ao;
  run_pass(errors, timer, bake.apply, [&] {
    ao = gl::create_target_2d(GL_R32F, gbuffer.width, gbuffer.height);
    const CameraDepth& camera_depth = gbuffer.camera_depth;
    const gl::Texture depth = gl::create_target_2d(camera_depth.internal_format(), gbuffer.width, gbuffer.height);
    const gl::Framebuffer target = gl::create_framebuffer("ao_apply", {ao.get()}, depth.get());
    const float one = 1.0f, far_depth = camera_depth.far_value();  // the background is unoccluded
    glClearNamedFramebufferfv(target.get(), GL_COLOR, 0, &one);
    glClearNamedFramebufferfv(target.get(), GL_DEPTH, 0, &far_depth);
    glBindFramebuffer(GL_FRAMEBUFFER, target.get());
    glViewport(0, 0, gbuffer.width, gbuffer.height);
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(camera_depth.nearer());  // as the G-buffer pass: the first drawn wins a tie
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    apply_.set("u_view_projection", gbuffer.view_projection);
    apply_.set("u_lightmap", int(lightmap));
    apply_.set("u_atlas_size", glm::vec2(sums_size));
    glBindTextureUnit(GLuint(shared::DUO_UNIT_AO_BAKE_SUMS), sums.get());
    if (lightmap) glBindTextureUnit(GLuint(shared::DUO_UNIT_AO_BAKE_LIGHTMAP), lightmap_ao.get());
    glUseProgram(apply_.get());
    frame_mesh->draw_triangles();
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  });
  return ao;
}

}  // namespace duo::raster
