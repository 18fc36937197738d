// A plan goes the one way every run goes (the real CLI): the results folder is refused before planning,
// the clearance step checks its path (clearance_<projection>.csv, against the scene by an independent
// distance here), metrics.json has the shared schema, simulate is refused, a plan that finds nothing
// exits 4 with its results; `bench plan` plans the very request `run` plans (the same path for the same
// seed, margin and simplification; max_iterations honoured) and checks its flags as the file's keys.
#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "planner/scenario/results_marker.h"
#include "tests/test_support.h"

namespace srsplan {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::RunSrsplan;
using testing::ScopedTempDir;

std::string PlanScenario(const std::string& name) { return std::string(SRSPLAN_SOURCE_DIR) + "/scenarios/" + name + ".yaml"; }

// Rows of a CSV with a header, as numbers where they parse (the rest as NaN).
std::vector<std::vector<double>> Rows(const fs::path& file, std::vector<std::string>* header = nullptr) {
  std::istringstream in(ReadText(file));
  std::string line;
  std::getline(in, line);
  if (header) {
    std::stringstream hs(line);
    for (std::string h; std::getline(hs, h, ',');) header->push_back(h);
  }
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      row.push_back(end != cell.c_str() && *end == '\0' ? v : std::nan(""));
    }
    rows.push_back(row);
  }
  return rows;
}

TEST(PlanRun, WritesTheSharedResultsWithTheClearanceStepsCheckOfItsPath) {
  ScopedTempDir tmp("plan_run");
  const fs::path out = tmp / "out";
  const auto r = RunSrsplan(tmp.path(), "run '" + PlanScenario("plan_wipe_plane") + "' --out '" + out.string() +
                                            "' --set task.projections=[srs] --set outputs.plots=false --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = nlohmann::json::parse(ReadText(out / "metrics.json"));
  EXPECT_EQ(m.at("schema_version").get<int>(), 1);
  EXPECT_EQ(m.at("task"), "plan");
  const auto& srs = m.at("solvers").at("srs");
  ASSERT_TRUE(srs.at("solved").get<bool>()) << srs.dump(2);
  for (const char* key : {"status", "planning_time_s", "states", "path_length_joint_rad", "max_violation", "projection",
                          "min_clearance_m", "collision_points", "motion_checks", "first_collision"}) {
    EXPECT_TRUE(srs.contains(key)) << key;
  }
  EXPECT_TRUE(fs::exists(out / "report.html"));
  // clearance_srs.csv: one row per interpolated state. Oracle: the flange point lies in the arm's
  // collision geometry, so no row's clearance exceeds the flange's distance to the box (0.2 x 0.15 x 0.3 m
  // at (0.6, 0, 0.15)). The tool point (columns 9-11) is on the plane z = 0.2 pointing down with the tool
  // 0.05 m below the flange, so the flange is at z = 0.25, inside the box's height, and its distance to the
  // box is the horizontal distance to the box's footprint.
  const auto traj = Rows(out / "trajectory_srs.csv");
  std::vector<std::string> header;
  const auto clear = Rows(out / "clearance_srs.csv", &header);
  ASSERT_EQ(clear.size(), traj.size());
  ASSERT_EQ(static_cast<std::size_t>(srs.at("states").get<int>()), traj.size());
  ASSERT_GE(header.size(), 6u);
  EXPECT_EQ(header[1], "min_clearance_m");
  double min_clearance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < clear.size(); ++i) {
    const double x = traj[i][8], y = traj[i][9];
    ASSERT_NEAR(traj[i][10], 0.2, 1e-5) << "state " << i;
    const double flange_to_box = std::hypot(std::max(0.0, std::abs(x - 0.6) - 0.1), std::max(0.0, std::abs(y) - 0.075));
    EXPECT_LE(clear[i][1], flange_to_box + 1e-6) << "state " << i;
    EXPECT_GT(clear[i][1], 0.0) << "state " << i;
    EXPECT_EQ(clear[i][5], 0.0) << "state " << i;  // no collision at the state or on the way to it
    min_clearance = std::min(min_clearance, clear[i][1]);
  }
  EXPECT_DOUBLE_EQ(srs.at("min_clearance_m").get<double>(), min_clearance);
  EXPECT_EQ(srs.at("collision_points").get<int>(), 0);
}

