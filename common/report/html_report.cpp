#include "common/report/html_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "common/report/base64.h"
#include "common/report/colormap.h"
#include "common/report/html_assets.h"
#include "common/report/html_escape.h"
#include "common/report/json_tables.h"
#include "common/report/png_codec.h"
#include "common/report/svg_plot.h"
#include "common/util/error.h"

namespace duo {
namespace {

using nlohmann::json;

// Overlay colours, chosen to stay apart for the common colour-vision deficiencies.
constexpr Rgb8 kAcneColour = {255, 77, 77};   // red: lit in the reference, shadowed in the raster
constexpr Rgb8 kLeakColour = {51, 195, 255};  // cyan: shadowed in the reference, lit in the raster
constexpr Rgb8 kEdgeColour = {255, 204, 51};  // amber: either flip, within the edge band of the reference's boundary
constexpr float kBackdropDim = 0.4f;          // overlay backdrop brightness, fraction of the grey

std::string fmt(double v) { return std::isfinite(v) ? format_number(json(v)) : std::string("&mdash;"); }

std::string css_rgb(const Rgb8& c) {
  return "rgb(" + std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]) + ")";
}

std::string img_tag(const Rgb8Image& image, const std::string& alt) {
  return "<img src=\"" + png_data_uri(image) + "\" width=\"" + std::to_string(image.width) + "\" height=\"" +
         std::to_string(image.height) + "\" alt=\"" + html_escape(alt) + "\">";
}

// The string at a JSON pointer such as "/reference/scene", or "".
std::string string_at(const json& j, const char* pointer) {
  const json::json_pointer p(pointer);
  return j.contains(p) && j[p].is_string() ? j[p].get<std::string>() : std::string();
}

std::string header(const ReportPage& page, const std::vector<std::pair<std::string, std::string>>& nav) {
  const json& c = page.comparison;
  std::vector<std::string> facts;
  if (const std::string scene = string_at(c, "/reference/scene"); !scene.empty())
    facts.push_back("scene " + html_escape(scene));
  if (c.is_object() && c.contains("width") && c.contains("height") && c["width"].is_number() && c["height"].is_number())
    facts.push_back(format_number(c["width"]) + " &times; " + format_number(c["height"]) + " px");
  const std::string test = string_at(c, "/test/backend"), ref = string_at(c, "/reference/backend");
  if (!test.empty() && !ref.empty()) facts.push_back(html_escape(test) + " against " + html_escape(ref));
  std::string h = "<header><h1>" + html_escape(page.title) + "</h1>\n<div class=\"sub\">";
  for (std::size_t i = 0; i < facts.size(); ++i) h += (i ? " &middot; " : "") + facts[i];
  h += "</div>\n<nav>";
  for (const auto& [id, name] : nav) h += "<a href=\"#" + id + "\">" + name + "</a>";
  return h + "</nav></header>\n";
}

std::string figure(const char* cls, const ReportImage& image) {
  return std::string("<figure class=\"") + cls + "\">" + img_tag(tonemapped_beauty(*image.image), image.title) +
         "<figcaption>" + html_escape(image.title) + "</figcaption></figure>\n";
}

// The raster image (a) and the reference (b) in one viewer: side by side, a
// swipe across them, or a toggle between them in place.
std::string viewer(const ReportImage& a, const ReportImage& b) {
  if (!a.image || !b.image) return figure("single", a.image ? a : b);
  char aspect[32];
  std::snprintf(aspect, sizeof aspect, "%.4f", double(a.image->width()) / std::max(1, a.image->height()));
  return "<div class=\"viewer\" data-mode=\"side\">\n<div class=\"modes\">"
         "<button type=\"button\" data-mode=\"side\">Side by side</button>"
         "<button type=\"button\" data-mode=\"swipe\">Swipe</button>"
         "<button type=\"button\" data-mode=\"toggle\">Toggle</button></div>\n"
         "<div class=\"stack\" style=\"--aspect: " + std::string(aspect) + "\">\n" +
         figure("a", a) + figure("b", b) + "<div class=\"handle\"></div></div>\n" +
         "<input type=\"range\" min=\"0\" max=\"100\" step=\"0.1\" value=\"50\" aria-label=\"swipe position\">\n"
         "<p class=\"hint-text\"><span class=\"side\">Swipe and Toggle compare the two in place.</span>"
         "<span class=\"swipe\">Drag across the image or move the slider: " + html_escape(a.title) +
         " left of the line, " + html_escape(b.title) + " right of it.</span>"
         "<span class=\"toggle\">Click the image, or press T or space, to switch between them.</span></p>\n</div>\n";
}

