#pragma once
// Time per pass, by one of two clocks:
//   wall (the default): glFinish, then the steady clock around the pass, then
//     glFinish again before the clock stops, so the time includes all the work
//     the pass's commands cause, on any driver. The finishes serialise the
//     frame, which is what a cost per pass means.
//   gpu_query: GL_TIME_ELAPSED queries, read once after the last pass, which
//     do not stall the pipeline between passes. On Mesa's llvmpipe they miss
//     the rasterization itself (a 1024² MRT fill of 11.3 ms wall registers
//     0.14 ms), so they are trusted only where `duorender bench` validates them
//     (bench/pass_clock_check.h).
#include <chrono>
#include <string>
#include <vector>

#include "common/render/render_result.h"
#include "raster/gl/object.h"

namespace duo::raster::gl {

enum class PassClock { Wall, GpuQuery };

// "wall" or "gpu_query": the name the setting raster.pass_clock takes and metadata records.
const char* pass_clock_name(PassClock clock);

// Wall-clock milliseconds since `start`, for the CPU-side entries (setup steps, readback).
inline double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

class PassTimer {
 public:
  explicit PassTimer(PassClock clock = PassClock::Wall) : clock_(clock) {}
  PassClock clock() const { return clock_; }

  // Starts timing the pass `name`; passes cannot nest.
  void begin(std::string name);
  void end();
  // A time measured elsewhere (wall-clock), kept in order with the others.
  void add(std::string name, double ms);
  // Waits for every query and returns the times in the order the passes ran.
  std::vector<PassTime> results();

 private:
  struct Entry {
    std::string name;
    Query query;   // gpu_query passes; empty for the others
    double ms = 0.0;
  };
  PassClock clock_;
  std::vector<Entry> entries_;
  bool open_ = false;
  std::chrono::steady_clock::time_point started_;  // wall: when the open pass began
};

}  // namespace duo::raster::gl