TEST(PlanRun, AnExistingResultsFolderIsRefusedBeforePlanning) {
  ScopedTempDir tmp("plan_run");
  const fs::path out = tmp / "out";
  testing::WriteText(out / "keep.txt", "mine");
  // The goal moved into the box: planning would refuse it (task.goal_joints: in collision); the folder is
  // refused first.
  const std::string text = testing::ReplaceOnce(
      testing::ReplaceOnce(ReadText(PlanScenario("plan_wipe_plane")), "position_m: [0.6, 0.0, 0.15]", "position_m: [0.6, 0.35, 0.15]"),
      "../meshes", std::string(SRSPLAN_SOURCE_DIR) + "/meshes");
  const fs::path file = tmp / "goal_in_box.yaml";
  testing::WriteText(file, text);
  auto r = RunSrsplan(tmp.path(), "run '" + file.string() + "' --out '" + out.string() + "' --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("already exists (pass --force to replace it)"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("in collision"), std::string::npos) << r.err;
  EXPECT_EQ(ReadText(out / "keep.txt"), "mine");
  // --force replaces only a folder srsplan wrote (its marker), and refuses this one before planning too.
  r = RunSrsplan(tmp.path(), "run '" + file.string() + "' --out '" + out.string() + "' --force --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not a srsplan results folder"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("in collision"), std::string::npos) << r.err;
  // A marked folder: the plan runs and its refusal names the field; the old folder stays.
  testing::WriteText(out / scenario::kResultsMarkerFile, scenario::ResultsMarkerText(""));
  r = RunSrsplan(tmp.path(), "run '" + file.string() + "' --out '" + out.string() + "' --force --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(file.string() + ": task.goal_joints: in collision"), std::string::npos) << r.err;
  EXPECT_EQ(ReadText(out / "keep.txt"), "mine");
}

TEST(PlanRun, SimulateOnAPlanIsAnError) {
  ScopedTempDir tmp("plan_run");
  const fs::path out = tmp / "out";
  auto r = RunSrsplan(tmp.path(), "run '" + PlanScenario("plan_insert_line") + "' --out '" + out.string() + "' --simulate --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("plan_insert_line.yaml: task.kind: the physics world plays screw tasks only"), std::string::npos)
      << r.err;
  r = RunSrsplan(tmp.path(), "run '" + PlanScenario("plan_insert_line") + "' --out '" + out.string() +
                                 "' --set simulate.enabled=true --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("plan_insert_line.yaml: simulate.enabled: the physics world plays screw tasks only"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(PlanRun, APlanThatFindsNothingExitsFourWithItsResultsAndMaxIterationsIsHonouredByTheBenchmarkToo) {
  ScopedTempDir tmp("plan_run");
  const fs::path out = tmp / "out";
  const std::string once = " --set task.max_iterations=1 --set task.projections=[srs]";
  auto r = RunSrsplan(tmp.path(), "run '" + PlanScenario("plan_carry_upright") + "' --out '" + out.string() + "'" + once + " --quiet");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_EQ(r.err.find(".tmp-"), std::string::npos) << "a warning names the staging folder: " << r.err;
  const auto m = nlohmann::json::parse(ReadText(out / "metrics.json"));
  EXPECT_EQ(m.at("solvers").at("srs").at("status"), "not_solved");
  EXPECT_EQ(m.at("max_iterations").get<int>(), 1);
  const fs::path json = tmp / "bench.json";
  r = RunSrsplan(tmp.path(), "bench plan '" + PlanScenario("plan_carry_upright") + "' --runs 3 --quiet --json '" +
                                 json.string() + "'" + once);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto b = nlohmann::json::parse(ReadText(json));
  ASSERT_EQ(b.at("cells").size(), 1u);
  EXPECT_EQ(b.at("cells")[0].at("success_rate").get<double>(), 0.0) << "one iteration solves nothing, as in run";
}

// The joint path length of `srsplan run` and of `bench plan --runs 1` (srs, RRTConnect, the file's seed)
// with the overrides `keys`.
std::pair<double, double> RunAndBenchLengths(const fs::path& dir, const std::string& keys) {
  static int call = 0;
  const fs::path out = dir / ("run_" + std::to_string(call)), json = dir / ("bench_" + std::to_string(call++) + ".json");
  const std::string file = PlanScenario("plan_carry_upright");
  const std::string all = keys + " --set task.projections=[srs] --quiet";
  auto r = RunSrsplan(dir, "run '" + file + "' --out '" + out.string() + "' --set outputs.plots=false" + all);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = RunSrsplan(dir, "bench plan '" + file + "' --runs 1 --json '" + json.string() + "'" + all);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (::testing::Test::HasFailure()) return {0.0, 0.0};
  const auto run = nlohmann::json::parse(ReadText(out / "metrics.json")).at("solvers").at("srs");
  const auto cell = nlohmann::json::parse(ReadText(json)).at("cells").at(0);
  EXPECT_EQ(cell.at("projection"), "srs");
  EXPECT_EQ(cell.at("planner"), "RRTConnect");
  EXPECT_TRUE(run.at("solved").get<bool>());
  EXPECT_EQ(cell.at("success_rate").get<double>(), 1.0);
  return {run.at("path_length_joint_rad").get<double>(), cell.at("median_path_length_rad").get<double>()};
}

TEST(PlanRun, BenchPlanPlansTheRunsRequestTheSamePathForTheSameSeedMarginAndSimplification) {
  ScopedTempDir tmp("plan_run");
  // The same seed with a clearance margin of 0.1 m (the path at margin 0 comes within 0.063 m of the wall),
  // simplified and not: bench plan's path is run's.
  const auto margin = RunAndBenchLengths(tmp.path(), " --set task.clearance_margin_m=0.1");
  EXPECT_EQ(margin.first, margin.second);
  const auto raw = RunAndBenchLengths(tmp.path(), " --set task.clearance_margin_m=0.1 --set task.simplify=false");
  EXPECT_EQ(raw.first, raw.second);
  // Each key changes the path (so equal lengths are no accident): without the margin, and unsimplified.
  const auto free = RunAndBenchLengths(tmp.path(), "");
  EXPECT_EQ(free.first, free.second);
  EXPECT_NE(free.first, margin.first) << "the margin changes the simplified path";
  EXPECT_NE(raw.first, margin.first) << "simplification changes the path";
}

TEST(PlanRun, BenchPlanChecksItsFlagsAsTheFileChecksItsKeys) {
  ScopedTempDir tmp("plan_run");
  const std::string file = PlanScenario("plan_insert_line");
  // --time-limit stands for task.time_limit_s: the same message after the name.
  for (const char* value : {"0", "-1", "nan"}) {
    SCOPED_TRACE(value);
    const auto flag = RunSrsplan(tmp.path(), "bench plan '" + file + "' --quiet --time-limit " + value);
    const auto key = RunSrsplan(tmp.path(), "run '" + file + "' --out '" + (tmp / "x").string() +
                                                "' --quiet --set task.time_limit_s=" + value);
    EXPECT_EQ(flag.exit_code, 1) << flag.err;
    EXPECT_EQ(key.exit_code, 1) << key.err;
    const std::string flag_says = flag.err.substr(flag.err.find("--time-limit: ") + 14);
    const std::string key_says = key.err.substr(key.err.find("task.time_limit_s: ") + 19);
    EXPECT_EQ(flag_says, key_says);
    EXPECT_NE(flag_says.find(std::string("got ") + value), std::string::npos) << flag_says;
  }
  for (const char* flag : {"--runs 0", "--rrtconnect-runs 0", "--rrtconnect-runs -1", "--runs 1e400"}) {
    SCOPED_TRACE(flag);
    const auto r = RunSrsplan(tmp.path(), "bench plan '" + file + "' --quiet " + flag);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("expected a positive integer, got "), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace srsplan
