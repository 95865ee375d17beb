#pragma once
// An OBJ file's materials, from its `mtllib` (Wavefront's MTL format), as
// duorender's: Ke > 0 an emitter of radiance Ke; else Ks > 0 a normalized
// Blinn-Phong with albedo Kd, specular Ks and exponent Ns (both scaled down
// where Kd + Ks > 1, to conserve energy); else diffuse with albedo Kd. Colours
// are clamped to [0, 1]. map_Kd is the base-colour map (its -o, -s and
// -clamp options kept). Other maps and transparency are not rendered, and are
// named for a warning.
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <tiny_obj_loader.h>

#include "common/scene/material.h"

namespace duo {

// Reads a `mtllib` beside the OBJ as a regular file within DUO_MAX_MEMORY_MIB
// (regular_file.h), never a FIFO or a device; the first refusal is kept for
// the caller to throw (tinyobjloader only warns).
class RegularMtlReader : public tinyobj::MaterialReader {
 public:
  explicit RegularMtlReader(std::filesystem::path dir) : dir_(std::move(dir)) {}
  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* index, std::string* warning, std::string* error) override;
  const std::string& refusal() const { return refusal_; }

 private:
  std::filesystem::path dir_;
  std::string refusal_;
};

// `m` as a duorender material, its maps' files found in `dir`, adding what it
// holds but cannot render to `unmodelled`. Throws InputError naming a map's
// file that cannot be read.
Material obj_material(const tinyobj::material_t& m, const std::filesystem::path& dir, TextureFiles& files,
                      std::set<std::string>& unmodelled);

}  // namespace duo
