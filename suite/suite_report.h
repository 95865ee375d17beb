#pragma once
// One self-contained HTML page over a suite run. Per (study, scene), pictures
// first: the speed-vs-error plot (the ray-traced curve as a line, the Pareto
// front as a staircase), the images of the Pareto-optimal configurations and
// of the reference, and "what to pick" in sentences; then the equal-time,
// equal-error and crossover tables and every job. The rules behind the numbers
// are suite/analysis.h's.
//
// The page follows html_report.h's offline rules: images are embedded as
// base64 PNG data: URIs, the style sheet is inline, there is no script, and its
// Content Security Policy forbids fetching anything. Every string from the
// suite or its records is HTML-escaped.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "suite/analysis.h"
#include "suite/record.h"

namespace duo::suite {

struct SuiteReportInput {
  std::string name, description;  // the suite file's
  std::string manifest;            // the manifest's hash
  std::vector<SuiteRecord> records;
  std::filesystem::path run_dir;   // SuiteRecord::image is relative to it
  std::optional<double> run_s;     // the measured wall-clock time of the run, seconds
  AnalysisOptions analysis;
};

// The page as one HTML document (UTF-8). An image file that is missing, or is
// not a PNG, is a note on the page, not an error.
std::string suite_report_html(const SuiteReportInput& input);

}  // namespace duo::suite
