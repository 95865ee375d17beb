#include "common/scene/shapes.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <istream>
#include <map>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include <glm/gtc/matrix_inverse.hpp>
#include <tiny_obj_loader.h>

#include "common/scene/obj_materials.h"
#include "common/util/error.h"
#include "common/util/regular_file.h"
#include "common/util/resource_limits.h"

namespace duo {

TriangleMesh make_quad(const std::array<glm::vec3, 4>& c) {
  // Newell's method: the best-fit plane normal of a possibly non-planar polygon.
  glm::vec3 n(0.0f);
  for (int i = 0; i < 4; ++i) {
    const glm::vec3 a = c[i], b = c[(i + 1) % 4];
    n += glm::vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  n = glm::normalize(n);
  TriangleMesh mesh;
  mesh.positions.assign(c.begin(), c.end());
  mesh.normals.assign(4, n);
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh.uvs = {{0.0f, 1.0f}, {1.0f, 1.0f}, {1.0f, 0.0f}, {0.0f, 0.0f}};
  return mesh;
}

float quad_area(const std::array<glm::vec3, 4>& c) {
  return 0.5f * glm::length(glm::cross(c[1] - c[0], c[2] - c[0])) +
         0.5f * glm::length(glm::cross(c[2] - c[0], c[3] - c[0]));
}

TriangleMesh make_box(glm::vec3 size) {
  const glm::vec3 h = 0.5f * size;
  TriangleMesh mesh;
  // For each axis and sign: the face's outward normal and two in-plane axes u, v
  // with u × v = normal, so corners listed (−u−v, +u−v, +u+v, −u+v) wind outward.
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {-1.0f, 1.0f}) {
      glm::vec3 n(0.0f), u(0.0f), v(0.0f);
      n[axis] = sign;
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = sign;
      const auto base = std::uint32_t(mesh.positions.size());
      for (glm::vec2 s : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        mesh.positions.push_back(h * (n + s.x * u + s.y * v));
        mesh.normals.push_back(n);
      }
      mesh.triangles.push_back({base, base + 1, base + 2});
      mesh.triangles.push_back({base, base + 2, base + 3});
    }
  }
  return mesh;
}

TriangleMesh make_sphere_grid(long long triangles, float radius, float spacing) {
  const TriangleMesh sphere = make_sphere(radius, 3);
  const long long count = (triangles + (long long)sphere.triangles.size() - 1) / (long long)sphere.triangles.size();
  const int side = int(std::ceil(std::sqrt(double(count))));
  TriangleMesh grid;
  grid.positions.reserve(std::size_t(count) * sphere.positions.size());
  grid.normals.reserve(std::size_t(count) * sphere.normals.size());
  grid.triangles.reserve(std::size_t(count) * sphere.triangles.size());
  const float start = -0.5f * spacing * float(side - 1);
  for (long long k = 0; k < count; ++k) {
    const long long column = k % side, row = k / side;
    const glm::vec3 centre(start + spacing * float(column), radius, start + spacing * float(row));
    const auto base = std::uint32_t(grid.positions.size());
    for (glm::vec3 p : sphere.positions) grid.positions.push_back(p + centre);
    grid.normals.insert(grid.normals.end(), sphere.normals.begin(), sphere.normals.end());
    for (glm::uvec3 t : sphere.triangles) grid.triangles.push_back(t + base);
  }
  return grid;
}