std::string heatmap(const ReportHeatmap& h) {
  if (h.width < 1 || h.height < 1 || h.values.size() != std::size_t(h.width) * std::size_t(h.height))
    throw InputError("report heat map '" + h.title + "': " + std::to_string(h.values.size()) + " values for " +
                     std::to_string(h.width) + " x " + std::to_string(h.height) + " pixels");
  if (!h.mask.empty() && h.mask.size() != h.values.size())
    throw InputError("report heat map '" + h.title + "': a mask of " + std::to_string(h.mask.size()) + " for " +
                     std::to_string(h.values.size()) + " values");
  double sum = 0;
  float largest = 0;
  std::size_t finite = 0;
  for (std::size_t i = 0; i < h.values.size(); ++i) {
    const float v = h.values[i];
    if (std::isfinite(v)) largest = std::max(largest, v);
    if (std::isfinite(v) && (h.mask.empty() || h.mask[i])) sum += v, ++finite;
  }
  const float max = h.max > 0 && std::isfinite(h.max) ? h.max : (largest > 0 ? largest : 1.0f);
  const Rgb8Image image = magma_image(h.values, h.width, h.height, max);
  return "<figure><figcaption class=\"title\">" + html_escape(h.title) + "</figcaption>" + img_tag(image, h.title) +
         "<div class=\"cbar\"></div><div class=\"cbar-labels\"><span>0</span><span>" + fmt(max / 2) + "</span><span>" +
         fmt(max) + (largest > max ? " and above" : "") + "</span></div><div class=\"legend\">mean " +
         fmt(finite ? sum / double(finite) : NAN) + " over the " + format_number(json(finite)) + " " +
         html_escape(h.pixel_set) + " &middot; largest " + fmt(largest) + "</div></figure>\n";
}

std::string overlay(const ReportOverlay& o) {
  if (!o.base) throw InputError("report overlay '" + o.title + "': no base image");
  const Rgb8Image base = tonemapped_beauty(*o.base);
  const std::size_t n = std::size_t(base.width) * std::size_t(base.height);
  if (o.classes.size() != n)
    throw InputError("report overlay '" + o.title + "': " + std::to_string(o.classes.size()) + " classes for " +
                     std::to_string(n) + " pixels");
  Rgb8Image image{base.width, base.height, std::vector<std::uint8_t>(n * 3)};
  std::size_t counts[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = &base.rgb[i * 3];
    // A dim grey backdrop, so that the artefact colours are the only colour.
    const auto grey = std::uint8_t(std::lround(kBackdropDim * (0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2])));
    const std::uint8_t cls = o.classes[i] <= 3 ? o.classes[i] : 0;
    const Rgb8 c = cls == 1 ? kAcneColour : cls == 2 ? kLeakColour : cls == 3 ? kEdgeColour : Rgb8{grey, grey, grey};
    std::copy(c.begin(), c.end(), image.rgb.begin() + std::ptrdiff_t(i * 3));
    ++counts[cls];
  }
  auto item = [&](const Rgb8& colour, const char* name, std::size_t count, std::size_t of, const char* set) {
    const std::size_t total = of ? of : n;
    return "<span><span class=\"swatch\" style=\"background:" + css_rgb(colour) + "\"></span>" + name + ": " +
           format_number(json(count)) + " px (" + fmt(100.0 * double(count) / double(std::max<std::size_t>(total, 1))) +
           " % of " + format_number(json(total)) + " " + (of ? set : "pixels") + ")</span>";
  };
  return "<figure><figcaption class=\"title\">" + html_escape(o.title) + "</figcaption>" + img_tag(image, o.title) +
         "<div class=\"legend\">" + item(kAcneColour, "acne", counts[1], o.interior_pixels, "interior pixels") +
         item(kLeakColour, "leak", counts[2], o.interior_pixels, "interior pixels") +
         item(kEdgeColour, "edge error", counts[3], o.edge_pixels, "edge pixels") +
         "</div></figure>\n";
}

