#pragma once
// What the suite CLI tests read back from a run directory.
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace duo::test {

// The valid JSON lines of a results file (a torn last line is skipped).
inline std::vector<nlohmann::json> records(const std::filesystem::path& file) {
  std::vector<nlohmann::json> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (!j.is_discarded()) out.push_back(std::move(j));
  }
  return out;
}

// What a run measured apart from time: job → (id, error, metrics, label).
// Rendering and metrics are deterministic, so two runs of a manifest agree on it.
inline std::map<std::size_t, nlohmann::json> results_set(const std::filesystem::path& run) {
  std::map<std::size_t, nlohmann::json> out;
  for (const nlohmann::json& r : records(run / "results.jsonl"))
    out[r["job"].get<std::size_t>()] = {r["id"], r["error"], r["metrics"], r["label"]};
  return out;
}

}  // namespace duo::test
