#pragma once
// What a suite run's records say, per (study, scene): the Pareto front of
// speed against error, the equal-time and equal-error tables, where the
// ray-traced curve catches up with each raster family, and a short "what to
// pick". Pure functions of the records; suite/suite_report.h turns them into a
// page. Time is always a record's cost_ms.median, error its `error` (lower is
// better).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "common/report/pareto.h"
#include "suite/record.h"

namespace duo::suite {

// One measured configuration within a group.
struct AnalysisPoint {
  std::size_t record = 0;  // index in the records analysed
  std::string family, label;
  bool curve = false;  // a point of the ray-traced error-vs-time curve
  double ms = 0.0;     // cost_ms.median
  double error = 0.0;
};

// The records of one study on one scene.
struct Group {
  std::string study, scene, error_metric;
  std::vector<AnalysisPoint> points;       // finite, non-zero error, in record order
  std::vector<std::size_t> unmeasured;     // records with a non-finite error: listed, not analysed
  // Ray-traced records whose error is exactly 0: the reference's own values (a
  // copy of its configuration, or a channel computed as the reference
  // computes it). Listed, never plotted or advised: they measure nothing. A
  // rasterizer's 0 is a perfect score, and a point like any other.
  std::vector<std::size_t> identical;
  std::vector<std::size_t> references;     // records that other records of the group are judged against
};

// A column of the tables: one technique family, or the curve.
struct Column {
  std::string family;
  bool curve = false;
};

// A table cell: the point (index in Group::points) that answers it, or none.
using Cell = std::optional<std::size_t>;

struct LevelRow {
  double level = 0.0;       // a time budget (ms) or an error target
  std::vector<Cell> cells;  // one per column
};

// Equal time: per budget T, each column's least error among its points with
// cost <= T. Equal error: per target E, each column's least cost among its
// points with error <= E. Ties go to the other quantity, then to record order.
struct LevelTable {
  std::vector<LevelRow> rows;  // by increasing level
};

// Where the curve becomes at least as good as a raster family at equal time:
// the smallest curve time t whose curve error is <= the family's best error
// within t. Before the family's cheapest configuration there is nothing of it
// to run in time t: the curve must then match that cheapest configuration's
// error (so a curve point that is both faster and better counts, and a fast
// but poor one does not).
struct Crossover {
  std::string family, curve_family;
  std::size_t best = 0;        // the family's lowest-error point (the cheaper on a tie)
  Cell curve_point;            // the curve point at t; none: never within the measured range
  Cell family_point;           // the family's best point within t (or its cheapest, when that is slower than t)
};

// The "what to pick" summary. The rules:
//   fastest       the fastest point of the Pareto front (the cheapest point of all)
//   lowest_error  the slowest point of the front (the least error of all)
//   best_raster   the least-error point that is not on the curve
//   good_enough   the cheapest point of any kind with error <= factor x best_raster's
struct Advice {
  Cell fastest, lowest_error, best_raster, good_enough;
  double good_enough_factor = 2.0;
};

struct GroupAnalysis {
  Group group;
  std::vector<std::size_t> front;  // Pareto front (indices in group.points), by increasing time
  std::vector<Column> columns;     // raster families in first-seen order, then the curves
  LevelTable equal_time, equal_error;
  std::vector<Crossover> crossovers;  // per raster family and curve
  Advice advice;
};

struct AnalysisOptions {
  std::vector<double> budgets_ms;     // extra equal-time budgets, ms
  std::vector<double> error_targets;  // extra equal-error targets
  bool automatic_levels = true;       // also the 1-2-5 levels spanning each group's range
  double good_enough_factor = 2.0;    // Advice::good_enough's allowance over the best raster error, > 1
};

// Groups by (study, scene) in first-seen order. A record another record names
// as its reference is the group's reference, never a point.
std::vector<Group> group_records(const std::vector<SuiteRecord>& records);

// The group's points as the plot and pareto_front take them.
std::vector<SpeedErrorPoint> speed_error_points(const Group& group);

// The 1-2-5 x 10^k values within [lo, hi], and the first one above hi when hi
// is not itself one, so that the last level is reached by every point. Empty
// for a non-finite or non-positive range.
std::vector<double> one_two_five_levels(double lo, double hi);

std::vector<Column> columns_of(const Group& group);
LevelTable equal_time_table(const Group& group, const std::vector<Column>& columns,
                            const std::vector<double>& budgets_ms);
LevelTable equal_error_table(const Group& group, const std::vector<Column>& columns,
                             const std::vector<double>& targets);
std::vector<Crossover> crossovers(const Group& group);
Advice advice(const Group& group, const std::vector<std::size_t>& front, double good_enough_factor);

// Everything above, per group.
GroupAnalysis analyse_group(Group group, const AnalysisOptions& options = {});
std::vector<GroupAnalysis> analyse(const std::vector<SuiteRecord>& records, const AnalysisOptions& options = {});

}  // namespace duo::suite
