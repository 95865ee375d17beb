#include "suite/suite_report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <optional>
#include <set>
#include <span>

#include <nlohmann/json.hpp>

#include "common/report/base64.h"
#include "common/report/html_assets.h"
#include "common/report/html_escape.h"
#include "common/report/json_tables.h"
#include "common/report/svg_plot.h"
#include "common/util/error.h"
#include "suite/job_runner.h"
#include "suite/run_files.h"

namespace duo::suite {
namespace {

namespace fs = std::filesystem;

// The metrics shown per job beside the error: the keys ending in one of these
// (compare.json's headline numbers), at most kMaxKeyMetrics of them per group;
// a sequence's are its temporal ones, its frames' means (mean.…) left out.
constexpr const char* kKeyMetricSuffixes[] = {".flip", ".rmse", ".ssim", ".acne_rate", ".leak_rate"};
constexpr const char* kSequenceKeyMetricSuffixes[] = {".instability", ".ao_instability", ".flip_rate", ".missed_flip_rate"};
constexpr std::size_t kMaxKeyMetrics = 6;

// Additions to the single-comparison page's style sheet.
constexpr const char* kSuiteCss = R"CSS(
.figs { display: grid; grid-template-columns: repeat(auto-fill, minmax(220px, 1fr)); gap: 16px; }
.figs figure { max-width: 420px; }
.figs figure.reference figcaption { color: var(--accent); }
.note { color: #e69f00; font-size: 12.5px; margin: 4px 0; }
.cfg { color: var(--dim); font-size: 12px; white-space: normal; max-width: 24em; margin-left: auto; }
td.left, th.left { text-align: left; }
td.left .cfg { margin-left: 0; }
ul.picks { margin: 4px 0 10px; padding-left: 20px; max-width: 60em; }
ul.picks li { margin: 3px 0; }
section.group { margin-bottom: 36px; }
)CSS";

std::string esc(const std::string& s) { return html_escape(s); }
std::string num(double v) { return std::isfinite(v) ? format_number(nlohmann::json(v)) : std::string("&mdash;"); }
std::string ms(double v) { return num(v) + "&nbsp;ms"; }
std::string note(const std::string& escaped) { return "<p class=\"note\">" + escaped + "</p>"; }

// A PNG's 4-byte big-endian field at `at`.
std::uint32_t be32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return std::uint32_t(b[at]) << 24 | std::uint32_t(b[at + 1]) << 16 | std::uint32_t(b[at + 2]) << 8 | b[at + 3];
}

// The largest PNG embedded in the page, bytes (a thumbnail is a few kB).
constexpr std::uintmax_t kMaxEmbeddedBytes = std::uintmax_t(64) << 20;

// A PNG of r's run (relative to it) as an <img> (its size from the IHDR chunk)
// that opens the file itself at full size, or a note saying why there is none:
// the path is checked, and the file must be a regular one of bounded size that
// is, when r recorded it, what r recorded (run_files.h).
std::string png_html(const SuiteRecord& r, const std::string& file, const std::string& alt, const fs::path& run_dir) {
  if (file.empty()) return note("no image recorded");
  std::optional<std::string> read;
  try {
    read = read_bounded(inside(run_dir, relative_run_path(file, "image"), "image"), kMaxEmbeddedBytes, "image");
  } catch (const InputError& e) {
    return note("image not shown: " + esc(e.what()));
  }
  if (!read) return note("image not found: " + esc(file));
  if (const auto want = r.files.find(file); want != r.files.end() && digest_bytes(*read) != want->second)
    return note("image not as its job recorded it: " + esc(file));
  const std::vector<std::uint8_t> bytes(read->begin(), read->end());
  constexpr std::uint8_t kSignature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 24 || !std::equal(std::begin(kSignature), std::end(kSignature), bytes.begin()))
    return note("not a PNG: " + esc(file));
  return "<a href=\"" + esc(fs::path(file).generic_string()) + "\" title=\"open " + esc(file) +
         " at full size\"><img src=\"data:image/png;base64," + base64_encode(bytes) + "\" width=\"" +
         std::to_string(be32(bytes, 16)) + "\" height=\"" + std::to_string(be32(bytes, 20)) + "\" alt=\"" + esc(alt) +
         "\"></a>";
}

std::string image_html(const SuiteRecord& r, const fs::path& run_dir) { return png_html(r, r.image, r.label, run_dir); }

std::string name(const AnalysisPoint& p) { return "<b>" + esc(p.label) + "</b> (" + esc(p.family) + ")"; }

