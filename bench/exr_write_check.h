#pragma once
// What writing a render's EXR costs next to OpenImageIO's own tool writing
// the same channels with the same compression (issue 20: no slower). Both
// write through OpenImageIO's OpenEXR plugin with OpenEXR's thread pool (its
// default: one thread per core); oiiotool's --runstats times its -o step
// alone, so its read of the input is not counted.
#include <optional>
#include <string>

#include "bench/run_stats.h"
#include "common/image/image.h"

namespace duo::bench {

struct ExrWriteCheck {
  int width = 0, height = 0, channels = 0;
  std::string compression;            // the project's (common/image/image_io.cpp)
  RunStats ours_ms;                   // duo::write_image
  std::optional<RunStats> oiiotool_ms;  // oiiotool -i FILE --compression C -o OUT, its -o step; none without oiiotool
  double ratio() const { return oiiotool_ms && oiiotool_ms->median > 0 ? ours_ms.median / oiiotool_ms->median : 0; }
};

ExrWriteCheck check_exr_write(const Image& image, int runs);

}  // namespace duo::bench