// One plot per group of points (per reference: errors against different
// references are not comparable), each only when it has two points to set
// against each other; "" when none has.
std::string plot(const ReportPage& page) {
  std::vector<std::string> groups;
  for (const SpeedErrorPoint& p : page.speed_vs_error)
    if (std::find(groups.begin(), groups.end(), p.group) == groups.end()) groups.push_back(p.group);
  std::string s;
  for (const std::string& g : groups) {
    std::vector<SpeedErrorPoint> points;
    for (const SpeedErrorPoint& p : page.speed_vs_error)
      if (p.group == g) points.push_back(p);
    const auto drawn = std::count_if(points.begin(), points.end(), plottable);
    if (drawn < 2) continue;
    if (!g.empty()) s += "<h3>Against " + html_escape(g) + "</h3>\n";
    s += speed_error_svg(points, page.error_metric) +
         "<p class=\"hint-text\">Each point is one technique configuration. The blue staircase is the Pareto front: "
         "the least error any configuration reaches within the time.";
    if (std::size_t(drawn) < points.size())
      s += " " + std::to_string(points.size() - std::size_t(drawn)) + " point(s) with a missing time or error are not shown.";
    s += "</p>\n";
  }
  return s;
}

// A sequence's strip (the reference's sampled frames over the test's) and its
// per-frame error; "" without frames.
std::string motion(const ReportSequence& s) {
  if (s.frames.empty() || s.reference.size() != s.frames.size() || s.test.size() != s.frames.size()) return "";
  std::string rows[2];
  for (std::size_t i = 0; i < s.frames.size(); ++i) {
    const std::string label = "frame " + std::to_string(s.frames[i]);
    for (int r = 0; r < 2; ++r) {
      const Image* image = r == 0 ? s.reference[i] : s.test[i];
      if (!image) continue;
      rows[r] += "<figure>" + img_tag(tonemapped_beauty(*image), label) + "<figcaption>" + html_escape(label) +
                 "</figcaption></figure>";
    }
  }
  std::string out;
  if (!s.reference_preview.empty() && !s.test_preview.empty()) {
    const auto played = [](const std::vector<std::uint8_t>& png, const std::string& what) {
      return "<figure><img src=\"data:image/png;base64," + base64_encode(png) + "\" alt=\"" + what +
             ", played\"><figcaption>" + what + "</figcaption></figure>";
    };
    out += "<h3>Played</h3>\n<div class=\"strip\">" + played(s.reference_preview, "reference") +
           played(s.test_preview, "test") + "</div>\n";
  }
  out += "<h3>Reference</h3>\n<div class=\"strip\">" + rows[0] + "</div>\n<h3>Test</h3>\n<div class=\"strip\">" +
         rows[1] + "</div>\n";
  const std::string series = series_svg(s.series, "frame", s.series_name);
  if (!series.empty()) out += "<h3>" + html_escape(s.series_name) + " per frame</h3>\n" + series;
  return out;
}

// The colour bar's gradient, from the same table as the heat maps.
std::string colour_bar_css() {
  std::string s = ".cbar { background: linear-gradient(to right";
  for (int i = 0; i <= 16; ++i)
    s += ", " + css_rgb(magma_table()[std::size_t(std::min(255, i * 16))]) + " " + std::to_string(i * 100 / 16) + "%";
  return s + "); }\n";
}

// The page's definitions, then those compare.json carries ("definitions":
// {term: text}) for terms the page does not define.
std::vector<std::pair<std::string, std::string>> all_definitions(const ReportPage& page) {
  std::vector<std::pair<std::string, std::string>> all = page.definitions;
  const json& c = page.comparison;
  if (!c.is_object() || !c.contains("definitions") || !c["definitions"].is_object()) return all;
  for (const auto& [term, text] : c["definitions"].items()) {
    const bool known = std::any_of(all.begin(), all.end(), [&term = term](const auto& d) { return d.first == term; });
    if (!known && text.is_string()) all.emplace_back(term, text.get<std::string>());
  }
  return all;
}

