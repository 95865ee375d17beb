// The analysis of suite records on hand-made points whose answers can be
// worked out by hand: grouping, the Pareto front, the equal-time and
// equal-error tables, crossovers and the "what to pick" rules.
#include "suite/analysis.h"

#include <cmath>
#include <cstdio>
#include <optional>

#include <gtest/gtest.h>

namespace duo::suite {
namespace {

SuiteRecord rec(const std::string& study, const std::string& scene, const std::string& family, double ms,
                double error, bool curve = false) {
  SuiteRecord r;
  r.study = study;
  r.scene = scene;
  r.family = family;
  char at[32];
  std::snprintf(at, sizeof at, "@%g", ms);
  r.label = family + at;
  r.curve = curve;
  r.cost_ms = {ms, ms * 0.9, ms * 1.2};
  r.error = error;
  r.error_metric = study + ".rmse";
  r.id = r.label + "/" + scene + "/" + study;
  r.reference = "ref/" + scene + "/" + study;
  return r;
}

// The labels of some cells: "" for none.
std::vector<std::string> labels(const Group& g, const std::vector<Cell>& cells) {
  std::vector<std::string> out;
  for (const Cell& c : cells) out.push_back(c ? g.points[*c].label : "");
  return out;
}
std::string label(const Group& g, const Cell& c) { return c ? g.points[*c].label : ""; }

// One shadow study on one scene. Worked out by hand:
//   front (by time)  hard@1 (0.3), hard@1.5 (0.2), pcf@3 (0.09), pcf@6 (0.05), pt@40 (0.04), pt@160 (0.01)
//   hard@2 (0.2) is as good as hard@1.5 but slower; vsm@6 (0.05) ties pcf@6 exactly and comes later;
//   pcf@6 (0.08) is as fast as pcf@6 (0.05) with more error; "broken" has no error.
std::vector<SuiteRecord> shadow_records() {
  return {rec("shadow", "a", "hard", 1, 0.30),       rec("shadow", "a", "hard", 2, 0.20),
          rec("shadow", "a", "hard", 1.5, 0.20),     rec("shadow", "a", "pcf", 3, 0.09),
          rec("shadow", "a", "pcf", 6, 0.05),        rec("shadow", "a", "pcf", 6, 0.08),
          rec("shadow", "a", "pcf", 0.5, NAN),       rec("shadow", "a", "vsm", 6, 0.05),
          rec("shadow", "a", "pt", 4, 0.50, true),   rec("shadow", "a", "pt", 10, 0.15, true),
          rec("shadow", "a", "pt", 40, 0.04, true),  rec("shadow", "a", "pt", 160, 0.01, true)};
}

GroupAnalysis shadow_analysis(const AnalysisOptions& options) {
  const std::vector<GroupAnalysis> all = analyse(shadow_records(), options);
  EXPECT_EQ(all.size(), 1u);
  return all.at(0);
}

TEST(SuiteAnalysis, GroupsByStudyAndSceneAndKeepsReferencesApart) {
  std::vector<SuiteRecord> r = {rec("shadow", "a", "pcf", 1, 0.1), rec("shadow", "b", "pcf", 1, 0.2),
                                rec("ao", "a", "ssao", 2, 0.3),    rec("shadow", "a", "vsm", 3, NAN),
                                rec("shadow", "b", "vsm", 4, 0.4), rec("ao", "a", "gtao", 5, INFINITY)};
  SuiteRecord ref = rec("shadow", "a", "raytrace", 50, 0.0);
  ref.id = "ref/a/shadow";  // what the shadow records on scene a are judged against
  ref.reference.clear();
  r.insert(r.begin() + 1, ref);
  const std::vector<Group> groups = group_records(r);
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].study, "shadow");
  EXPECT_EQ(groups[0].scene, "a");
  EXPECT_EQ(groups[1].scene, "b");
  EXPECT_EQ(groups[2].study, "ao");
  EXPECT_EQ(groups[2].error_metric, "ao.rmse");
  // The reference is neither a point nor unmeasured, but the group's reference.
  ASSERT_EQ(groups[0].points.size(), 1u);
  EXPECT_EQ(groups[0].points[0].record, 0u);
  EXPECT_EQ(groups[0].unmeasured, (std::vector<std::size_t>{4}));
  EXPECT_EQ(groups[0].references, (std::vector<std::size_t>{1}));
  EXPECT_TRUE(groups[1].references.empty());  // no record of scene b's reference
  ASSERT_EQ(groups[1].points.size(), 2u);
  EXPECT_EQ(groups[1].points[1].record, 5u);
  EXPECT_EQ(groups[1].points[1].ms, 4.0);  // cost_ms.median
  EXPECT_EQ(groups[2].unmeasured, (std::vector<std::size_t>{6}));  // an infinite error is not finite either
}

