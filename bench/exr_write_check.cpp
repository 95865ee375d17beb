#include "bench/exr_write_check.h"

#include <chrono>
#include <filesystem>
#include <regex>
#include <vector>

#include <unistd.h>

#include "common/image/image_io.h"
#include "common/util/subprocess.h"

namespace duo::bench {

ExrWriteCheck check_exr_write(const Image& image, int runs) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("duorender-exr-bench-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path ours = dir / "ours.exr", theirs = dir / "oiiotool.exr", log = dir / "oiiotool.log";
  ExrWriteCheck c{image.width(), image.height(), image.channel_count(), std::string(kExrCompression), {}, {}};
  std::vector<double> ms;
  for (int r = 0; r < runs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    write_image(image, ours);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  c.ours_ms = run_stats(ms);
  if (const fs::path oiiotool = find_program("oiiotool"); !oiiotool.empty()) {
    // "-o : 0.23" in --runstats' table: seconds, two decimals.
    const std::regex step(R"(\n\s*-o\s*:\s*([0-9.]+))");
    std::vector<double> theirs_ms;
    for (int r = 0; r < runs; ++r) {
      const ProcessRun run = run_process({oiiotool.string(), "--runstats", ours.string(), "--compression",
                                          c.compression, "-o", theirs.string()},
                                         log);
      std::smatch m;
      if (run.succeeded() && std::regex_search(run.output, m, step)) theirs_ms.push_back(1000.0 * std::stod(m[1]));
    }
    if (!theirs_ms.empty()) c.oiiotool_ms = run_stats(theirs_ms);
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return c;
}

}  // namespace duo::bench
