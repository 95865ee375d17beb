#pragma once
// `duorender compare` against NVIDIA's reference FLIP tool (NVlabs/flip, built
// by scripts/build-flip-peer into build/peers/flip/flip; never vendored), on
// a 1080p pair both renderers make of the Cornell box: whole processes,
// interleaved, medians. Issue 20's targets: LDR-FLIP alone and HDR-FLIP alone
// at most 0.8× the tool's wall time, every metric at most 1.5× the tool's
// HDR-FLIP, and mean FLIP within 1 % of the tool's.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench/run_stats.h"

namespace duo::bench {

struct FlipPeerRow {
  std::string what;          // "LDR-FLIP (PNG pair)", ...
  RunStats ours_s, peer_s;   // seconds, whole process
  double ratio = 0.0;        // median ours / median peer
  double limit = 0.0;        // the target ratio
  double ours_mean = -1.0, peer_mean = -1.0;  // mean FLIP, -1: not compared
  bool meets() const { return ratio <= limit; }
  double mean_difference() const { return peer_mean > 0 ? ours_mean / peer_mean - 1.0 : 0.0; }
};

struct FlipPeerBench {
  std::string peer;  // the tool's path
  int width = 0, height = 0, runs = 0;
  std::vector<FlipPeerRow> rows;
  static constexpr double kMeanTolerance = 0.01;
};

// Where scripts/build-flip-peer puts the tool: build/peers/flip/flip beside
// build/app/duorender.
std::filesystem::path flip_peer_path(const std::filesystem::path& duorender);

// nullopt when the tool is not built. `scenes` is the bundled scenes folder.
std::optional<FlipPeerBench> flip_peer_bench(const std::filesystem::path& duorender,
                                             const std::filesystem::path& scenes, int runs);

}  // namespace duo::bench
