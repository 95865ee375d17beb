#include "common/report/pareto.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace duo {

std::vector<std::size_t> pareto_front(const std::vector<SpeedErrorPoint>& points) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (std::isfinite(points[i].ms) && std::isfinite(points[i].error)) order.push_back(i);
  // Fastest first; at equal time the smaller error first, so it is the one kept.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (points[a].ms != points[b].ms) return points[a].ms < points[b].ms;
    return points[a].error < points[b].error;
  });
  // Sweeping by time, a point joins the front when it improves on the best
  // error seen so far.
  std::vector<std::size_t> front;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i : order)
    if (points[i].error < best) {
      best = points[i].error;
      front.push_back(i);
    }
  return front;
}

}  // namespace duo