std::map<std::string, std::string> hints_from(const std::vector<std::pair<std::string, std::string>>& definitions) {
  std::map<std::string, std::string> hints;
  for (const auto& [term, text] : definitions) hints.emplace(term, text);
  for (const auto& [term, text] : definitions)
    if (const auto dot = term.rfind('.'); dot != std::string::npos) hints.emplace(term.substr(dot + 1), text);
  return hints;
}

}  // namespace

std::string html_report(const ReportPage& page) {
  // Sections, pictures first; each is left out when it has nothing to show.
  std::vector<std::pair<std::string, std::string>> nav;  // (id, heading)
  std::string body;
  auto section = [&](const char* id, const char* name, const std::string& content) {
    if (content.empty()) return;
    nav.emplace_back(id, name);
    body += std::string("<section id=\"") + id + "\"><h2>" + name + "</h2>\n" + content + "</section>\n";
  };
  section("images", "Images", page.test.image || page.reference.image ? viewer(page.test, page.reference) : "");
  section("motion", "Motion", motion(page.sequence));
  const std::vector<std::pair<std::string, std::string>> definitions = all_definitions(page);
  std::string maps, overlays, defs;
  for (const ReportHeatmap& h : page.heatmaps) maps += heatmap(h);
  for (const ReportOverlay& o : page.overlays) overlays += overlay(o);
  for (const auto& [term, text] : definitions)
    defs += "<dt>" + html_escape(term) + "</dt><dd>" + html_escape(text) + "</dd>\n";
  if (!maps.empty()) maps = "<div class=\"grid\">" + maps + "</div>\n";
  // A noisy reference: say when the difference is no larger than its own noise.
  const json& c = page.comparison;
  if (c.is_object() && c.contains("reference_noise") && c["reference_noise"].value("within_floor", false))
    maps = "<p class=\"warn\">Within the reference's noise: the difference (noise-corrected grey MSE " +
           fmt(c["reference_noise"].value("noise_corrected_mse", NAN)) + ") is no larger than the reference's own noise (" +
           fmt(c["reference_noise"].value("mse_floor", NAN)) + "), so these maps and the beauty metrics show that noise "
           "more than the test's error. Render the reference with more samples.</p>\n" + maps;
  if (!overlays.empty())
    overlays = "<div class=\"grid\">" + overlays + "</div>\n<p class=\"hint-text\">Acne: lit in the reference, "
               "shadowed in the raster image. Leak: shadowed in the reference, lit in the raster image. Both 3 px or "
               "more from the reference's shadow edge; edge error: either, nearer.</p>\n";
  if (!defs.empty()) defs = "<dl class=\"defs\">\n" + defs + "</dl>\n";
  section("errors", "Error maps", maps);
  section("artefacts", "Shadow artefacts", overlays);
  section("speed", "Speed against error", plot(page));
  const std::string tables = json_tables_html(page.comparison, hints_from(definitions));
  section("metrics", "Metrics", tables.empty() ? "" : "<div class=\"scroll\">" + tables + "</div>\n");
  section("definitions", "Definitions", defs);
  if (!page.comparison.is_null())
    section("json", "Raw data", "<details><summary>compare.json</summary><pre>" +
                                    html_escape(page.comparison.dump(2)) + "</pre></details>\n");

  // The policy forbids every fetch: the page can only use what it embeds.
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; "
         "style-src 'unsafe-inline'; script-src 'unsafe-inline'; base-uri 'none'; form-action 'none'\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
         html_escape(page.title) + "</title>\n<style>" + report_css() + colour_bar_css() +
         "</style>\n</head>\n<body>\n" + header(page, nav) + "<main>\n" + body + "</main>\n<script>" + report_js() +
         "</script>\n</body>\n</html>\n";
}

}  // namespace duo