// The reference first, then the Pareto-optimal configurations by time.
std::string pictures(const GroupAnalysis& a, const SuiteReportInput& in) {
  std::string s;
  for (std::size_t i : a.group.references) {
    const SuiteRecord& r = in.records[i];
    s += "<figure class=\"reference\">" + image_html(r, in.run_dir) + "<figcaption>reference: " + esc(r.label) +
         " (" + esc(r.backend) + ") &middot; " + ms(r.cost_ms.median) + "</figcaption></figure>\n";
  }
  for (std::size_t i : a.front) {
    const AnalysisPoint& p = a.group.points[i];
    const SuiteRecord& r = in.records[p.record];
    s += "<figure class=\"pareto\">" + image_html(r, in.run_dir) + "<figcaption>" + name(p) + "<br>" + ms(p.ms) +
         " &middot; error " + num(p.error) + "</figcaption></figure>\n";
    if (r.image.empty()) continue;
    if (r.frames > 0) {
      // A sequence's image is its animated preview, its heat map an instability's (job_runner.h).
      const std::string key = instability_map_key(r.effect, r.error_metric);
      const auto instability = r.metrics.find(key);
      s += "<figure class=\"heatmap\">" +
           png_html(r, flip_heatmap_path(r.image).generic_string(), "temporal instability of " + r.label, in.run_dir) +
           "<figcaption>its " + esc(key) + " over " + std::to_string(r.frames) +
           " frames, |&Delta; test &minus; &Delta; reference| per pixel (0 black &hellip; the most white, magma)" +
           (instability == r.metrics.end() ? std::string() : ": mean " + num(instability->second)) +
           "</figcaption></figure>\n";
      continue;
    }
    const auto flip = r.metrics.find("beauty.flip");
    s += "<figure class=\"heatmap\">" +
         png_html(r, flip_heatmap_path(r.image).generic_string(), "FLIP of " + r.label, in.run_dir) +
         "<figcaption>its LDR-FLIP against the reference (0 black &hellip; 1 white, magma)" +
         (flip == r.metrics.end() ? std::string() : ": mean " + num(flip->second)) + "</figcaption></figure>\n";
  }
  return "<div class=\"figs\">\n" + s + "</div>\n";
}

// Advice and crossovers as sentences, each with its numbers.
std::string picks(const GroupAnalysis& a) {
  const Advice& v = a.advice;
  const auto at = [&](const Cell& c) -> const AnalysisPoint& { return a.group.points[*c]; };
  std::string s;
  auto item = [&](const std::string& text) { s += "<li>" + text + "</li>\n"; };
  if (v.fastest) item("Fastest: " + name(at(v.fastest)) + ", " + ms(at(v.fastest).ms) + ", error " +
                      num(at(v.fastest).error) + ".");
  if (v.lowest_error) item("Least error: " + name(at(v.lowest_error)) + ", error " + num(at(v.lowest_error).error) +
                           " in " + ms(at(v.lowest_error).ms) + ".");
  if (v.best_raster && v.good_enough) {
    const AnalysisPoint &b = at(v.best_raster), &g = at(v.good_enough);
    const std::string allowance = num(v.good_enough_factor) + "&times;";
    if (*v.best_raster == *v.good_enough) {
      item("Least raster error: " + name(b) + ", error " + num(b.error) + " in " + ms(b.ms) + "; nothing within " +
           allowance + " its error is cheaper.");
    } else {
      std::string t = "Good enough: " + name(g) + ", " + ms(g.ms) + ", error " + num(g.error) + ", within " +
                      allowance + " the least raster error (" + num(b.error) + ", " + name(b) + " in " + ms(b.ms) + ")";
      if (g.ms > 0 && b.ms > g.ms) t += ": " + num(b.ms / g.ms) + "&times; cheaper";
      item(t + ".");
    }
  }
  for (const Crossover& x : a.crossovers) {
    const AnalysisPoint& best = a.group.points[x.best];
    if (x.curve_point) {
      const AnalysisPoint &c = at(x.curve_point), &f = at(x.family_point);
      const std::string against = f.ms > c.ms ? "'s cheapest configuration reaches " : "'s best within that time is ";
      item(esc(x.curve_family) + " is as good as " + esc(x.family) + " at equal time from " + ms(c.ms) + ": " +
           esc(c.label) + " reaches " + num(c.error) + " where " + esc(x.family) + against + num(f.error) + " (" +
           esc(f.label) + ", " + ms(f.ms) + ").");
    } else {
      item(esc(x.curve_family) + " never matches " + esc(x.family) + " at equal time within the measured range (" +
           esc(x.family) + "'s best: " + num(best.error) + " in " + ms(best.ms) + ").");
    }
  }
  return s.empty() ? std::string() : "<ul class=\"picks\">\n" + s + "</ul>\n";
}

