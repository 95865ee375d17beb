#include "common/render/render_record.h"

#include <cstdio>

#include "common/render/scene_description.h"

namespace duo {

std::string pass_list(const RenderResult& r) {
  std::string s;
  char buf[96];
  for (const PassTime& p : r.passes) {
    std::snprintf(buf, sizeof buf, "%s%s %.1f", s.empty() ? "" : ", ", p.name.c_str(), p.ms);
    s += buf;
  }
  return s;
}

void record_render(RenderResult& r, const std::string& backend, const std::string& scene_file, const Scene& scene,
                   int frame, double frame_rate) {
  Image& image = r.image;
  image.metadata["backend"] = backend;
  image.metadata["device"] = r.device;
  image.metadata["scene"] = scene_file;
  if (frame >= 0) {
    image.metadata["frame"] = std::to_string(frame);
    image.metadata["frame_rate"] = std::to_string(frame_rate);  // frames/s: what a preview plays them at
  }
  char total[32];
  std::snprintf(total, sizeof total, "%.1f", r.total_ms);
  image.metadata["total_ms"] = total;
  image.metadata["passes_ms"] = pass_list(r);
  describe_scene(scene, image);
}

}  // namespace duo
