// Writes the environment-BRDF table (common/shading/dfg_table.h) as C++
// initializers, one texel per line, "{A, B, C}," in exact hex floats: run at
// build time, so no render computes it (about 1 s of CPU).
#include <cstdio>
#include <vector>

#include <tbb/parallel_for.h>

#include "common/shading/dfg_table.h"

int main() {
  using duo::shading::DfgTable;
  constexpr int n = DfgTable::kSize;
  std::vector<glm::vec3> texels(std::size_t(n) * n);
  // Each texel draws from its own seed, so the table is the same for any thread count.
  tbb::parallel_for(0, n * n, [&](int k) {
    const int i = k % n, j = k / n;  // texel (i, j): μ along i, roughness along j
    texels[std::size_t(k)] = DfgTable::integrate((float(i) + 0.5f) / n, (float(j) + 0.5f) / n);
  });
  for (const glm::vec3& t : texels) std::printf("{%af, %af, %af},\n", double(t.x), double(t.y), double(t.z));
  return 0;
}
