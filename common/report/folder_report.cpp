#include "common/report/folder_report.h"

#include <algorithm>
#include <fstream>

#include "common/image/image_io.h"
#include "common/metrics/comparison.h"
#include "common/report/comparison_page.h"
#include "common/util/error.h"

namespace duo {

namespace fs = std::filesystem;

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

FolderReport folder_report(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string() + ": not a directory");
  const auto comparisons = comparisons_in(dir);
  if (comparisons.empty())
    throw InputError(dir.string() + ": no compare.json (from duorender compare --json) below it");

  // The pictures are those of the comparison with the least FLIP; the plot has every one.
  auto flip = [](const nlohmann::json& j) { return j["beauty"].value("flip", 1e30); };
  const auto& [best_path, best] = *std::min_element(
      comparisons.begin(), comparisons.end(), [&](const auto& a, const auto& b) { return flip(a.second) < flip(b.second); });
  const Image reference = read_image(best["files"]["reference"].get<std::string>());
  const Image test = read_image(best["files"]["test"].get<std::string>());
  const Comparison c = compare_images(reference, test);
  ReportPage page = comparison_page(c, best, reference, test);
  page.title += " (best of " + std::to_string(comparisons.size()) + " in " + dir.string() + ")";
  page.speed_vs_error.clear();
  for (const auto& [path, j] : comparisons) {
    const nlohmann::json& t = j["test"];
    if (!t.contains("total_ms")) continue;
    // Grouped by reference image: a FLIP against a path-traced reference is not
    // one against the Whitted image.
    const std::string reference_file = j["files"].value("reference", std::string("?"));
    const std::string backend = j["reference"].is_object() ? j["reference"].value("backend", std::string("?")) : "?";
    page.speed_vs_error.push_back({fs::relative(path, dir).string(), t.value("backend", "test"),
                                   std::stod(t["total_ms"].get<std::string>()), flip(j),
                                   backend + " reference " + fs::path(reference_file).filename().string()});
  }
  return {html_report(page), comparisons.size()};  // the page points into the images: written before they go
}

}  // namespace duo