std::string column_head(const Column& c) { return "<th>" + esc(c.family) + (c.curve ? " (curve)" : "") + "</th>"; }

// Equal time shows each cell's error, equal error its cost; both name the configuration.
std::string level_table(const GroupAnalysis& a, const LevelTable& t, bool time) {
  if (t.rows.empty()) return "<p class=\"hint-text\">No levels.</p>\n";
  std::string s = std::string("<table class=\"") + (time ? "equal-time" : "equal-error") + "\">\n<tr><th>" +
                  (time ? "budget" : "error at most") + "</th>";
  for (const Column& c : a.columns) s += column_head(c);
  s += "</tr>\n";
  for (const LevelRow& row : t.rows) {
    s += "<tr><th class=\"row\">" + (time ? ms(row.level) : num(row.level)) + "</th>";
    for (const Cell& cell : row.cells) {
      if (!cell) {
        s += "<td class=\"na\">&mdash;</td>";
        continue;
      }
      const AnalysisPoint& p = a.group.points[*cell];
      s += "<td>" + (time ? num(p.error) : ms(p.ms)) + "<div class=\"cfg\">" + esc(p.label) + "</div></td>";
    }
    s += "</tr>\n";
  }
  return s + "</table>\n";
}

std::string crossover_table(const GroupAnalysis& a) {
  if (a.crossovers.empty()) return "<p class=\"hint-text\">No curve to compare with.</p>\n";
  std::string s = "<table class=\"crossover\">\n<tr><th class=\"left\">family</th><th>best error</th><th>its cost</th>"
                  "<th>curve</th><th>as good from</th><th>curve error</th><th>family error within</th></tr>\n";
  for (const Crossover& x : a.crossovers) {
    const AnalysisPoint& b = a.group.points[x.best];
    s += "<tr><th class=\"row\">" + esc(x.family) + "</th><td>" + num(b.error) + "<div class=\"cfg\">" +
         esc(b.label) + "</div></td><td>" + ms(b.ms) + "</td><td>" + esc(x.curve_family) + "</td>";
    if (x.curve_point) {
      const AnalysisPoint &c = a.group.points[*x.curve_point], &f = a.group.points[*x.family_point];
      s += "<td>" + ms(c.ms) + "<div class=\"cfg\">" + esc(c.label) + "</div></td><td>" + num(c.error) + "</td><td>" +
           num(f.error) + "<div class=\"cfg\">" + esc(f.label) + "</div></td>";
    } else {
      s += "<td class=\"na\" colspan=\"3\">never within the measured range</td>";
    }
    s += "</tr>\n";
  }
  return s + "</table>\n";
}

std::string jobs_table(const GroupAnalysis& a, const std::vector<SuiteRecord>& records) {
  const Group& g = a.group;
  std::vector<std::size_t> rows = g.unmeasured;  // record indices, with the point (if any) beside
  rows.insert(rows.end(), g.identical.begin(), g.identical.end());
  for (const AnalysisPoint& p : g.points) rows.push_back(p.record);
  std::sort(rows.begin(), rows.end());
  std::set<std::string> keys;
  for (std::size_t i : rows) {
    const bool sequence = records[i].frames > 0;
    for (const auto& [key, value] : records[i].metrics)
      for (const char* suffix : sequence ? std::span<const char* const>(kSequenceKeyMetricSuffixes)
                                         : std::span<const char* const>(kKeyMetricSuffixes))
        if (key.size() > std::string(suffix).size() && key.ends_with(suffix) && !key.starts_with("mean."))
          keys.insert(key);
  }
  while (keys.size() > kMaxKeyMetrics) keys.erase(std::prev(keys.end()));
  std::set<std::size_t> on_front;
  for (std::size_t i : a.front) on_front.insert(g.points[i].record);

  std::string s = "<table class=\"jobs\">\n<tr><th class=\"left\">configuration</th><th class=\"left\">family</th>"
                  "<th>backend</th><th>cost (median)</th><th>min&ndash;max</th><th>total (median)</th><th>runs</th>"
                  "<th>error</th><th>Pareto</th><th class=\"left\">image</th>";
  for (const std::string& k : keys) s += "<th>" + esc(k) + "</th>";
  s += "</tr>\n";
  for (std::size_t i : rows) {
    const SuiteRecord& r = records[i];
    s += "<tr><td class=\"left\">" + esc(r.label) + "</td><td class=\"left\">" + esc(r.family) +
         (r.curve ? " (curve)" : "") + "</td><td>" + esc(r.backend) + "</td><td>" + ms(r.cost_ms.median) + "</td><td>" +
         num(r.cost_ms.min) + "&ndash;" + num(r.cost_ms.max) + "</td><td>" + ms(r.total_ms.median) + "</td><td>" +
         std::to_string(r.repeats) + "</td><td>" + num(r.error) + "</td><td>" + (on_front.count(i) ? "&#9733;" : "") +
         "</td><td class=\"left\">" +
         (r.image.empty() ? std::string("&mdash;")
                          : "<a href=\"" + esc(fs::path(r.image).generic_string()) + "\">" + esc(fs::path(r.image).filename().string()) +
                                "</a>") +
         "</td>";
    for (const std::string& k : keys) {
      const auto m = r.metrics.find(k);
      s += m == r.metrics.end() ? "<td class=\"na\">&mdash;</td>" : "<td>" + num(m->second) + "</td>";
    }
    s += "</tr>\n";
  }
  return s + "</table>\n";
}

