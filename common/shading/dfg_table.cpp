#include "common/shading/dfg_table.h"

#include <algorithm>

namespace duo::shading {
namespace {

// The texels, (A, B, C) row by row, μ fastest: written at build time by
// common/shading/make_dfg_table.cpp from DfgTable::integrate, as exact hex floats.
constexpr float kTexels[DfgTable::kSize * DfgTable::kSize][3] = {
#include "dfg_table_data.inc"
};

}  // namespace

DfgTable::DfgTable() : texels_(std::size_t(kSize) * kSize) {
  for (std::size_t k = 0; k < texels_.size(); ++k) texels_[k] = {kTexels[k][0], kTexels[k][1], kTexels[k][2]};
}

const DfgTable& DfgTable::get() {
  static const DfgTable table;
  return table;
}

glm::vec3 DfgTable::lookup(float n_dot_v, float roughness) const {
  auto coordinate = [](float t, int& i0) {
    const float x = std::clamp(t * kSize - 0.5f, 0.0f, float(kSize - 1));
    i0 = std::min(int(x), kSize - 2);
    return x - float(i0);
  };
  int i = 0, j = 0;
  const float fx = coordinate(n_dot_v, i), fy = coordinate(roughness, j);
  const glm::vec3 bottom = glm::mix(texel(i, j), texel(i + 1, j), fx);
  const glm::vec3 top = glm::mix(texel(i, j + 1), texel(i + 1, j + 1), fx);
  return glm::mix(bottom, top, fy);
}

}  // namespace duo::shading
