#include "bench/flip_peer.h"

#include <chrono>
#include <fstream>
#include <regex>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "common/util/error.h"
#include "common/util/subprocess.h"

namespace duo::bench {
namespace {

namespace fs = std::filesystem;

double seconds_of(const std::vector<std::string>& argv, const fs::path& log, std::string* output = nullptr) {
  const auto start = std::chrono::steady_clock::now();
  const ProcessRun run = run_process(argv, log);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!run.succeeded()) throw RuntimeFailure("bench: " + argv[0] + " failed:\n" + run.output);
  if (output) *output = run.output;
  return s;
}

double peer_mean(const std::string& output) {
  std::smatch m;
  static const std::regex mean(R"(Mean:\s*([0-9.eE+-]+))");
  if (!std::regex_search(output, m, mean)) throw RuntimeFailure("bench: no 'Mean:' in the FLIP tool's output");
  return std::stod(m[1]);
}

double our_mean(const fs::path& json, const std::string& metric) {
  std::ifstream in(json);
  return nlohmann::json::parse(in).at("beauty").at(metric).get<double>();
}

}  // namespace

fs::path flip_peer_path(const fs::path& duorender) {
  return duorender.parent_path().parent_path() / "peers" / "flip" / "flip";
}

std::optional<FlipPeerBench> flip_peer_bench(const fs::path& duorender, const fs::path& scenes, int runs) {
  const fs::path peer = flip_peer_path(duorender);
  if (!fs::is_regular_file(peer)) return std::nullopt;
  FlipPeerBench out{peer.string(), 1920, 1080, runs, {}};
  const fs::path dir = fs::temp_directory_path() / ("duorender-flip-bench-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path log = dir / "log.txt", json = dir / "compare.json";
  const std::string scene = (scenes / "cornell-box.json").string();
  const auto path = [&](const char* name) { return (dir / name).string(); };
  for (const auto& [backend, stem] : {std::pair{"raytrace", "ref"}, std::pair{"raster", "test"}})
    seconds_of({duorender.string(), "render", scene, "--backend", backend, "--width", "1920", "--height", "1080", "-o",
                (dir / (std::string(stem) + ".exr")).string(), "-o", (dir / (std::string(stem) + ".png")).string()},
               log);

  struct Case {
    std::string what;
    std::vector<std::string> ours, peer;
    std::string metric;  // compared mean; empty: none
    double limit;
  };
  const std::string d = duorender.string(), p = peer.string();
  const std::vector<Case> cases = {
      {"LDR-FLIP alone (PNG pair)",
       {d, "compare", path("ref.png"), path("test.png"), "--metrics", "flip", "--mask", "all", "--json", json.string()},
       {p, "-r", path("ref.png"), "-t", path("test.png"), "-nerm", "-v", "1"},
       "flip", 0.8},
      {"HDR-FLIP alone (EXR pair)",
       {d, "compare", path("ref.exr"), path("test.exr"), "--metrics", "hdrflip", "--mask", "all", "--json",
        json.string()},
       {p, "-r", path("ref.exr"), "-t", path("test.exr"), "-nerm", "-nexm", "-v", "1"},
       "hdrflip", 0.8},
      {"every metric (EXR pair) vs the tool's HDR-FLIP",
       {d, "compare", path("ref.exr"), path("test.exr"), "--json", json.string()},
       {p, "-r", path("ref.exr"), "-t", path("test.exr"), "-nerm", "-nexm", "-v", "1"},
       "", 1.5},
  };
  for (const Case& c : cases) {
    std::vector<double> ours, theirs;
    FlipPeerRow row{c.what, {}, {}, 0.0, c.limit};
    for (int r = 0; r < runs; ++r) {  // interleaved: the machine's drift falls on both
      ours.push_back(seconds_of(c.ours, log));
      std::string printed;
      theirs.push_back(seconds_of(c.peer, log, &printed));
      if (!c.metric.empty()) {
        row.ours_mean = our_mean(json, c.metric);
        row.peer_mean = peer_mean(printed);
      }
    }
    row.ours_s = run_stats(ours);
    row.peer_s = run_stats(theirs);
    row.ratio = row.ours_s.median / row.peer_s.median;
    out.rows.push_back(row);
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return out;
}

}  // namespace duo::bench
