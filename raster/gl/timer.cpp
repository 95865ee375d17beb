#include "raster/gl/timer.h"

namespace duo::raster::gl {

const char* pass_clock_name(PassClock clock) { return clock == PassClock::Wall ? "wall" : "gpu_query"; }

void PassTimer::begin(std::string name) {
  if (clock_ == PassClock::Wall) {
    glFinish();  // what earlier passes left running is theirs
    entries_.push_back({std::move(name), Query(), 0.0});
    started_ = std::chrono::steady_clock::now();
  } else {
    Entry entry{std::move(name), create_query(GL_TIME_ELAPSED), 0.0};
    glBeginQuery(GL_TIME_ELAPSED, entry.query.get());
    entries_.push_back(std::move(entry));
  }
  open_ = true;
}

void PassTimer::end() {
  if (!open_) return;
  if (clock_ == PassClock::Wall) {
    glFinish();  // the pass's work, done
    entries_.back().ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started_).count();
  } else {
    glEndQuery(GL_TIME_ELAPSED);
  }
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
