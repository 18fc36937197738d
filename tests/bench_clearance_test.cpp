// CLI tests of `srsplan bench clearance`: the JSON it writes, the same numbers for the same seed, and
// its verdicts consistent with the scenario itself (the scenario's own obstacles stay in every random
// scene, so a solver whose run hits them is never collision-free here, and SRS, whose arm stays clear of
// the pillar by the test's own capsule distances, is collision-free in every scene).
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "planner/scenario/scenario_loader.h"
#include "scene/robot_geometry.h"
#include "tests/clearance_oracle.h"
#include "tests/test_support.h"

namespace srsplan {
namespace {

namespace fs = std::filesystem;
using srsplan::testing::ReadText;
using srsplan::testing::RunSrsplan;
using srsplan::testing::ScopedTempDir;

const std::string kShort =
    " --set task.screw_points=40 --set task.reset_points=20 --solvers kdl,srs --random-obstacles 4 --seed 3 --quiet";

TEST(BenchClearance, WritesTheFiguresAndRepeatsThemForTheSameSeed) {
  ScopedTempDir tmp("bench_clearance");
  const std::string scenario = SRSPLAN_SOURCE_DIR "/scenarios/screw_near_pillar.yaml";
  const fs::path a = tmp / "a.json", b = tmp / "b.json";
  auto r = RunSrsplan(tmp.path(), "bench clearance '" + scenario + "'" + kShort + " --json '" + a.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("collision_free_share"));
  r = RunSrsplan(tmp.path(), "bench clearance '" + scenario + "'" + kShort + " --json '" + b.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto ja = nlohmann::json::parse(ReadText(a)), jb = nlohmann::json::parse(ReadText(b));
  EXPECT_EQ(ja.at("scenario"), "screw_near_pillar");
  EXPECT_EQ(ja.at("scenes").get<int>(), 4);
  EXPECT_EQ(ja.at("seed").get<int>(), 3);
  ASSERT_EQ(ja.at("solvers").size(), 2u);
  EXPECT_EQ(ja.at("solvers"), jb.at("solvers")) << "same seed, same scenes, same figures";
  for (const auto& s : ja["solvers"]) {
    for (const char* key : {"name", "collision_free_share", "mean_min_clearance_m", "mean_min_elbow_clearance_m"}) {
      EXPECT_TRUE(s.contains(key)) << key;
    }
    EXPECT_GE(s.at("collision_free_share").get<double>(), 0.0);
    EXPECT_LE(s.at("collision_free_share").get<double>(), 1.0);
  }
  // KDL's elbow hits the scenario's own pillar (srsplan run says so): never collision-free here.
  EXPECT_EQ(ja["solvers"][0].at("name"), "kdl");
  EXPECT_EQ(ja["solvers"][0].at("collision_free_share").get<double>(), 0.0);
  EXPECT_LT(ja["solvers"][0].at("mean_min_clearance_m").get<double>(), 0.0);
  // SRS's path keeps clear of the pillar, and the random obstacles keep clear of its still arm: it is
  // collision-free in every scene, with a positive mean minimum clearance that cannot exceed its
  // clearance to the pillar alone. That clearance is the test's own: the joints of `srsplan run`'s
  // trajectory_srs.csv (the same fixed-q0 path) against the scenario's pillar by the capsule oracle.
  const fs::path run_out = tmp / "run";
  r = RunSrsplan(tmp.path(), "run '" + scenario + "' --out '" + run_out.string() +
                                 "' --set task.screw_points=40 --set task.reset_points=20 --solvers srs"
                                 " --set outputs.plots=false --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  scenario::LoadOptions load;
  load.set = {"task.screw_points=40", "task.reset_points=20"};
  const scenario::ScenarioPlan plan = scenario::LoadScenarioPlan(scenario, load);
  const scenario::Scenario& s = plan.runs.front();
  ASSERT_TRUE(s.spec.scene.has_value());
  const RobotGeometry geometry = RobotGeometry::FromModel(*s.model);
  double pillar = std::numeric_limits<double>::infinity();
  const auto path = srsplan::testing::TrajectoryJoints(run_out / "trajectory_srs.csv", 7);
  ASSERT_EQ(path.size(), 2u * 40 + 20) << "two strokes of 40 points and one reset of 20 between them";
  for (const Eigen::VectorXd& q : path) {
    pillar = std::min(pillar, srsplan::testing::CapsuleClearance(*s.model, geometry, s.spec.scene->obstacles,
                                                                  s.spec.scene->world.ignored_pairs, q)
                                  .min_clearance_m);
  }
  std::printf("srs: clearance to the pillar by the oracle %.4f m\n", pillar);
  EXPECT_GT(pillar, 0.02) << "the still SRS elbow keeps about 50 mm from the pillar";
  const auto& srs = ja["solvers"][1];
  EXPECT_EQ(srs.at("name"), "srs");
  EXPECT_EQ(srs.at("collision_free_share").get<double>(), 1.0);
  EXPECT_GT(srs.at("mean_min_clearance_m").get<double>(), 0.0);
  EXPECT_LE(srs.at("mean_min_clearance_m").get<double>(), pillar + 1e-6);
  EXPECT_GT(srs.at("mean_min_elbow_clearance_m").get<double>(), 0.0);

  // The pillar scenario's figures are its pillar's (random obstacles keep clear of the start, where SRS's
  // elbow stays): another seed is seen on the plain screw task, whose nearest obstacle is a random one.
  const std::string plain = SRSPLAN_SOURCE_DIR "/scenarios/screw.yaml";
  const std::string unseeded = kShort.substr(0, kShort.find(" --seed"));
  std::vector<nlohmann::json> by_seed;
  for (const char* seed : {"3", "4"}) {
    const fs::path c = tmp / (std::string("plain_") + seed + ".json");
    r = RunSrsplan(tmp.path(), "bench clearance '" + plain + "'" + unseeded + " --seed " + seed + " --quiet --json '" +
                                   c.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    by_seed.push_back(nlohmann::json::parse(ReadText(c)).at("solvers"));
  }
  EXPECT_NE(by_seed[0], by_seed[1]) << "another seed, other scenes";
}

TEST(BenchClearance, TheFilesSelfCollisionSettingsHoldAsInRun) {
  // Links 1 and 2 touch at their joint: checked always (scene.self_collision.check), every configuration
  // collides with itself. run refuses the start; so must the benchmark, which plans the same scene.
  ScopedTempDir tmp("bench_clearance");
  const std::string scenario = SRSPLAN_SOURCE_DIR "/scenarios/screw.yaml";
  const std::string touching = " --set 'scene.self_collision.check=[[iiwa_link_1, iiwa_link_2]]'";
  const auto run = RunSrsplan(tmp.path(), "run '" + scenario + "' --out '" + (tmp / "out").string() + "'" + touching +
                                              " --set task.screw_points=40 --set task.reset_points=20 --solvers srs --quiet");
  const auto bench = RunSrsplan(tmp.path(), "bench clearance '" + scenario + "'" + kShort + touching);
  const std::string refusal = "screw.yaml: initial_joints: the start configuration collides with itself: links "
                              "'iiwa_link_1' and 'iiwa_link_2'";
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, ::testing::HasSubstr(refusal));
  EXPECT_EQ(bench.exit_code, 1);
  EXPECT_THAT(bench.err, ::testing::HasSubstr(refusal));
}

TEST(BenchClearance, BadArguments) {
  ScopedTempDir tmp("bench_clearance");
  const std::string scenario = SRSPLAN_SOURCE_DIR "/scenarios/screw_near_pillar.yaml";
  auto r = RunSrsplan(tmp.path(), "bench clearance '" + scenario + "' --random-obstacles 0 --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, ::testing::HasSubstr("--random-obstacles"));
  r = RunSrsplan(tmp.path(), "bench clearance '" + (tmp / "none.yaml").string() + "' --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, ::testing::HasSubstr("none.yaml: cannot read the scenario file"));
}

}  // namespace
}  // namespace srsplan