TEST(SuiteAnalysis, ParetoFrontOverRasterAndCurveWithTiesAndMissingErrors) {
  const GroupAnalysis a = shadow_analysis({});
  EXPECT_EQ(labels(a.group, {a.front.begin(), a.front.end()}),
            (std::vector<std::string>{"hard@1", "hard@1.5", "pcf@3", "pcf@6", "pt@40", "pt@160"}));
  // The pcf@6 on the front is the one with error 0.05, and it is pcf's, not vsm's.
  EXPECT_EQ(a.group.points[a.front[3]].error, 0.05);
  EXPECT_EQ(a.group.points[a.front[3]].family, "pcf");
  EXPECT_EQ(a.group.unmeasured.size(), 1u);
  EXPECT_EQ(a.group.points.size(), 11u);
}

TEST(SuiteAnalysis, OneTwoFiveLevels) {
  EXPECT_EQ(one_two_five_levels(1.3, 40), (std::vector<double>{2, 5, 10, 20, 50}));
  EXPECT_EQ(one_two_five_levels(1, 100), (std::vector<double>{1, 2, 5, 10, 20, 50, 100}));  // ends included
  EXPECT_EQ(one_two_five_levels(0.003, 0.011), (std::vector<double>{0.005, 0.01, 0.02}));
  EXPECT_EQ(one_two_five_levels(0.05, 0.05), (std::vector<double>{0.05}));
  EXPECT_EQ(one_two_five_levels(3, 4), (std::vector<double>{5}));  // none inside: the next one up
  EXPECT_TRUE(one_two_five_levels(0, 1).empty());
  EXPECT_TRUE(one_two_five_levels(1, NAN).empty());
}

TEST(SuiteAnalysis, EqualTimeTable) {
  AnalysisOptions o;
  o.automatic_levels = false;
  o.budgets_ms = {100, 0.5, 3, 2, 5, 3};  // sorted and de-duplicated by the analysis
  const GroupAnalysis a = shadow_analysis(o);
  ASSERT_EQ(a.columns.size(), 4u);
  EXPECT_EQ(a.columns[0].family, "hard");
  EXPECT_EQ(a.columns[2].family, "vsm");
  EXPECT_EQ(a.columns[3].family, "pt");
  EXPECT_TRUE(a.columns[3].curve);
  ASSERT_EQ(a.equal_time.rows.size(), 5u);
  const std::vector<double> budgets = {0.5, 2, 3, 5, 100};
  const std::vector<std::vector<std::string>> expected = {
      {"", "", "", ""},                             // 0.5 ms: the only pcf point this fast has no error
      {"hard@1.5", "", "", ""},                     // hard@1.5 and hard@2 tie on error: the cheaper
      {"hard@1.5", "pcf@3", "", ""},                // a cost equal to the budget is within it
      {"hard@1.5", "pcf@3", "", "pt@4"},
      {"hard@1.5", "pcf@6", "vsm@6", "pt@40"}};  // pt@160 is over budget
  for (std::size_t i = 0; i < budgets.size(); ++i) {
    EXPECT_EQ(a.equal_time.rows[i].level, budgets[i]);
    EXPECT_EQ(labels(a.group, a.equal_time.rows[i].cells), expected[i]) << budgets[i] << " ms";
  }
  EXPECT_EQ(a.group.points[*a.equal_time.rows[4].cells[1]].error, 0.05);  // not pcf@6's 0.08
}

TEST(SuiteAnalysis, EqualErrorTable) {
  AnalysisOptions o;
  o.automatic_levels = false;
  o.error_targets = {0.01, 0.05, 0.2, 1, 0.001};
  const GroupAnalysis a = shadow_analysis(o);
  ASSERT_EQ(a.equal_error.rows.size(), 5u);
  const std::vector<std::vector<std::string>> expected = {
      {"", "", "", ""},                             // 0.001: nothing is that good
      {"", "", "", "pt@160"},                       // 0.01: only the longest curve point
      {"", "pcf@6", "vsm@6", "pt@40"},              // an error equal to the target reaches it
      {"hard@1.5", "pcf@3", "vsm@6", "pt@10"},
      {"hard@1", "pcf@3", "vsm@6", "pt@4"}};
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(labels(a.group, a.equal_error.rows[i].cells), expected[i]) << a.equal_error.rows[i].level;
}

TEST(SuiteAnalysis, AutomaticLevelsSpanTheGroup) {
  AnalysisOptions o;
  o.budgets_ms = {7};  // joins the automatic ones
  const GroupAnalysis a = shadow_analysis(o);
  std::vector<double> times, errors;
  for (const LevelRow& r : a.equal_time.rows) times.push_back(r.level);
  for (const LevelRow& r : a.equal_error.rows) errors.push_back(r.level);
  EXPECT_EQ(times, (std::vector<double>{1, 2, 5, 7, 10, 20, 50, 100, 200}));  // 1 … 160 ms
  EXPECT_EQ(errors, (std::vector<double>{0.01, 0.02, 0.05, 0.1, 0.2, 0.5}));  // 0.01 … 0.5
}

