// The bench plan writers (bench/plan_benchmark_report.h) on cells built here: the OMPL log read back by
// the grammar ompl_benchmark_statistics.py (OMPL 1.5.2) parses, written out here; the table's figures
// against hand-computed medians and percentiles; srs_chart's comparison line; and `srsplan bench plan
// --out --ompl-log` on a real scenario, its files read back.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/plan_benchmark_report.h"
#include "test_support.h"

namespace srsplan::bench {
namespace {

using testing::ReadText;
using testing::RunSrsplan;
using testing::ScopedTempDir;

PlanRun Run(std::uint32_t seed, bool solved, double planning_s, double length) {
  PlanRun r;
  r.seed = seed;
  r.status = solved ? planner::PlanStatus::kSolved : planner::PlanStatus::kNotSolved;
  r.ompl_status = solved ? 6 : 4;
  r.planning_s = planning_s;
  r.simplify_s = planning_s / 10;
  r.total_s = planning_s * 1.2;
  r.joint_length_rad = solved ? length : 0.0;
  r.max_violation = solved ? 1e-12 : 0.0;
  r.raw_states = solved ? 5 : 0;
  r.simplified_states = solved ? 3 : 0;
  r.path_states = solved ? 40 : 0;
  r.checked_states = 100 * seed;
  r.collision_queries = 50 * seed;
  r.projection_calls = 120 * seed;
  return r;
}

PlanCell Cell(planner::Projection projection, const std::vector<PlanRun>& runs) {
  PlanCell c;
  c.projection = projection;
  c.planner = "RRTConnect";
  c.time_limit_s = 10.0;
  c.run_records = runs;
  c.runs = static_cast<int>(runs.size());
  for (const PlanRun& r : runs) c.solved += r.solved();
  return c;
}

std::vector<PlanCell> Cells() {
  return {Cell(planner::Projection::kSrsChart, {Run(1, true, 0.01, 5.0), Run(2, true, 0.02, 6.0), Run(3, true, 0.03, 7.0)}),
          Cell(planner::Projection::kAtlas,
               {Run(1, true, 0.5, 5.5), Run(2, false, 10.0, 0), Run(3, true, 0.3, 6.5), Run(4, true, 0.1, 7.5), Run(5, true, 0.2, 5.0)})};
}

// One planner block of the log.
struct LoggedPlanner {
  std::string name;
  std::map<std::string, std::string> common;
  std::vector<std::pair<std::string, std::string>> properties;  // name, type
  std::vector<std::vector<std::string>> runs;
};
struct Log {
  std::string version, experiment, host, date, setup, cpu, seed;
  double time_limit{0}, memory{0}, total{0};
  int runs_per_planner{0};
  std::vector<std::string> status_names;
  std::vector<LoggedPlanner> planners;
};

std::vector<std::string> Tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> t;
  std::string w;
  while (in >> w) t.push_back(w);
  return t;
}

// The grammar of ompl_benchmark_statistics.py's readBenchmarkLog (OMPL 1.5.2), transcribed: each
// header line is checked for the tokens the script matches on, values at the positions it reads.
Log ParseLog(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  Log log;
  auto next = [&]() {
    EXPECT_TRUE(static_cast<bool>(std::getline(in, line))) << "log ends early";
    return Tokens(line);
  };
  auto block = [&]() {
    std::getline(in, line);
    EXPECT_EQ(line.rfind("<<<|", 0), 0u) << line;
    std::string value;
    while (std::getline(in, line) && line.rfind("|>>>", 0) != 0) value += line + "\n";
    return value;
  };
  auto t = next();
  EXPECT_GE(t.size(), 3u);
  EXPECT_EQ(t[1], "version");
  log.version = t.back();
  t = next();
  EXPECT_EQ(t[0], "Experiment");
  log.experiment = t.back();
  t = next();
  EXPECT_EQ(t[t.size() - 2] + " " + t.back(), "experiment properties");
  for (int i = 0, n = std::stoi(t[0]); i < n; ++i) next();
  t = next();
  EXPECT_EQ(t[0], "Running");
  log.host = t.back();
  std::getline(in, line);
  EXPECT_EQ(line.rfind("Starting", 0), 0u);
  log.date = line.substr(std::string("Starting at ").size());
  log.setup = block();
  log.cpu = block();
  t = next();
  EXPECT_EQ(t[t.size() - 2] + " " + t.back(), "random seed");
  log.seed = t[0];
  t = next();
  EXPECT_EQ(t[t.size() - 3] + " " + t[t.size() - 2] + " " + t.back(), "seconds per run");
  log.time_limit = std::stod(t[0]);
  t = next();
  EXPECT_EQ(t[t.size() - 3] + " " + t[t.size() - 2] + " " + t.back(), "MB per run");
  log.memory = std::stod(t[0]);
  t = next();
  EXPECT_EQ(t[t.size() - 3] + " " + t[t.size() - 2] + " " + t.back(), "runs per planner");
  log.runs_per_planner = std::stoi(t[0]);
  t = next();
  EXPECT_EQ(t[t.size() - 3] + " " + t[t.size() - 2] + " " + t.back(), "collect the data");
  log.total = std::stod(t[0]);
  t = next();
  EXPECT_EQ(t[t.size() - 2], "enum");
  for (int i = 0, n = std::stoi(t[0]); i < n; ++i) {
    std::getline(in, line);
    std::stringstream ss(line);
    std::string item;
    std::getline(ss, item, '|');
    EXPECT_EQ(item, "status");
    while (std::getline(ss, item, '|')) log.status_names.push_back(item);
  }
  t = next();
  EXPECT_EQ(t.back(), "planners");
  for (int p = 0, np = std::stoi(t[0]); p < np; ++p) {
    LoggedPlanner lp;
    std::getline(in, lp.name);
    t = next();
    for (int i = 0, n = std::stoi(t[0]); i < n; ++i) {
      std::getline(in, line);
      const auto eq = line.find(" = ");
      EXPECT_NE(eq, std::string::npos) << line;
      lp.common[line.substr(0, eq)] = line.substr(eq + 3);
    }
    t = next();
    for (int i = 0, n = std::stoi(t[0]); i < n; ++i) {
      const auto f = next();
      std::string name;
      for (std::size_t k = 0; k + 1 < f.size(); ++k) name += (k ? " " : "") + f[k];
      lp.properties.emplace_back(name, f.back());
    }
    t = next();
    EXPECT_EQ(t.back(), "runs");
    for (int r = 0, nr = std::stoi(t[0]); r < nr; ++r) {
      std::getline(in, line);
      std::vector<std::string> values;
      std::size_t pos = 0, semi;
      while ((semi = line.find(';', pos)) != std::string::npos) {
        std::string v = line.substr(pos, semi - pos);
        const auto a = v.find_first_not_of(' '), b = v.find_last_not_of(' ');
        values.push_back(a == std::string::npos ? "" : v.substr(a, b - a + 1));
        pos = semi + 1;
      }
      lp.runs.push_back(values);
    }
    std::getline(in, line);
    EXPECT_EQ(line, ".");
    log.planners.push_back(lp);
  }
  return log;
}

PlanBenchmarkInfo Info() {
  PlanBenchmarkInfo info;
  info.experiment = "plan_test";
  info.host = "testhost";
  info.cpu = "a CPU, 2 cores";
  info.date = "2026-12-21 10:00:00";
  info.first_seed = 1;
  info.time_limit_s = 10.0;
  info.runs = 5;
  info.total_s = 12.5;
  info.setup = "srsplan bench plan test";
  info.ompl_version = "1.5.2";
  return info;
}

std::string Value(const LoggedPlanner& p, int run, const std::string& property) {
  for (std::size_t i = 0; i < p.properties.size(); ++i) {
    if (p.properties[i].first == property) return p.runs[static_cast<std::size_t>(run)][i];
  }
  ADD_FAILURE() << "no property " << property;
  return "";
}

TEST(PlanBenchmarkReport, TheOmplLogReadsBackByTheGrammarOfOmplsStatisticsScript) {
  const Log log = ParseLog(OmplBenchmarkLog(Cells(), Info()));
  EXPECT_EQ(log.version, "1.5.2");
  EXPECT_EQ(log.experiment, "plan_test");
  EXPECT_EQ(log.host, "testhost");
  EXPECT_EQ(log.date, "2026-12-21 10:00:00");
  EXPECT_EQ(log.setup, "srsplan bench plan test\n");
  EXPECT_EQ(log.seed, "1");
  EXPECT_EQ(log.time_limit, 10.0);
  EXPECT_EQ(log.runs_per_planner, 5);
  EXPECT_EQ(log.total, 12.5);
  // OMPL's PlannerStatus names in their order (OMPL 1.5.2): the ENUM values index them.
  ASSERT_GE(log.status_names.size(), 7u);
  EXPECT_EQ(log.status_names[4], "Timeout");
  EXPECT_EQ(log.status_names[6], "Exact solution");
  ASSERT_EQ(log.planners.size(), 2u);
  EXPECT_EQ(log.planners[0].name, "geometric_RRTConnect_srs_chart");
  EXPECT_EQ(log.planners[1].name, "geometric_RRTConnect_atlas");
  EXPECT_EQ(log.planners[1].common.at("space"), "atlas");
  const LoggedPlanner& atlas = log.planners[1];
  ASSERT_EQ(atlas.runs.size(), 5u);
  for (const auto& [name, type] : atlas.properties) {
    EXPECT_TRUE(type == "REAL" || type == "INTEGER" || type == "BOOLEAN" || type == "ENUM") << name << " " << type;
  }
  for (const auto& run : atlas.runs) EXPECT_EQ(run.size(), atlas.properties.size());
  // Run 2 (seed 2) failed: not solved, status Timeout, no length; run 1 solved in 0.5 s, 5.5 rad.
  EXPECT_EQ(Value(atlas, 1, "solved"), "0");
  EXPECT_EQ(Value(atlas, 1, "status"), "4");
  EXPECT_EQ(Value(atlas, 1, "simplified solution length"), "");
  EXPECT_EQ(Value(atlas, 0, "solved"), "1");
  EXPECT_EQ(Value(atlas, 0, "correct solution"), "1");
  EXPECT_DOUBLE_EQ(std::stod(Value(atlas, 0, "time")), 0.5);
  EXPECT_DOUBLE_EQ(std::stod(Value(atlas, 0, "simplified solution length")), 5.5);
  EXPECT_EQ(Value(atlas, 3, "seed"), "4");
  EXPECT_EQ(Value(atlas, 3, "checked states"), "400");
}

TEST(PlanBenchmarkReport, TheTableHoldsTheRunsMediansPercentilesAndTheChartComparison) {
  const std::vector<PlanCell> cells = Cells();
  // atlas' planning times sorted: 0.1 0.2 0.3 0.5 10: median 0.3; p90 at rank 3.6: 0.5 + 0.6 * 9.5 = 6.2.
  const PlanCellSummary a = Summarize(cells[1]);
  EXPECT_EQ(a.solved, 4);
  EXPECT_DOUBLE_EQ(a.median_s, 0.3);
  EXPECT_NEAR(a.p90_s, 6.2, 1e-12);
  EXPECT_NEAR(a.mean_s, 11.1 / 5, 1e-12);
  EXPECT_DOUBLE_EQ(a.length_median_rad, 6.0);  // 5.0 5.5 6.5 7.5
  EXPECT_DOUBLE_EQ(a.checked_median, 300.0);
  const std::vector<std::string> compare = CompareChart(cells);
  ASSERT_EQ(compare.size(), 1u);
  // srs_chart's median 0.02 s against atlas' 0.3 s: 15x; its length 6.0 against 6.0: 1.00x.
  EXPECT_NE(compare[0].find("solved 3/3 (best other atlas 4/5)"), std::string::npos) << compare[0];
  EXPECT_NE(compare[0].find("0.0200 s vs 0.3000 s (atlas): 15.0x"), std::string::npos) << compare[0];
  EXPECT_NE(compare[0].find("length 6.000 vs 6.000 rad (atlas): 1.00x"), std::string::npos) << compare[0];
  // The CSV: a header and one row per cell; the runs CSV one row per run.
  std::istringstream csv(PlanTableCsv(cells));
  std::string header, row;
  std::getline(csv, header);
  int rows = 0;
  while (std::getline(csv, row)) ++rows;
  EXPECT_EQ(rows, 2);
  std::istringstream runs(PlanRunsCsv(cells));
  rows = -1;
  while (std::getline(runs, row)) ++rows;
  EXPECT_EQ(rows, 8);
  const auto j = nlohmann::json::parse(PlanBenchmarkJson(cells, Info()));
  EXPECT_EQ(j["cells"][1]["solved"].get<int>(), 4);
  EXPECT_EQ(j["cells"][1]["run_records"].size(), 5u);
  EXPECT_TRUE(j["cells"][1]["run_records"][1]["joint_length_rad"].is_null());
}

TEST(PlanBenchmarkReport, BenchPlanWritesTheFolderAndTheOmplLog) {
  ScopedTempDir dir;
  const std::string scenario = std::string(SRSPLAN_SOURCE_DIR) + "/scenarios/plan_insert_beside_plate.yaml";
  const auto run = RunSrsplan(dir.path(), "bench plan '" + scenario + "' --runs 2 --planners RRTConnect --projections "
                                          "srs_chart,atlas --out '" + (dir / "out").string() + "' --ompl-log '" +
                                          (dir / "plan.log").string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err.find("cell "), std::string::npos);  // no progress when stderr is not a terminal
  EXPECT_NE(run.out.find("srs_chart RRTConnect: solved 2/2"), std::string::npos) << run.out;
  for (const char* f : {"table.txt", "table.csv", "plan_runs.csv", "bench_plan.json", "ompl_benchmark.log", "plots.gp"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
  }
  // The box plots, drawn by gnuplot when it is installed (plots.log is removed when gnuplot is silent).
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out/plan_times.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "out/path_lengths.svg"));
    EXPECT_FALSE(std::filesystem::exists(dir / "out/plots.log")) << ReadText(dir / "out/plots.log");
  }
  const Log log = ParseLog(ReadText(dir / "plan.log"));
  ASSERT_EQ(log.planners.size(), 2u);
  EXPECT_EQ(log.planners[0].runs.size(), 2u);
  EXPECT_EQ(log.experiment, "plan_insert_beside_plate");
  // The folder's log is the same experiment.
  EXPECT_EQ(ParseLog(ReadText(dir / "out/ompl_benchmark.log")).planners.size(), 2u);
  // A folder that exists is refused without --force, before any run.
  const auto again = RunSrsplan(dir.path(), "bench plan '" + scenario + "' --runs 1 --out '" + (dir / "out").string() + "'");
  EXPECT_NE(again.exit_code, 0);
  EXPECT_EQ(again.out.find("bench plan"), std::string::npos) << again.out;
}

}  // namespace
}  // namespace srsplan::bench
