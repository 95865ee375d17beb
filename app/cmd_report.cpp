// duorender report RUN_DIR: one HTML page over every comparison in a folder.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "common/image/image_io.h"
#include "common/report/comparison_page.h"
#include "common/util/atomic_file.h"
#include "common/util/error.h"

namespace duo::app {
namespace {

namespace fs = std::filesystem;

// compare.json files below `dir` (those written by compare --json: they name their images).
std::vector<std::pair<fs::path, nlohmann::json>> comparisons_in(const fs::path& dir) {
  std::vector<std::pair<fs::path, nlohmann::json>> found;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".json") continue;
    nlohmann::json j = nlohmann::json::parse(std::ifstream(entry.path()), nullptr, false);
    if (j.is_object() && j.contains("beauty") && j.contains("files")) found.emplace_back(entry.path(), std::move(j));
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return found;
}

int run_report(const std::string& run_dir, const std::string& output) {
  if (!fs::is_directory(run_dir)) throw InputError(run_dir + ": not a directory");
  if (!output.empty()) prepare_output(output);
  const auto comparisons = comparisons_in(run_dir);
  if (comparisons.empty()) throw InputError(run_dir + ": no compare.json (from duorender compare --json) below it");

  // The pictures are those of the comparison with the least FLIP; the plot has every one.
  auto flip = [](const nlohmann::json& j) { return j["beauty"].value("flip", 1e30); };
  const auto& [best_path, best] = *std::min_element(comparisons.begin(), comparisons.end(),
                                                    [&](const auto& a, const auto& b) { return flip(a.second) < flip(b.second); });
  const Image reference = read_image(best["files"]["reference"].get<std::string>());
  const Image test = read_image(best["files"]["test"].get<std::string>());
  const Comparison c = compare_images(reference, test);
  ReportPage page = comparison_page(c, best, reference, test);
  page.title += " (best of " + std::to_string(comparisons.size()) + " in " + run_dir + ")";
  page.speed_vs_error.clear();
  for (const auto& [path, j] : comparisons) {
    const nlohmann::json& t = j["test"];
    if (!t.contains("total_ms")) continue;
    // Grouped by reference image: a FLIP against a path-traced reference is not
    // one against the Whitted image.
    const std::string reference_file = j["files"].value("reference", std::string("?"));
    const std::string backend = j["reference"].is_object() ? j["reference"].value("backend", std::string("?")) : "?";
    page.speed_vs_error.push_back({fs::relative(path, run_dir).string(), t.value("backend", "test"),
                                   std::stod(t["total_ms"].get<std::string>()), flip(j),
                                   backend + " reference " + fs::path(reference_file).filename().string()});
  }
  const fs::path out = output.empty() ? fs::path(run_dir) / "report.html" : fs::path(output);
  write_text_atomically(out, html_report(page));
  std::cout << "report: " << out.string() << " (" << comparisons.size() << " comparisons)\n";
  return 0;
}

}  // namespace

Subcommand add_report_command(CLI::App& app) {
  auto run_dir = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("report", "Write one HTML report over the comparisons in a folder");
  cmd->add_option("run_dir", *run_dir, "Folder holding compare.json files (duorender compare --json)")->required();
  cmd->add_option("-o,--output", *output, "The HTML file (default RUN_DIR/report.html)");
  return {cmd, [run_dir, output] { return run_report(*run_dir, *output); }};
}

}  // namespace duo::app
