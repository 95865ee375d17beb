#include "suite/analysis.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

namespace duo::suite {
namespace {

bool in(const AnalysisPoint& p, const Column& c) { return p.family == c.family && p.curve == c.curve; }

// Lexicographic "less" on (error, time) and (time, error); record order
// breaks the remaining ties, as the indices increase with it.
bool less_error(const AnalysisPoint& a, const AnalysisPoint& b) {
  return std::tie(a.error, a.ms, a.record) < std::tie(b.error, b.ms, b.record);
}
bool less_time(const AnalysisPoint& a, const AnalysisPoint& b) {
  return std::tie(a.ms, a.error, a.record) < std::tie(b.ms, b.error, b.record);
}

// The least point under `less` among those `keep` accepts.
template <typename Keep, typename Less>
Cell least(const Group& g, Keep keep, Less less) {
  Cell best;
  for (std::size_t i = 0; i < g.points.size(); ++i)
    if (keep(g.points[i]) && (!best || less(g.points[i], g.points[*best]))) best = i;
  return best;
}

// 1-2-5 x 10^k, dividing for negative k so that 0.05 is the double nearest 0.05.
double one_two_five(int m, int k) { return k >= 0 ? m * std::pow(10.0, k) : m / std::pow(10.0, -k); }

// The automatic levels over [lo, hi] and the given ones, sorted, without repeats.
std::vector<double> levels(double lo, double hi, const std::vector<double>& given, bool automatic) {
  std::vector<double> all = automatic ? one_two_five_levels(lo, hi) : std::vector<double>{};
  for (double v : given)
    if (std::isfinite(v)) all.push_back(v);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

}  // namespace

std::vector<Group> group_records(const std::vector<SuiteRecord>& records) {
  std::set<std::string> referenced;
  for (const SuiteRecord& r : records)
    if (!r.reference.empty()) referenced.insert(r.reference);
  std::vector<Group> groups;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const SuiteRecord& r = records[i];
    if (!r.id.empty() && referenced.count(r.id)) continue;  // a baseline, not a contender
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const Group& x) { return x.study == r.study && x.scene == r.scene; });
    if (g == groups.end()) g = groups.insert(groups.end(), Group{r.study, r.scene, r.error_metric, {}, {}, {}, {}});
    if (g->error_metric.empty()) g->error_metric = r.error_metric;
    if (!std::isfinite(r.error) || !std::isfinite(r.cost_ms.median))
      g->unmeasured.push_back(i);
    else if (r.error == 0.0 && r.backend != "raster")
      g->identical.push_back(i);  // a ray tracer reproducing the reference's own values: nothing was measured
    else
      g->points.push_back({i, r.family, r.label, r.curve, r.cost_ms.median, r.error});
  }
  // Each group's references: the records its members name, wherever they sit.
  for (Group& g : groups) {
    std::set<std::string> ids;
    for (const AnalysisPoint& p : g.points) ids.insert(records[p.record].reference);
    for (std::size_t i : g.unmeasured) ids.insert(records[i].reference);
    for (std::size_t i : g.identical) ids.insert(records[i].reference);
    for (std::size_t i = 0; i < records.size(); ++i)
      if (!records[i].id.empty() && ids.count(records[i].id)) g.references.push_back(i);
  }
  return groups;
}

std::vector<SpeedErrorPoint> speed_error_points(const Group& group) {
  std::vector<SpeedErrorPoint> out;
  for (const AnalysisPoint& p : group.points) out.push_back({p.label, p.family, p.ms, p.error});
  return out;
}

std::vector<double> one_two_five_levels(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo <= 0 || hi < lo) return {};
  std::vector<double> out;
  for (int k = int(std::floor(std::log10(lo))) - 1;; ++k)
    for (int m : {1, 2, 5}) {
      const double v = one_two_five(m, k);
      if (v < lo) continue;
      out.push_back(v);
      if (v >= hi) return out;
    }
}

std::vector<Column> columns_of(const Group& group) {
  std::vector<Column> raster, curves;
  for (const AnalysisPoint& p : group.points) {
    std::vector<Column>& list = p.curve ? curves : raster;
    if (std::none_of(list.begin(), list.end(), [&](const Column& c) { return in(p, c); }))
      list.push_back({p.family, p.curve});
  }
  raster.insert(raster.end(), curves.begin(), curves.end());
  return raster;
}

