#pragma once
// The speed-vs-error plot as inline SVG: log-log axes, a point per technique
// configuration coloured by family and labelled (only the front's points when
// more than 16 crowd the plot, and no label over another: each point keeps its
// tooltip), and the Pareto front drawn as the staircase "least error reachable
// within this time". Errors of exactly 0 sit on a line marked 0 below the rest.
#include <string>
#include <vector>

#include "common/report/pareto.h"

namespace duo {

// Whether a point can be drawn: finite, positive time, finite error ≥ 0.
bool plottable(const SpeedErrorPoint& p);

// An <svg> element (escaped labels), or "" when no point is plottable.
// `error_metric` names the y axis. The points of each family named in
// `line_families` are also joined by a line in order of time: a curve, such as
// a ray tracer's error against its sample count.
std::string speed_error_svg(const std::vector<SpeedErrorPoint>& points, const std::string& error_metric,
                            const std::vector<std::string>& line_families = {});

// A series (x, y) as one line on linear axes from 0 to its largest x and y
// (a sequence's error per frame), "" without a finite point. Labels escaped.
std::string series_svg(const std::vector<std::pair<double, double>>& points, const std::string& x_label,
                       const std::string& y_label);

}  // namespace duo
