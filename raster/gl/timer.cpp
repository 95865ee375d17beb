#include "raster/gl/timer.h"

namespace duo::raster::gl {

void PassTimer::begin(std::string name) {
  Entry entry{std::move(name), create_query(GL_TIME_ELAPSED), 0.0};
  glBeginQuery(GL_TIME_ELAPSED, entry.query.get());
  entries_.push_back(std::move(entry));
  open_ = true;
}

void PassTimer::end() {
  if (!open_) return;
  glEndQuery(GL_TIME_ELAPSED);
  open_ = false;
}

void PassTimer::add(std::string name, double ms) { entries_.push_back({std::move(name), Query(), ms}); }

std::vector<PassTime> PassTimer::results() {
  end();
  std::vector<PassTime> times;
  for (Entry& e : entries_) {
    if (e.query) {
      GLuint64 ns = 0;
      glGetQueryObjectui64v(e.query.get(), GL_QUERY_RESULT, &ns);  // waits for the GPU
      e.ms = double(ns) * 1e-6;
    }
    times.push_back({e.name, e.ms});
  }
  return times;
}

}  // namespace duo::raster::gl