LevelTable equal_time_table(const Group& group, const std::vector<Column>& columns,
                            const std::vector<double>& budgets_ms) {
  LevelTable t;
  for (double budget : budgets_ms) {
    LevelRow row{budget, {}};
    for (const Column& c : columns)
      row.cells.push_back(
          least(group, [&](const AnalysisPoint& p) { return in(p, c) && p.ms <= budget; }, less_error));
    t.rows.push_back(row);
  }
  return t;
}

LevelTable equal_error_table(const Group& group, const std::vector<Column>& columns,
                             const std::vector<double>& targets) {
  LevelTable t;
  for (double target : targets) {
    LevelRow row{target, {}};
    for (const Column& c : columns)
      row.cells.push_back(
          least(group, [&](const AnalysisPoint& p) { return in(p, c) && p.error <= target; }, less_time));
    t.rows.push_back(row);
  }
  return t;
}

std::vector<Crossover> crossovers(const Group& group) {
  std::vector<Crossover> out;
  const std::vector<Column> columns = columns_of(group);
  for (const Column& f : columns) {
    if (f.curve) continue;
    const auto of_f = [&](const AnalysisPoint& p) { return in(p, f); };
    for (const Column& c : columns) {
      if (!c.curve) continue;
      Crossover x{f.family, c.family, *least(group, of_f, less_error), {}, {}};
      // The curve's points by time; the first that the family cannot beat within its time.
      std::vector<std::size_t> curve;
      for (std::size_t i = 0; i < group.points.size(); ++i)
        if (in(group.points[i], c)) curve.push_back(i);
      std::sort(curve.begin(), curve.end(),
                [&](std::size_t a, std::size_t b) { return less_time(group.points[a], group.points[b]); });
      const Cell cheapest = least(group, of_f, less_time);
      for (std::size_t i : curve) {
        const AnalysisPoint& cp = group.points[i];
        Cell fb = least(group, [&](const AnalysisPoint& p) { return of_f(p) && p.ms <= cp.ms; }, less_error);
        if (!fb) fb = cheapest;
        if (fb && cp.error <= group.points[*fb].error) {
          x.curve_point = i;
          x.family_point = fb;
          break;
        }
      }
      out.push_back(x);
    }
  }
  return out;
}

Advice advice(const Group& group, const std::vector<std::size_t>& front, double good_enough_factor) {
  Advice a;
  a.good_enough_factor = good_enough_factor;
  if (!front.empty()) a.fastest = front.front(), a.lowest_error = front.back();
  a.best_raster = least(group, [](const AnalysisPoint& p) { return !p.curve; }, less_error);
  if (a.best_raster) {
    const double allowed = good_enough_factor * group.points[*a.best_raster].error;
    a.good_enough = least(group, [&](const AnalysisPoint& p) { return p.error <= allowed; }, less_time);
  }
  return a;
}

GroupAnalysis analyse_group(Group group, const AnalysisOptions& options) {
  GroupAnalysis a;
  a.front = pareto_front(speed_error_points(group));
  a.columns = columns_of(group);
  // The automatic levels span the positive values: a zero error or time has no decade.
  const auto range = [&](double AnalysisPoint::*v) {
    double lo = INFINITY, hi = 0;
    for (const AnalysisPoint& p : group.points)
      if (p.*v > 0) lo = std::min(lo, p.*v), hi = std::max(hi, p.*v);
    return std::pair{lo, hi};
  };
  const auto [tmin, tmax] = range(&AnalysisPoint::ms);
  const auto [emin, emax] = range(&AnalysisPoint::error);
  a.equal_time =
      equal_time_table(group, a.columns, levels(tmin, tmax, options.budgets_ms, options.automatic_levels));
  a.equal_error =
      equal_error_table(group, a.columns, levels(emin, emax, options.error_targets, options.automatic_levels));
  a.crossovers = crossovers(group);
  a.advice = advice(group, a.front, options.good_enough_factor);
  a.group = std::move(group);
  return a;
}

std::vector<GroupAnalysis> analyse(const std::vector<SuiteRecord>& records, const AnalysisOptions& options) {
  std::vector<GroupAnalysis> out;
  for (Group& g : group_records(records)) out.push_back(analyse_group(std::move(g), options));
  return out;
}

}  // namespace duo::suite
