#include "common/report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>

#include "common/report/html_escape.h"

namespace duo {
namespace {

// Plot geometry, SVG user units (CSS pixels at 100 %).
constexpr double kWidth = 820, kHeight = 480;
constexpr double kLeft = 78, kRight = 24, kTop = 40, kBottom = 56;
constexpr double kPlotW = kWidth - kLeft - kRight;
constexpr double kCharWidth = 6.4;  // average advance of the 11 px label font
// Family colours: distinguishable with the common colour-vision deficiencies.
constexpr const char* kPalette[] = {"#56b4e9", "#e69f00", "#009e73", "#f0e442",
                                    "#cc79a7", "#d55e00", "#0072b2", "#bbbbbb"};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string line(const char* cls, double x1, double y1, double x2, double y2) {
  return std::string("<line class=\"") + cls + "\" x1=\"" + num(x1) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(x2) +
         "\" y2=\"" + num(y2) + "\"/>\n";
}

// `content` must already be escaped.
std::string text(const char* cls, double x, double y, const char* anchor, const std::string& content) {
  return std::string("<text class=\"") + cls + "\" x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"" + anchor +
         "\">" + content + "</text>\n";
}

std::string circle(double x, double y, double r, const char* fill, const char* cls = nullptr) {
  return "<circle cx=\"" + num(x) + "\" cy=\"" + num(y) + "\" r=\"" + num(r) + "\" fill=\"" + fill + "\"" +
         (cls ? std::string(" class=\"") + cls + "\"" : std::string()) + "/>";
}

// A log10 axis range: the data's, padded a little, at least half a decade wide.
struct LogAxis {
  double lo, hi;  // log10 of the ends
  LogAxis(double min, double max) : lo(std::log10(min)), hi(std::log10(max)) {
    const double pad = std::max({0.08 * (hi - lo), 0.25 - 0.5 * (hi - lo), 0.05});
    lo -= pad;
    hi += pad;
  }
  double frac(double v) const { return (std::log10(v) - lo) / (hi - lo); }
  // Labelled ticks: decades, and 2 and 5 within them unless more than 3
  // decades fall in range; the rest of 1..9 are minor ticks.
  void ticks(std::vector<double>& major, std::vector<double>& minor) const {
    const int first = int(std::floor(lo)), last = int(std::ceil(hi));
    int decades = 0;
    for (int e = first; e <= last; ++e) decades += (e >= lo && e <= hi);
    for (int e = first; e <= last; ++e)
      for (int m = 1; m <= 9; ++m) {
        const double v = m * std::pow(10.0, e), l = std::log10(v);
        if (l < lo || l > hi) continue;
        (m == 1 || (decades <= 3 && (m == 2 || m == 5)) ? major : minor).push_back(v);
      }
  }
};

struct Box {
  double x0, y0, x1, y1;
  double overlap(const Box& o) const {
    return std::max(0.0, std::min(x1, o.x1) - std::max(x0, o.x0)) *
           std::max(0.0, std::min(y1, o.y1) - std::max(y0, o.y0));
  }
};

}  // namespace

bool plottable(const SpeedErrorPoint& p) {
  return std::isfinite(p.ms) && std::isfinite(p.error) && p.ms > 0 && p.error >= 0;
}

std::string speed_error_svg(const std::vector<SpeedErrorPoint>& points, const std::string& error_metric,
                            const std::vector<std::string>& line_families) {
  std::vector<SpeedErrorPoint> pts;
  std::copy_if(points.begin(), points.end(), std::back_inserter(pts), plottable);
  if (pts.empty()) return "";
  // Families in first-seen order, one colour each; the legend wraps into rows
  // above the plot, which moves down to make room.
  std::vector<std::string> families;
  for (const SpeedErrorPoint& p : pts)
    if (std::find(families.begin(), families.end(), p.family) == families.end()) families.push_back(p.family);
  const auto legend_name = [](const std::string& f) { return f.empty() ? std::string("(no family)") : f; };
  const auto item_width = [&](const std::string& name) { return 28 + kCharWidth * double(name.size()); };
  const std::string front_legend = "Pareto front (least error for the time)";
  int rows = 1;
  for (double lx = kLeft; const std::string& f : families) {
    if (lx + item_width(legend_name(f)) > kWidth - kRight && lx > kLeft) ++rows, lx = kLeft;
    lx += item_width(legend_name(f));
  }
  constexpr double kLegendRow = 18;
  const double top = kTop + kLegendRow * (rows - 1), height = kHeight + kLegendRow * (rows - 1);
  const double kPlotH = height - top - kBottom;
  // An error of 0 (a perfect score) has no place on a log axis: such points sit
  // on a "0" line a third of a decade below the least positive error.
  double least = std::numeric_limits<double>::infinity(), most = 0.0;
  for (const SpeedErrorPoint& p : pts)
    if (p.error > 0) least = std::min(least, p.error), most = std::max(most, p.error);
  const bool zeros = std::any_of(pts.begin(), pts.end(), [](const SpeedErrorPoint& p) { return p.error == 0; });
  const double zero_at = std::isfinite(least) ? least / std::pow(10.0, 1.0 / 3.0) : 1e-6;
  if (!std::isfinite(least)) least = most = zero_at;
  std::vector<double> shown(pts.size());  // the error each point is drawn at
  for (std::size_t i = 0; i < pts.size(); ++i) shown[i] = pts[i].error > 0 ? pts[i].error : zero_at;
  const auto by_ms = [](const SpeedErrorPoint& a, const SpeedErrorPoint& b) { return a.ms < b.ms; };
  const auto [tmin, tmax] = std::minmax_element(pts.begin(), pts.end(), by_ms);
  const LogAxis ax(tmin->ms, tmax->ms), ay(zeros ? zero_at : least, most);
  auto X = [&](double ms) { return kLeft + ax.frac(ms) * kPlotW; };
  auto Y = [&](double e) { return top + (1.0 - ay.frac(e)) * kPlotH; };
  const std::string metric = html_escape(error_metric.empty() ? std::string("error") : error_metric);

  std::string s = "<svg class=\"plot\" viewBox=\"0 0 " + num(kWidth) + " " + num(height) +
                  "\" role=\"img\" aria-label=\"render time against " + metric + "\">\n";
  s += "<rect class=\"frame\" x=\"" + num(kLeft) + "\" y=\"" + num(top) + "\" width=\"" + num(kPlotW) +
       "\" height=\"" + num(kPlotH) + "\"/>\n";

  // Grid lines and labels at the major ticks, short marks at the minor ones.
  std::vector<double> major, minor;
  ax.ticks(major, minor);
  for (double v : minor) s += line("minor", X(v), top + kPlotH, X(v), top + kPlotH - 4);
  for (double v : major) {
    char label[32];
    std::snprintf(label, sizeof label, "%g", v);
    s += line("grid", X(v), top, X(v), top + kPlotH) + text("tick", X(v), top + kPlotH + 16, "middle", label);
  }
  major.clear();
  minor.clear();
  ay.ticks(major, minor);
  for (double v : minor) s += line("minor", kLeft, Y(v), kLeft + 4, Y(v));
  for (double v : major) {
    if (zeros && v <= zero_at * 1.5) continue;  // the zero line's place
    char label[32];
    std::snprintf(label, sizeof label, "%g", v);
    s += line("grid", kLeft, Y(v), kLeft + kPlotW, Y(v)) + text("tick", kLeft - 6, Y(v) + 4, "end", label);
  }
  if (zeros) s += line("zero", kLeft, Y(zero_at), kLeft + kPlotW, Y(zero_at)) + text("tick", kLeft - 6, Y(zero_at) + 4, "end", "0");
  s += text("axis", kLeft + kPlotW / 2, height - 14, "middle", "render time (ms, log scale)");
  s += "<text class=\"axis\" transform=\"translate(18 " + num(top + kPlotH / 2) +
       ") rotate(-90)\" text-anchor=\"middle\">" + metric + " (log scale)</text>\n";

  // The front as a staircase: after each front point the best error stays
  // until a slower point lowers it; the last step runs to the right edge. Its
  // segments are kept clear of labels, as the points are.
  const std::vector<std::size_t> front = pareto_front(pts);  // on the true errors: 0 is the least
  std::vector<Box> taken;
  std::string path;
  for (std::size_t k = 0; k < front.size(); ++k) {
    const double x = X(pts[front[k]].ms), y = Y(shown[front[k]]);
    const bool more = k + 1 < front.size();
    const double next_x = more ? X(pts[front[k + 1]].ms) : kLeft + kPlotW;
    const double next_y = more ? Y(shown[front[k + 1]]) : y;
    if (k == 0) path.append("M").append(num(x)).append(" ").append(num(y));
    else path.append(" V").append(num(y));
    path.append(" H").append(num(next_x));
    taken.push_back({x, y - 2, next_x, y + 2});
    taken.push_back({next_x - 2, y, next_x + 2, next_y});
  }
  s += "<path class=\"front\" d=\"" + path + "\"/>\n";

  auto colour = [&](const std::string& f) {
    const auto i = std::size_t(std::find(families.begin(), families.end(), f) - families.begin());
    return kPalette[i % std::size(kPalette)];
  };

  // Curves: their points joined by time, under the points themselves.
  for (const std::string& f : line_families) {
    std::vector<std::size_t> curve;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (pts[i].family == f) curve.push_back(i);
    std::stable_sort(curve.begin(), curve.end(), [&](std::size_t a, std::size_t b) { return pts[a].ms < pts[b].ms; });
    if (curve.size() < 2) continue;
    std::string at;
    for (std::size_t i : curve) {
      if (!at.empty()) at += ' ';
      at += num(X(pts[i].ms)) + "," + num(Y(shown[i]));
    }
    s += std::string("<polyline class=\"curve\" fill=\"none\" stroke=\"") + colour(f) +
         "\" stroke-width=\"1.5\" points=\"" + at + "\"/>\n";
  }

  // Points, with their numbers as a tooltip; front points are ringed.
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const SpeedErrorPoint& p = pts[i];
    const bool on_front = std::find(front.begin(), front.end(), i) != front.end();
    char numbers[96];
    std::snprintf(numbers, sizeof numbers, ": %.4g ms, %.4g", p.ms, p.error);
    s += "<g class=\"pt\"><title>" + html_escape(p.label) + " (" + html_escape(p.family) + ")" + numbers + "</title>" +
         circle(X(p.ms), Y(shown[i]), on_front ? 6 : 4.5, colour(p.family), on_front ? "on-front" : nullptr) + "</g>\n";
    taken.push_back({X(p.ms) - 5, Y(shown[i]) - 5, X(p.ms) + 5, Y(shown[i]) + 5});
  }

