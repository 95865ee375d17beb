#pragma once
// One report over every comparison in a folder (duorender report): the
// compare.json files below it (those compare --json writes: they name their
// images), the pictures of the one with the least FLIP, and every one's
// speed against error, grouped by reference.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/report/html_report.h"

namespace duo {

// The compare.json files below `dir`, by path.
std::vector<std::pair<std::filesystem::path, nlohmann::json>> comparisons_in(const std::filesystem::path& dir);

struct FolderReport {
  std::string html;             // the page (html_report), made while the images it shows are loaded
  std::size_t comparisons = 0;  // how many compare.json files it is over
};

// The page over them; throws InputError when `dir` is not a folder or holds none.
FolderReport folder_report(const std::filesystem::path& dir);

}  // namespace duo
