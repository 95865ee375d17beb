#pragma once
// One self-contained HTML page showing how a test render (the rasterizer's)
// differs from a reference (the ray tracer's): pictures first (an image viewer
// with side-by-side, swipe and toggle modes; error heat maps; shadow artefact
// overlays; the speed-vs-error plot), then the metric tables, the definitions
// and the raw JSON. Images are embedded as base64 PNG data: URIs and the script
// is inline, so the page loads with no network and no other file; its Content
// Security Policy forbids fetching anything. Every caller-provided string is
// HTML-escaped.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/image/image.h"
#include "common/report/pareto.h"

namespace duo {

// A render, shown as its beauty (R, G, B) through tonemap_srgb.
struct ReportImage {
  std::string title;             // e.g. "raster (OpenGL)"
  const Image* image = nullptr;  // not owned; null leaves it out
};

// A per-pixel error in the magma colour map, with a colour bar from 0 to max.
struct ReportHeatmap {
  std::string title;          // e.g. "FLIP"
  std::vector<float> values;  // width * height, row 0 at the top; NaN shows as 0
  int width = 0, height = 0;  // pixels
  float max = 1.0f;           // the value shown brightest; larger values clamp. <= 0: the largest value
  // The pixels its mean is over, as the page's numbers are (empty: all), and their name.
  std::vector<std::uint8_t> mask{};
  std::string pixel_set{"pixels"};
};

// Shadow artefacts over a dimmed grey copy of a render.
struct ReportOverlay {
  std::string title;                  // e.g. "shadow artefacts: sun"
  const Image* base = nullptr;        // not owned; its beauty is the backdrop
  std::vector<std::uint8_t> classes;  // base width * height: 0 none, 1 acne, 2 leak, 3 edge error
  // The pixel sets the rates are of, as in compare.json (0: the image's pixels).
  std::size_t interior_pixels{0};  // acne and leak
  std::size_t edge_pixels{0};      // edge error
};

// Two sequences compared frame by frame (compare --frames): a strip of
// sampled frames of each, and a per-frame error plotted against the frame.
struct ReportSequence {
  std::vector<int> frames;                                  // the strip's frame numbers
  std::vector<const Image*> reference, test;                // not owned; one per strip frame
  std::string series_name;                                  // the plotted error, e.g. "beauty.flip"
  std::vector<std::pair<double, double>> series;            // (frame, error), every frame
  // Each sequence played, every frame: animated PNGs (common/report/animated_png.h); empty: none.
  std::vector<std::uint8_t> reference_preview, test_preview;
};

struct ReportPage {
  std::string title;                  // the page heading, e.g. the scene name
  nlohmann::json comparison;          // compare.json; tables follow its shape
  ReportImage reference, test;
  std::vector<ReportHeatmap> heatmaps;
  std::vector<ReportOverlay> overlays;
  ReportSequence sequence;                      // a "Motion" section when it has frames
  std::vector<SpeedErrorPoint> speed_vs_error;  // a plot per group of two or more points; none otherwise
  std::string error_metric;                     // the y axis of the plot, e.g. "beauty.flip"
  // (term, definition) pairs for the definitions section, followed there by
  // the terms of compare.json's own "definitions" object that these leave out.
  // A term equal to a JSON key (or ending in ".key") is also that key's tooltip.
  std::vector<std::pair<std::string, std::string>> definitions;
};

// The page as one HTML document (UTF-8). Throws InputError when a heat map or
// overlay does not have one value per pixel.
std::string html_report(const ReportPage& page);

}  // namespace duo