  // Labels, placed greedily beside their point where they overlap least with
  // the points, the front and the labels already placed, front points first;
  // a label that would still cover another label is left out (thinned). A
  // crowded plot labels only its front. Every point keeps its tooltip.
  constexpr std::size_t kLabelAll = 16;
  std::vector<std::size_t> order(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) order[i] = i;
  const auto is_front = [&](std::size_t i) { return std::find(front.begin(), front.end(), i) != front.end(); };
  std::stable_partition(order.begin(), order.end(), is_front);
  std::vector<Box> labels;
  for (std::size_t i : order) {
    const SpeedErrorPoint& p = pts[i];
    if (pts.size() > kLabelAll && !is_front(i)) continue;
    const double x = X(p.ms), y = Y(shown[i]), w = kCharWidth * double(p.label.size()), h = 12;
    const Box candidates[] = {{x + 8, y - h / 2, x + 8 + w, y + h / 2}, {x - 8 - w, y - h / 2, x - 8, y + h / 2},
                              {x - w / 2, y - 9 - h, x + w / 2, y - 9}, {x - w / 2, y + 9, x + w / 2, y + 9 + h},
                              {x + 6, y - 6 - h, x + 6 + w, y - 6},     {x + 6, y + 6, x + 6 + w, y + 6 + h}};
    double best = std::numeric_limits<double>::infinity();
    Box chosen = candidates[0];
    for (const Box& c : candidates) {
      double cost = 0;
      for (const Box& t : taken) cost += c.overlap(t);
      for (const Box& l : labels) cost += 1e6 * c.overlap(l);  // covering a label is worse than anything
      // Leaving the plot area costs as much as covering a point.
      cost += w * h * double(c.x0 < kLeft || c.x1 > kLeft + kPlotW || c.y0 < top || c.y1 > top + kPlotH);
      if (cost < best) best = cost, chosen = c;
    }
    if (best >= 1e6) continue;  // thinned: it would cover another label
    taken.push_back(chosen);
    labels.push_back(chosen);
    s += text("label", chosen.x0, chosen.y1 - 2, "start", html_escape(p.label));
  }