TEST(SuiteAnalysis, CrossoverWithTheCurve) {
  const GroupAnalysis a = shadow_analysis({});
  ASSERT_EQ(a.crossovers.size(), 3u);  // hard, pcf, vsm against pt
  const Crossover& hard = a.crossovers[0];
  EXPECT_EQ(hard.family, "hard");
  EXPECT_EQ(hard.curve_family, "pt");
  EXPECT_EQ(label(a.group, hard.best), "hard@1.5");
  // At 4 ms the curve's 0.5 loses to hard's 0.2; at 10 ms its 0.15 wins.
  EXPECT_EQ(label(a.group, hard.curve_point), "pt@10");
  EXPECT_EQ(label(a.group, hard.family_point), "hard@1.5");
  // pcf's 0.05 within 10 ms beats the curve's 0.15; at 40 ms the curve's 0.04 does not lose.
  EXPECT_EQ(label(a.group, a.crossovers[1].curve_point), "pt@40");
  EXPECT_EQ(label(a.group, a.crossovers[1].family_point), "pcf@6");
  EXPECT_EQ(a.group.points[*a.crossovers[1].family_point].error, 0.05);
}

TEST(SuiteAnalysis, CrossoverNeverAndBeforeTheFamilysCheapest) {
  const std::vector<SuiteRecord> r = {rec("ao", "s", "good", 2, 0.005), rec("ao", "s", "late", 50, 0.6),
                                      rec("ao", "s", "rt", 4, 0.5, true), rec("ao", "s", "rt", 100, 0.3, true)};
  const GroupAnalysis a = analyse(r).at(0);
  ASSERT_EQ(a.crossovers.size(), 2u);
  EXPECT_EQ(a.crossovers[0].family, "good");
  EXPECT_FALSE(a.crossovers[0].curve_point);  // 0.5 and 0.3 never reach 0.005
  EXPECT_FALSE(a.crossovers[0].family_point);
  EXPECT_EQ(label(a.group, a.crossovers[0].best), "good@2");
  // "late" has nothing within 4 ms; its cheapest configuration (50 ms) reaches 0.6, which the curve's
  // 0.5 at 4 ms beats: faster and better, the crossover is at 4 ms.
  EXPECT_EQ(label(a.group, a.crossovers[1].curve_point), "rt@4");
  EXPECT_EQ(label(a.group, a.crossovers[1].family_point), "late@50");
  // A fast but poor curve point is no crossover: 0.9 at 1 ms against "good"'s cheapest 0.005 at 2 ms.
  const GroupAnalysis poor = analyse({r[0], rec("ao", "s", "rt", 1, 0.9, true)}).at(0);
  EXPECT_FALSE(poor.crossovers.at(0).curve_point);
  // Without a curve there is nothing to cross.
  EXPECT_TRUE(analyse({r[0], r[1]}).at(0).crossovers.empty());
}

TEST(SuiteAnalysis, WhatToPick) {
  const GroupAnalysis a = shadow_analysis({});
  EXPECT_EQ(label(a.group, a.advice.fastest), "hard@1");
  EXPECT_EQ(label(a.group, a.advice.lowest_error), "pt@160");
  EXPECT_EQ(label(a.group, a.advice.best_raster), "pcf@6");  // ties vsm@6 exactly and comes first
  // Within 2 x 0.05: pcf@3's 0.09 is the cheapest.
  EXPECT_EQ(label(a.group, a.advice.good_enough), "pcf@3");
  AnalysisOptions strict;
  strict.good_enough_factor = 1.5;  // within 0.075: pcf@6 itself
  EXPECT_EQ(label(shadow_analysis(strict).group, shadow_analysis(strict).advice.good_enough), "pcf@6");
  // A curve-only group has no raster advice but still a fastest point.
  const GroupAnalysis c = analyse({rec("x", "s", "rt", 4, 0.5, true)}).at(0);
  EXPECT_EQ(label(c.group, c.advice.fastest), "rt@4");
  EXPECT_FALSE(c.advice.best_raster);
  EXPECT_FALSE(c.advice.good_enough);
}

// A ray-traced record whose error is exactly 0 reproduces its reference (a
// copy of its configuration, or a channel computed as the reference computes
// it): it is listed as identical, never a point, so neither the front nor
// what to pick can name it. A rasterizer's 0 is a perfect score and stays.
TEST(SuiteAnalysis, ZeroErrorRayTracedRecordsAreIdenticalNotPoints) {
  std::vector<SuiteRecord> records = shadow_records();
  records.push_back(rec("shadow", "a", "pt", 0.1, 0.0, true));  // as fast as anything, and "perfect"
  const GroupAnalysis a = analyse(records).at(0);
  ASSERT_EQ(a.group.identical.size(), 1u);
  EXPECT_EQ(records[a.group.identical[0]].label, "pt@0.1");
  EXPECT_EQ(a.group.points.size(), shadow_analysis({}).group.points.size());
  EXPECT_EQ(label(a.group, a.advice.fastest), "hard@1");
  EXPECT_EQ(label(a.group, a.advice.lowest_error), "pt@160");
  records.back().backend = "raster";
  const GroupAnalysis perfect = analyse(records).at(0);
  EXPECT_TRUE(perfect.group.identical.empty());
  EXPECT_EQ(label(perfect.group, perfect.advice.lowest_error), "pt@0.1");
}

}  // namespace
}  // namespace duo::suite
