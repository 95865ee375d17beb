#pragma once
// GPU time per pass from GL_TIME_ELAPSED queries, which measure when the GPU
// (or llvmpipe's rasterizer threads) actually runs the pass's commands, not
// when the CPU issued them. Results are read once, after the last pass, so
// the queries never stall the pipeline between passes.
#include <string>
#include <vector>

#include "common/render/render_result.h"
#include "raster/gl/object.h"

namespace duo::raster::gl {

class PassTimer {
 public:
  // Starts timing the pass `name`; queries of this kind cannot nest.
  void begin(std::string name);
  void end();
  // A time measured elsewhere (wall-clock), kept in order with the others.
  void add(std::string name, double ms);
  // Waits for every query and returns the times in the order the passes ran.
  std::vector<PassTime> results();

 private:
  struct Entry {
    std::string name;
    Query query;   // empty for add()ed times
    double ms = 0.0;
  };
  std::vector<Entry> entries_;
  bool open_ = false;
};

}  // namespace duo::raster::gl