  // Legend across the top, in rows: families, then the front.
  double lx = kLeft, ly = 20;
  for (const std::string& f : families) {
    const std::string name = legend_name(f);
    if (lx + item_width(name) > kWidth - kRight && lx > kLeft) lx = kLeft, ly += kLegendRow;
    s += circle(lx + 5, ly, 5, colour(f)) + text("legend", lx + 14, ly + 4, "start", html_escape(name));
    lx += item_width(name);
  }
  if (lx + 26 + kCharWidth * double(front_legend.size()) > kWidth - kRight) lx = kLeft, ly += kLegendRow;
  s += "<path class=\"front\" d=\"M" + num(lx) + " " + num(ly - 6) + " H" + num(lx + 10) + " V" + num(ly + 6) + " H" +
       num(lx + 20) + "\"/>" + text("legend", lx + 26, ly + 4, "start", front_legend);
  return s + "</svg>\n";
}

std::string series_svg(const std::vector<std::pair<double, double>>& points, const std::string& x_label,
                       const std::string& y_label) {
  double x_max = 0.0, y_max = 0.0;
  std::size_t finite = 0;
  for (const auto& [x, y] : points)
    if (std::isfinite(x) && std::isfinite(y)) x_max = std::max(x_max, x), y_max = std::max(y_max, y), ++finite;
  if (finite == 0) return "";
  x_max = x_max > 0.0 ? x_max : 1.0;
  y_max = y_max > 0.0 ? y_max : 1.0;
  const double w = 640, h = 220, left = 70, right = 20, top = 15, bottom = 40;
  const auto px = [&](double x) { return left + (w - left - right) * x / x_max; };
  const auto py = [&](double y) { return h - bottom - (h - top - bottom) * y / y_max; };
  char buf[160];
  std::string line;
  for (const auto& [x, y] : points)
    if (std::isfinite(x) && std::isfinite(y)) {
      std::snprintf(buf, sizeof buf, "%s%.1f,%.1f", line.empty() ? "" : " ", px(x), py(y));
      line += buf;
    }
  std::string s = "<svg class=\"series\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 640 220\" role=\"img\" "
                  "aria-label=\"" + html_escape(y_label) + " per " + html_escape(x_label) + "\">\n";
  std::snprintf(buf, sizeof buf, "<path d=\"M%.0f %.0f V%.0f H%.0f\" fill=\"none\" stroke=\"#888\"/>\n", left, top,
                h - bottom, w - right);
  s += buf;
  std::snprintf(buf, sizeof buf, "<text x=\"%.0f\" y=\"%.0f\" text-anchor=\"end\" font-size=\"11\">%.3g</text>\n",
                left - 6, top + 4, y_max);
  s += buf;
  std::snprintf(buf, sizeof buf, "<text x=\"%.0f\" y=\"%.0f\" text-anchor=\"end\" font-size=\"11\">0</text>\n",
                left - 6, h - bottom + 4);
  s += buf;
  std::snprintf(buf, sizeof buf, "<text x=\"%.0f\" y=\"%.0f\" text-anchor=\"end\" font-size=\"11\">%.0f</text>\n",
                w - right, h - bottom + 16, x_max);
  s += buf;
  s += "<text x=\"" + std::to_string(int((w + left) / 2)) + "\" y=\"" + std::to_string(int(h - 6)) +
       "\" text-anchor=\"middle\" font-size=\"12\">" + html_escape(x_label) + "</text>\n";
  s += "<text x=\"14\" y=\"" + std::to_string(int(top + (h - top - bottom) / 2)) +
       "\" text-anchor=\"middle\" font-size=\"12\" transform=\"rotate(-90 14 " +
       std::to_string(int(top + (h - top - bottom) / 2)) + ")\">" + html_escape(y_label) + "</text>\n";
  s += "<polyline points=\"" + line + "\" fill=\"none\" stroke=\"#1f6fb4\" stroke-width=\"2\"/>\n</svg>\n";
  return s;
}

}  // namespace duo