// a < b with runs of digits compared as numbers ("r2" before "r10").
bool natural_less(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      const std::string x = a.substr(i, ie - i), y = b.substr(j, je - j);
      if (x.size() != y.size()) return x.size() < y.size();  // no leading zeros in names that matter here
      if (x != y) return x < y;
      i = ie, j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i, ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

// The study's error metric per material where compare broke it down
// (compare.json's materials.<name>.<metric>: e.g. one roughness per sphere),
// one row per job; empty when no job has a breakdown.
std::string material_table(const GroupAnalysis& a, const std::vector<SuiteRecord>& records) {
  const Group& g = a.group;
  std::string metric = "flip";
  for (const char* m : {"mae", "rmse", "relmse", "flip"})
    if (g.error_metric.ends_with(std::string(".") + m)) metric = m;
  const std::string prefix = "materials.", suffix = "." + metric;
  std::vector<std::size_t> rows = g.identical;
  for (const AnalysisPoint& p : g.points) rows.push_back(p.record);
  std::sort(rows.begin(), rows.end());
  std::vector<std::string> materials;
  for (std::size_t i : rows)
    for (const auto& [key, value] : records[i].metrics)
      if (key.starts_with(prefix) && key.ends_with(suffix) && key.size() > prefix.size() + suffix.size()) {
        const std::string material = key.substr(prefix.size(), key.size() - prefix.size() - suffix.size());
        if (std::find(materials.begin(), materials.end(), material) == materials.end()) materials.push_back(material);
      }
  if (materials.empty()) return "";
  std::sort(materials.begin(), materials.end(), natural_less);
  std::string s = "<h3>By material</h3>\n<p class=\"hint-text\">" + esc(metric) +
                  " over each material's pixels (<code>materials.&lt;name&gt;." + esc(metric) +
                  "</code> of compare.json).</p>\n<div class=\"scroll\"><table class=\"materials\">\n<tr><th class=\"left\">"
                  "configuration</th><th>cost (median)</th>";
  for (const std::string& m : materials) s += "<th>" + esc(m) + "</th>";
  s += "</tr>\n";
  for (std::size_t i : rows) {
    const SuiteRecord& r = records[i];
    s += "<tr><td class=\"left\">" + esc(r.label) + "</td><td>" + ms(r.cost_ms.median) + "</td>";
    for (const std::string& m : materials) {
      const auto v = r.metrics.find(prefix + m + suffix);
      s += v == r.metrics.end() ? "<td class=\"na\">&mdash;</td>" : "<td>" + num(v->second) + "</td>";
    }
    s += "</tr>\n";
  }
  return s + "</table></div>\n";
}

std::string group_section(std::size_t n, const GroupAnalysis& a, const SuiteReportInput& in) {
  const Group& g = a.group;
  std::vector<std::string> curves;
  for (const Column& c : a.columns)
    if (c.curve) curves.push_back(c.family);
  std::string s = "<section class=\"group\" id=\"g" + std::to_string(n) + "\"><h2>" + esc(g.study) + " &rsaquo; " +
                  esc(g.scene) + "</h2>\n<p class=\"hint-text\">error: <code>" + esc(g.error_metric) +
                  "</code> &middot; " + std::to_string(g.points.size()) + " measured configuration(s)";
  if (!g.unmeasured.empty())
    s += " &middot; " + std::to_string(g.unmeasured.size()) + " without a finite error or cost";
  if (!g.identical.empty())
    s += " &middot; " + std::to_string(g.identical.size()) +
         " identical to the reference (error exactly 0: nothing measured, not ranked)";
  s += "</p>\n";
  if (g.points.empty()) return s + note("Nothing measured: no configuration has a finite error.") + "</section>\n";

  const std::vector<SpeedErrorPoint> points = speed_error_points(g);
  s += speed_error_svg(points, g.error_metric, curves);
  const auto hidden = std::count_if(points.begin(), points.end(), [](const auto& p) { return !plottable(p); });
  s += "<p class=\"hint-text\">Time is each job's cost (median of its runs). The staircase is the Pareto front: the "
       "least error reachable within the time. Curves are joined by a line.";
  if (hidden > 0) s += " " + std::to_string(hidden) + " point(s) with a zero time or error are not drawn.";
  s += "</p>\n<h3>Pareto-optimal configurations</h3>\n" + pictures(a, in);
  s += "<h3>What to pick</h3>\n" + picks(a);
  s += "<h3>Equal time</h3>\n<p class=\"hint-text\">Per budget, the least error each family reaches at that cost or "
       "less.</p>\n<div class=\"scroll\">" + level_table(a, a.equal_time, true) + "</div>\n";
  s += "<h3>Equal error</h3>\n<p class=\"hint-text\">Per target, the least cost at which each family's error is at "
       "most that.</p>\n<div class=\"scroll\">" + level_table(a, a.equal_error, false) + "</div>\n";
  s += "<h3>Crossover</h3>\n<p class=\"hint-text\">The first curve point whose error is at most the family's best "
       "within the same time.</p>\n<div class=\"scroll\">" + crossover_table(a) + "</div>\n";
  s += material_table(a, in.records);
  s += "<h3>Every job</h3>\n<div class=\"scroll\">" + jobs_table(a, in.records) + "</div>\n";
  return s + "</section>\n";
}

std::string header(const SuiteReportInput& in, const std::vector<GroupAnalysis>& groups) {
  std::set<std::string> devices;
  for (const SuiteRecord& r : in.records)
    if (!r.device.empty()) devices.insert(r.device);
  std::string facts = std::to_string(in.records.size()) + " job(s)";
  if (!in.manifest.empty()) facts += " &middot; manifest <code>" + esc(in.manifest) + "</code>";
  if (in.run_s) facts += " &middot; run time " + num(*in.run_s) + "&nbsp;s";
  for (const std::string& d : devices) facts += " &middot; " + esc(d);
  // Which clock timed the raster passes: wall time closed by glFinish, or GL
  // timer queries (records from before raster.pass_clock), which miss
  // llvmpipe's rasterization.
  std::set<std::string> clocks;
  for (const SuiteRecord& r : in.records)
    if (r.backend == "raster" && !r.pass_clock.empty()) clocks.insert(r.pass_clock);
  for (const std::string& c : clocks)
    facts += " &middot; raster passes timed by " +
             std::string(c == "wall" ? "the wall clock closed by glFinish" : "GL timer queries (they miss llvmpipe's "
                                                                            "rasterization)") +
             " (raster.pass_clock=" + esc(c) + ")";
  std::string h = "<header><h1>Suite: " + esc(in.name) + "</h1>\n";
  if (!in.description.empty()) h += "<div class=\"sub\">" + esc(in.description) + "</div>\n";
  h += "<div class=\"sub\">" + facts + "</div>\n<nav>";
  for (std::size_t i = 0; i < groups.size(); ++i)
    h += "<a href=\"#g" + std::to_string(i) + "\">" + esc(groups[i].group.study) + " &rsaquo; " +
         esc(groups[i].group.scene) + "</a>";
  return h + "</nav></header>\n";
}

}  // namespace

std::string suite_report_html(const SuiteReportInput& input) {
  const std::vector<GroupAnalysis> groups = analyse(input.records, input.analysis);
  std::string body;
  for (std::size_t i = 0; i < groups.size(); ++i) body += group_section(i, groups[i], input);
  if (groups.empty()) body = note("No records.");
  // The policy forbids every fetch and every script: the page uses only what it embeds.
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; "
         "style-src 'unsafe-inline'; base-uri 'none'; form-action 'none'\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>Suite: " +
         esc(input.name) + "</title>\n<style>" + report_css() + kSuiteCss + "</style>\n</head>\n<body>\n" +
         header(input, groups) + "<main>\n" + body + "</main>\n</body>\n</html>\n";
}

}  // namespace duo::suite
