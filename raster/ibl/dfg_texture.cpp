#include "raster/ibl/dfg_texture.h"

#include <vector>

#include "common/shading/dfg_table.h"

namespace duo::raster {

gl::Texture upload_dfg_table() {
  const std::vector<glm::vec3>& texels = shading::DfgTable::get().texels();
  constexpr int size = shading::DfgTable::kSize;
  gl::Texture t = gl::create_texture(GL_TEXTURE_2D);
  glTextureStorage2D(t.get(), 1, GL_RGB32F, size, size);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(t.get(), 0, 0, 0, size, size, GL_RGB, GL_FLOAT, texels.data());
  glTextureParameteri(t.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(t.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(t.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(t.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

}  // namespace duo::raster