TriangleMesh make_sphere(float radius, int subdivisions) {
  const float t = (1.0f + std::sqrt(5.0f)) * 0.5f;
  std::vector<glm::vec3> dirs = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                 {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (glm::vec3& d : dirs) d = glm::normalize(d);
  std::vector<glm::uvec3> tris = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                  {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                  {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                  {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      auto key = std::minmax(a, b);
      auto [it, inserted] = midpoints.try_emplace({key.first, key.second}, std::uint32_t(dirs.size()));
      if (inserted) dirs.push_back(glm::normalize(dirs[a] + dirs[b]));
      return it->second;
    };
    std::vector<glm::uvec3> finer;
    finer.reserve(tris.size() * 4);
    for (glm::uvec3 f : tris) {
      std::uint32_t ab = midpoint(f.x, f.y), bc = midpoint(f.y, f.z), ca = midpoint(f.z, f.x);
      finer.insert(finer.end(), {{f.x, ab, ca}, {f.y, bc, ab}, {f.z, ca, bc}, {ab, bc, ca}});
    }
    tris = std::move(finer);
  }
  TriangleMesh mesh;
  mesh.normals = dirs;
  for (glm::vec3 d : dirs) mesh.positions.push_back(radius * d);
  mesh.triangles = std::move(tris);
  return mesh;
}

namespace {

// Memory an OBJ takes while it is parsed and turned into a mesh, bytes, on
// top of its text: per vertex record (`v`, `vn`, `vt`: three floats) and per
// triangle (tinyobjloader's face with its own index vector, then its shape's
// three index_t, then our three unshared positions and normals and the index
// triple: about 80 + 45 + 84).
constexpr std::uint64_t kObjBytesPerRecord = 12, kObjBytesPerTriangle = 200;

struct ObjCounts {
  std::uint64_t records = 0, triangles = 0;
};

// The whitespace-separated words of `line`, as istream >> reads them, into
// `words` (reused from line to line: a file has millions).
void split_words(std::string_view line, std::vector<std::string_view>& words) {
  words.clear();
  for (std::size_t i = 0; i < line.size();) {
    const std::size_t begin = line.find_first_not_of(" \t\r\v\f", i);
    if (begin == std::string_view::npos) break;
    const std::size_t end = std::min(line.find_first_of(" \t\r\v\f", begin), line.size());
    words.push_back(line.substr(begin, end - begin));
    i = end;
  }
}

// One pass over the text, fed as it is read, before tinyobjloader parses it.
// It refuses a non-finite vertex or normal, naming the line: tinyobjloader
// reads the words "nan" and "inf" as 0, so each `v` and `vn` line's numbers
// are read here as strtof reads them. And it counts the triangles the faces
// become (n − 2 for an n-gon, the most triangulation makes), refusing at the
// face that passes DUO_MAX_TRIANGLES: the cap was checked once the whole
// file had been parsed (55 s and 3.4 GB for 20 M faces under a cap of 1000).
class ObjScan {
 public:
  explicit ObjScan(const std::filesystem::path& path) : path_(path), cap_(max_triangles()) {}

  // Scans the lines of `text` (the file so far) not scanned yet; the last
  // one, unfinished, only when the text is `whole`.
  void feed(std::string_view text, bool whole) {
    while (at_ < text.size()) {
      std::size_t end = text.find('\n', at_);
      if (end == std::string_view::npos && !whole) return;
      end = std::min(end, text.size());
      line(text.substr(at_, end - at_));
      at_ = end + 1;
      ++line_;
    }
  }

  ObjCounts counts;

 private:
  void line(std::string_view text) {
    split_words(text, words_);
    if (words_.empty()) return;
    const std::string_view tag = words_[0];
    if (tag == "f" && words_.size() >= 4) {
      counts.triangles += words_.size() - 3;
      if (counts.triangles > cap_) require_triangles(where() + ": OBJ faces so far", counts.triangles);
    }
    if (tag == "v" || tag == "vn" || tag == "vt") ++counts.records;
    if (tag != "v" && tag != "vn") return;
    for (std::size_t k = 1; k < words_.size() && k <= 3; ++k) {
      number_.assign(words_[k]);
      if (!std::isfinite(std::strtof(number_.c_str(), nullptr)))
        throw InputError(where() + ": OBJ " + (tag == "v" ? "vertex" : "normal") + " '" + number_ + "' is non-finite");
    }
  }

  std::string where() const { return path_.string() + ":" + std::to_string(line_); }

  const std::filesystem::path& path_;
  const std::uint64_t cap_;
  std::size_t at_ = 0, line_ = 1;  // the next line's first byte and number
  std::vector<std::string_view> words_;
  std::string number_;
};

std::string_view as_text(std::span<const unsigned char> bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

// The file's bytes as the istream tinyobjloader reads, without a copy.
struct TextBuffer : std::streambuf {
  explicit TextBuffer(std::vector<unsigned char>& text) {
    char* begin = reinterpret_cast<char*>(text.data());
    setg(begin, begin, begin + text.size());
  }
};

}  // namespace

TriangleMesh load_obj(const std::filesystem::path& path) { return import_obj(path, false).mesh; }

ObjImport import_obj(const std::filesystem::path& path, bool with_materials) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path.string() + ": OBJ: no such file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path.string() + ": OBJ: a directory, not a file");
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::uint64_t triangles = 0;  // at most, as scanned
  {
    // A regular file within the memory cap (regular_file.h), scanned as it
    // is read, then parsed.
    ObjScan scan(path);
    std::vector<unsigned char> text = read_regular_file(
        path, [&](std::uint64_t size) { require_memory(path.string(), size); },
        [&](std::span<const unsigned char> so_far) { scan.feed(as_text(so_far), false); });
    scan.feed(as_text(text), true);
    const ObjCounts& counts = scan.counts;
    triangles = counts.triangles;
    require_memory(path.string() + ": an OBJ of " + std::to_string(counts.triangles) + " triangles",
                   text.size() + counts.records * kObjBytesPerRecord + counts.triangles * kObjBytesPerTriangle);
    TextBuffer buffer(text);
    std::istream in(&buffer);
    std::string warning, error;
    // `mtllib` is followed only when the materials are asked for, and read as
    // a regular file: one naming a FIFO blocked tinyobjloader's own reader.
    RegularMtlReader mtl(path.parent_path());
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warning, &error, &in, with_materials ? &mtl : nullptr,
                          /*triangulate=*/true, /*default_vcols_fallback=*/false)) {
      std::string why = error.empty() ? "cannot be read" : error;
      while (!why.empty() && why.back() == '\n') why.pop_back();
      throw InputError(path.string() + ": OBJ " + why);
    }
    if (!mtl.refusal().empty()) throw InputError(path.string() + ": " + mtl.refusal());
  }
  ObjImport result;
  std::set<std::string> unmodelled;
  TextureFiles texture_files;
  for (const tinyobj::material_t& m : materials)
    result.materials.push_back(obj_material(m, path.parent_path(), texture_files, unmodelled));
  result.unmodelled.assign(unmodelled.begin(), unmodelled.end());
  TriangleMesh& mesh = result.mesh;
  mesh.positions.reserve(3 * triangles);
  mesh.normals.reserve(3 * triangles);
  mesh.triangles.reserve(triangles);
  bool all_normals = true, all_uvs = true;
  for (const tinyobj::shape_t& shape : shapes) {
    for (std::size_t f = 0; f < shape.mesh.indices.size() / 3; ++f) {  // triangulated: 3 corners a face
      const int m = f < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f] : -1;
      result.face_material.push_back(m >= 0 && std::size_t(m) < result.materials.size() ? m : -1);
    }
    for (const tinyobj::index_t& idx : shape.mesh.indices) {
      // Index arithmetic in size_t: 3·index in int overflows for face indices past 2^31/3.
      if (idx.vertex_index < 0 || 3 * std::size_t(idx.vertex_index) + 2 >= attrib.vertices.size())
        throw InputError(path.string() + ": OBJ face refers to a missing vertex");
      const float* p = &attrib.vertices[3 * std::size_t(idx.vertex_index)];
      mesh.positions.emplace_back(p[0], p[1], p[2]);
      if (idx.normal_index >= 0 && 3 * std::size_t(idx.normal_index) + 2 < attrib.normals.size()) {
        const float* n = &attrib.normals[3 * std::size_t(idx.normal_index)];
        mesh.normals.emplace_back(n[0], n[1], n[2]);
      } else {
        all_normals = false;
        mesh.normals.emplace_back(0.0f);
      }
      if (idx.texcoord_index >= 0 && 2 * std::size_t(idx.texcoord_index) + 1 < attrib.texcoords.size()) {
        const float* t = &attrib.texcoords[2 * std::size_t(idx.texcoord_index)];
        mesh.uvs.emplace_back(t[0], 1.0f - t[1]);  // OBJ's v points up the image
      } else {
        all_uvs = false;
      }
    }
  }
  if (mesh.positions.empty()) throw InputError(path.string() + ": OBJ has no faces");
  if (!all_uvs) mesh.uvs = std::vector<glm::vec2>();  // a map needs them everywhere (validate_meshes says so); freed
  for (glm::vec2 uv : mesh.uvs)
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) throw InputError(path.string() + ": OBJ has a non-finite vt");
  for (std::uint32_t i = 0; i < mesh.positions.size(); i += 3) mesh.triangles.push_back({i, i + 1, i + 2});
  for (glm::vec3 p : mesh.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(path.string() + ": OBJ has a non-finite vertex");
  if (!all_normals) {
    // Faces are unshared after triangulation, so each takes its own flat normal.
    for (glm::uvec3 f : mesh.triangles) {
      glm::vec3 n = glm::cross(mesh.positions[f.y] - mesh.positions[f.x], mesh.positions[f.z] - mesh.positions[f.x]);
      float len = glm::length(n);
      n = len > 0.0f ? n / len : glm::vec3(0, 0, 1);
      mesh.normals[f.x] = mesh.normals[f.y] = mesh.normals[f.z] = n;
    }
  }
  for (glm::vec3& n : mesh.normals) {
    float len = glm::length(n);
    n = len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0, 0, 1);
  }
  return result;
}

void transform_mesh(TriangleMesh& mesh, const glm::mat4& object_to_world) {
  const glm::mat3 normal_matrix = glm::inverseTranspose(glm::mat3(object_to_world));
  for (glm::vec3& p : mesh.positions) p = glm::vec3(object_to_world * glm::vec4(p, 1.0f));
  for (glm::vec3& n : mesh.normals) n = glm::normalize(normal_matrix * n);
  transform_tangents(mesh.tangents, glm::mat3(object_to_world));
}

void transform_tangents(std::vector<glm::vec4>& tangents, const glm::mat3& linear) {
  // A tangent lies in the surface: it moves with the points. A mirroring
  // transform turns the bitangent's handedness.
  const float handedness = glm::determinant(linear) < 0.0f ? -1.0f : 1.0f;
  for (glm::vec4& t : tangents) {
    const glm::vec3 moved = linear * glm::vec3(t);
    const float length = glm::length(moved);
    t = glm::vec4(length > 0.0f ? moved / length : glm::vec3(t), t.w * handedness);
  }
}

}  // namespace duo
