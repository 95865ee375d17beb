// The scaling plot: three log-log panels side by side, decade grid lines, a
// polyline per (backend, measure) with its fitted exponent in the legend.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bench/scaling.h"

namespace duo::bench {
namespace {

constexpr double kPanelW = 380, kPanelH = 300, kLeft = 56, kTop = 30, kPlotW = 290, kPlotH = 200;

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

struct Series {
  const char* backend;
  const char* measure;
  const char* colour;
  bool dashed;
};
constexpr Series kSeries[] = {{"raytrace", "trace", "#4e9bd6", false},
                              {"raytrace", "bvh_build", "#4e9bd6", true},
                              {"raster", "frame", "#e8a33d", false},
                              {"raster", "shadow", "#e8a33d", true}};

double value(const ScalingPoint& p, const Series& s) {
  return std::string(s.measure) == "trace" || std::string(s.measure) == "frame" ? p.ms.median : p.secondary_ms.median;
}

std::string panel(const ScalingResult& r, const char* axis, const char* x_label, double offset_x) {
  double x0 = 1e300, x1 = 0, y0 = 1e300, y1 = 0;
  for (const ScalingPoint& p : r.points) {
    if (p.axis != axis) continue;
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    for (const Series& s : kSeries)
      if (p.backend == s.backend && value(p, s) > 0) y0 = std::min(y0, value(p, s)), y1 = std::max(y1, value(p, s));
  }
  if (x1 <= 0 || y1 <= 0) return "";
  const double lx0 = std::floor(std::log10(x0)), lx1 = std::ceil(std::log10(x1)) + (x0 == x1);
  const double ly0 = std::floor(std::log10(y0)), ly1 = std::ceil(std::log10(y1)) + (y0 == y1);
  auto X = [&](double x) { return offset_x + kLeft + (std::log10(x) - lx0) / (lx1 - lx0) * kPlotW; };
  auto Y = [&](double y) { return kTop + kPlotH - (std::log10(y) - ly0) / (ly1 - ly0) * kPlotH; };
  std::string s = "<rect x=\"" + num(offset_x + kLeft) + "\" y=\"" + num(kTop) + "\" width=\"" + num(kPlotW) +
                  "\" height=\"" + num(kPlotH) + "\" fill=\"none\" stroke=\"#888\"/>\n";
  for (int e = int(lx0); e <= int(lx1); ++e) {  // whole decades: an integer counter
    const double d = e;
    char t[32];
    std::snprintf(t, sizeof t, "1e%g", d);
    s += "<line x1=\"" + num(X(std::pow(10, d))) + "\" y1=\"" + num(kTop) + "\" x2=\"" + num(X(std::pow(10, d))) +
         "\" y2=\"" + num(kTop + kPlotH) + "\" stroke=\"#ddd\"/><text x=\"" + num(X(std::pow(10, d))) + "\" y=\"" +
         num(kTop + kPlotH + 14) + "\" text-anchor=\"middle\">" + t + "</text>\n";
  }
  for (int e = int(ly0); e <= int(ly1); ++e) {
    const double d = e;
    char t[32];
    std::snprintf(t, sizeof t, "%g", std::pow(10, d));
    s += "<line x1=\"" + num(offset_x + kLeft) + "\" y1=\"" + num(Y(std::pow(10, d))) + "\" x2=\"" +
         num(offset_x + kLeft + kPlotW) + "\" y2=\"" + num(Y(std::pow(10, d))) + "\" stroke=\"#ddd\"/><text x=\"" +
         num(offset_x + kLeft - 4) + "\" y=\"" + num(Y(std::pow(10, d)) + 4) + "\" text-anchor=\"end\">" + t + "</text>\n";
  }
  s += "<text x=\"" + num(offset_x + kLeft + kPlotW / 2) + "\" y=\"" + num(kTop + kPlotH + 32) +
       "\" text-anchor=\"middle\">" + x_label + " (log)</text>\n";
  s += "<text x=\"" + num(offset_x + 14) + "\" y=\"" + num(kTop + kPlotH / 2) + "\" transform=\"rotate(-90 " +
       num(offset_x + 14) + " " + num(kTop + kPlotH / 2) + ")\" text-anchor=\"middle\">ms (log)</text>\n";
  double legend_y = kTop + kPlotH + 48;
  for (const Series& series : kSeries) {
    std::string points;
    for (const ScalingPoint& p : r.points)
      if (p.axis == axis && p.backend == series.backend && value(p, series) > 0)
        points += num(X(p.x)) + "," + num(Y(value(p, series))) + " ";
    if (points.empty()) continue;
    s += std::string("<polyline fill=\"none\" stroke=\"") + series.colour + "\" stroke-width=\"2\"" +
         (series.dashed ? " stroke-dasharray=\"5 3\"" : "") + " points=\"" + points + "\"/>\n";
    for (const Fit& f : r.fits)
      if (f.axis == axis && f.backend == series.backend && f.measure == series.measure) {
        char t[160];
        std::snprintf(t, sizeof t, "%s %s: exponent %.2f%s%s", series.backend, series.measure, f.exponent,
                      f.expectation.empty() ? "" : (", expected " + f.expectation).c_str(),
                      f.expectation.empty() ? "" : (f.meets ? " (holds)" : " (does not hold)"));
        s += std::string("<text x=\"") + num(offset_x + kLeft) + "\" y=\"" + num(legend_y) + "\" fill=\"" +
             series.colour + "\">" + t + "</text>\n";
        legend_y += 14;
      }
  }
  return s;
}

}  // namespace

std::string scaling_svg(const ScalingResult& r) {
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(3 * kPanelW) + "\" height=\"" +
                  num(kPanelH + 40) + "\" font-family=\"sans-serif\" font-size=\"11\">\n"
                  "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += panel(r, "triangles", "triangles (1024² pixels)", 0);
  s += panel(r, "pixels", "pixels (100k triangles)", kPanelW);
  s += panel(r, "lights", "lights (100k triangles, 512²)", 2 * kPanelW);
  return s + "</svg>\n";
}

}  // namespace duo::bench
