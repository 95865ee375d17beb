#pragma once
// Speed against error: one point per technique configuration, and the Pareto
// front of those no other point beats on both time and error.
#include <cstddef>
#include <string>
#include <vector>

namespace duo {

struct SpeedErrorPoint {
  std::string label;   // the configuration, e.g. "pcf 5x5, bias 0.002"
  std::string family;  // the technique it belongs to, e.g. "pcf"; points of a family share a colour
  double ms = 0.0;     // render time, milliseconds
  double error = 0.0;  // the page's error metric (ReportPage::error_metric), lower is better
  std::string group{};  // the reference it is judged against: a page plots each group apart ("" = one plot)
};

// Indices of the front, by increasing time: the points with the least error
// among all points at most as slow. A point is on it when every faster-or-equal
// point has strictly more error; of equal points the first listed is kept.
// Points with a non-finite time or error are ignored.
std::vector<std::size_t> pareto_front(const std::vector<SpeedErrorPoint>& points);

}  // namespace duo
