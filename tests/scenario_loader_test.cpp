// Unit tests of app/scenario_loader: the documented defaults, the joint conventions, sweeps, --set and
// --solvers, and one asserted message for each kind of mistake in a file.
#include "planner/scenario/scenario_loader.h"

#include <string>

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace srsplan::scenario {
namespace {

using srsplan::testing::ScopedTempDir;
using srsplan::testing::WriteText;

std::string Robot() { return "robot: {urdf: " + srsplan::testing::IiwaUrdfPath() + "}\n"; }

// The run's path, as the pipeline's first step makes it from the loaded spec.
planner::CartesianPath Path(const Scenario& s) {
  planner::RunResults results;
  planner::MakePathStep()->Run(s.spec, &results, {});
  return results.path;
}

const char* kCircleBody =
    "initial_joints: {values: [0.526, -0.609, 0, -1.431, 0, -1.102, 0.526], convention: paper}\n"
    "solvers: {kdl: {}, tracik: {}, srs: {}}\n"
    "task: {kind: circle, radius_m: 0.14}\n";

class LoaderTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& text) {
    const auto path = dir_ / name;
    WriteText(path, text);
    return path.string();
  }
  ScenarioPlan Load(const std::string& text, const LoadOptions& options = {}) {
    return LoadScenarioPlan(Write("circle.yaml", text), options);
  }
  // The message of the ScenarioError loading `text` throws (fails the test when none is thrown).
  std::string Error(const std::string& text, const LoadOptions& options = {}) {
    try {
      Load(text, options);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return "";
  }
  ScopedTempDir dir_{"scenario_loader"};
};

TEST_F(LoaderTest, DefaultsAreTheDocumentedOnes) {
  const ScenarioPlan plan = Load(Robot() + kCircleBody);
  ASSERT_EQ(plan.runs.size(), 1u);
  EXPECT_FALSE(plan.sweep);
  const Scenario& s = plan.runs[0];
  EXPECT_EQ(s.name, "circle");  // the file name
  EXPECT_EQ(s.spec.ik.position_tolerance_m, 1e-6);
  EXPECT_EQ(s.spec.ik.rotation_tolerance_rad, 1e-6);
  EXPECT_TRUE(s.plots);
  const auto& c = std::get<planner::CircleTask>(s.spec.task);
  EXPECT_EQ(c.plane, planner::Plane::kXY);
  EXPECT_EQ(c.direction, planner::Turn::kCounterClockwise);
  EXPECT_FALSE(c.center_direction);
  EXPECT_EQ(c.points_per_cycle, 100);
  EXPECT_EQ(c.cycles, 1);
  EXPECT_EQ(Path(s).size(), 101);
  ASSERT_EQ(s.spec.solvers.size(), 3u);
  EXPECT_EQ(s.spec.solvers[0].label, "kdl");
  EXPECT_EQ(s.spec.solvers[0].config.name, "kdl");
  EXPECT_EQ(s.spec.solvers[0].config.kdl.max_iterations, 100);
  EXPECT_FALSE(s.spec.solvers[0].config.kdl.eps);
  EXPECT_EQ(s.spec.solvers[1].config.name, "tracik");
  EXPECT_DOUBLE_EQ(s.spec.solvers[1].config.tracik.timeout_s, 0.005);
  EXPECT_EQ(s.spec.solvers[1].config.tracik.seed, 2059518174u);
  EXPECT_EQ(s.spec.solvers[1].config.tracik.workers, 2);
  const SrsSolverOptions& srs = s.spec.solvers[2].config.srs;
  EXPECT_EQ(s.spec.solvers[2].config.name, "srs");
  EXPECT_FALSE(srs.q0);
  EXPECT_EQ(srs.eps1, 1e-3);
  EXPECT_EQ(srs.epsilon_tol_m, 1e-6);
  EXPECT_EQ(srs.fixed_point_tol_m, 0.0);
  EXPECT_FALSE(srs.exact_fixed_point);
  EXPECT_FALSE(srs.max_iterations);  // derived from the arm and eps_tol
  EXPECT_TRUE(srs.fallback_q0.empty());
  for (bool omit : srs.omit_from_distance) EXPECT_FALSE(omit);

  const auto screw = Load(Robot() +
                          "initial_joints: [0.527, -0.609, 0, 1.430, 0, -1.102, -3.0]\n"
                          "solvers: {kdl: {}}\ntask: {kind: screw, theta7_range_rad: [-3.0, 1.714]}\n");
  const auto& t = std::get<planner::ScrewTask>(screw.runs[0].spec.task);
  EXPECT_EQ(t.pitch_m, 0.001);
  EXPECT_EQ(t.lift_m, 0.002);
  EXPECT_EQ(t.strokes, 2);
  EXPECT_EQ(t.screw_points, 250);
  EXPECT_EQ(t.reset_points, 164);
  EXPECT_EQ(Path(screw.runs[0]).size(), 664);
}

TEST_F(LoaderTest, PaperConventionFlipsTheiiwasTheta4) {
  const Scenario s = std::move(Load(Robot() + kCircleBody).runs[0]);
  Eigen::VectorXd expected(7);
  expected << 0.526, -0.609, 0, 1.431, 0, -1.102, 0.526;
  EXPECT_EQ(s.spec.initial_joints, expected);
  const Scenario u = std::move(Load(Robot() +
                                    "initial_joints: {values: [0.526, -0.609, 0, 1.431, 0, -1.102, 0.526]}\n"
                                    "solvers: {kdl: {}}\ntask: {kind: circle, radius_m: 0.14}\n")
                                   .runs[0]);
  EXPECT_EQ(u.spec.initial_joints, expected);
}

TEST_F(LoaderTest, OptionsReachTheSolvers) {
  const ScenarioPlan plan = Load(Robot() +
                                 "name: opts\n"
                                 "tolerances: {position_m: 1e-5, rotation_rad: 1e-7}\n"
                                 "initial_joints: [0.526, -0.609, 0, 1.431, 0, -1.102, 0.526]\n"
                                 "solvers:\n"
                                 "  kdl: {max_iterations: 50, eps: 1e-7}\n"
                                 "  tracik: {timeout_ms: 15, solve_type: distance, seed: 3, workers: 1}\n"
                                 "  tracik_manip1: {timeout_ms: 10}\n"
                                 "  srs: {q0: [0, 0.1, 0, 0.2, 0, 0, 0], eps1: 1e-4, fixed_point_tol_m: 1e-12,\n"
                                 "        max_iterations: 500, omit_from_distance: [7], fallback: true}\n"
                                 "  srs_tight: {solver: srs, exact_fixed_point: true}\n"
                                 "task: {kind: circle, radius_m: 0.1, cycles: 3, points_per_cycle: 20}\n"
                                 "outputs: {plots: false}\n");
  const Scenario& s = plan.runs[0];
  EXPECT_EQ(s.name, "opts");
  EXPECT_EQ(s.spec.ik.position_tolerance_m, 1e-5);
  EXPECT_EQ(s.spec.ik.rotation_tolerance_rad, 1e-7);
  EXPECT_FALSE(s.plots);
  EXPECT_EQ(Path(s).size(), 61);
  ASSERT_EQ(s.spec.solvers.size(), 5u);
  EXPECT_EQ(s.spec.solvers[0].config.kdl.max_iterations, 50);
  EXPECT_EQ(*s.spec.solvers[0].config.kdl.eps, 1e-7);
  EXPECT_EQ(s.spec.solvers[1].label, "tracik");
  EXPECT_EQ(s.spec.solvers[1].config.name, "tracik_distance");
  EXPECT_DOUBLE_EQ(s.spec.solvers[1].config.tracik.timeout_s, 0.015);
  EXPECT_EQ(s.spec.solvers[1].config.tracik.seed, 3u);
  EXPECT_EQ(s.spec.solvers[1].config.tracik.workers, 1);
  EXPECT_EQ(s.spec.solvers[2].config.name, "tracik_manip1");
  const SolverConfig& srs = s.spec.solvers[3].config;
  EXPECT_EQ(srs.name, "srs_fallback");
  ASSERT_TRUE(srs.srs.q0);
  EXPECT_EQ((*srs.srs.q0)[3], 0.2);
  EXPECT_EQ(srs.srs.eps1, 1e-4);
  EXPECT_EQ(srs.srs.epsilon_tol_m, 1e-5);  // follows tolerances.position_m
  EXPECT_EQ(srs.srs.fixed_point_tol_m, 1e-12);
  EXPECT_EQ(srs.srs.max_iterations, 500);
  EXPECT_TRUE(srs.srs.omit_from_distance[6]);
  EXPECT_FALSE(srs.srs.omit_from_distance[0]);
  EXPECT_EQ(s.spec.solvers[4].label, "srs_tight");
  EXPECT_EQ(s.spec.solvers[4].config.name, "srs_exact");
  EXPECT_TRUE(s.spec.solvers[4].config.srs.exact_fixed_point);
}

TEST_F(LoaderTest, UrdfIsRelativeToTheScenarioFile) {
  const std::string urdf = (dir_ / "robots" / "arm.urdf").string();
  WriteText(urdf, srsplan::testing::ReadText(srsplan::testing::IiwaUrdfPath()));
  const ScenarioPlan plan = Load(std::string("robot: {urdf: robots/arm.urdf, package_path: [") +
                                 srsplan::testing::MeshesDir() + "]}\n" + kCircleBody);
  EXPECT_EQ(plan.runs[0].robot.urdf, urdf);
  EXPECT_EQ(plan.runs[0].model->num_joints(), 7);
}

TEST_F(LoaderTest, SetOverridesFieldsBeforeValidation) {
  LoadOptions options;
  options.set = {"task.cycles=3", "task.points_per_cycle=10", "solvers.kdl={max_iterations: 7}",
                 "initial_joints.values.6=0.5"};
  const Scenario s = std::move(Load(Robot() + kCircleBody, options).runs[0]);
  EXPECT_EQ(Path(s).size(), 31);
  EXPECT_EQ(s.spec.solvers[0].config.kdl.max_iterations, 7);
  EXPECT_EQ(s.spec.initial_joints[6], 0.5);
  options.set = {"task.radius_m=-0.1"};
  EXPECT_NE(Error(Robot() + kCircleBody, options).find("circle.yaml: task.radius_m: expected a positive number, got -0.1"),
            std::string::npos);
  options.set = {"task.cycles"};
  EXPECT_NE(Error(Robot() + kCircleBody, options).find("--set task.cycles: expected FIELD=VALUE"), std::string::npos);
}

TEST_F(LoaderTest, SolverSelection) {
  LoadOptions options;
  options.solvers = {"srs", "srs_exact"};
  const Scenario s = std::move(Load(Robot() + kCircleBody, options).runs[0]);
  ASSERT_EQ(s.spec.solvers.size(), 2u);
  EXPECT_EQ(s.spec.solvers[0].label, "srs");
  EXPECT_EQ(s.spec.solvers[1].label, "srs_exact");  // not in the file: a known solver with its defaults
  EXPECT_EQ(s.spec.solvers[1].config.name, "srs_exact");
  options.solvers = {"fancy"};
  EXPECT_NE(Error(Robot() + kCircleBody, options).find("--solvers: 'fancy' is neither a solver of"), std::string::npos);
}

TEST_F(LoaderTest, SweepRunsEveryScenarioAtEveryTolerance) {
  Write("circle.yaml", Robot() + kCircleBody);
  Write("square.yaml", Robot() +
                           "initial_joints: {values: [0.777, -0.888, 0, -0.936, 0, -1.316, 0.777], convention: paper}\n"
                           "solvers: {kdl: {}}\ntask: {kind: square, side_m: 0.2}\n");
  const std::string sweep = Write("sweep.yaml",
                                  "name: table4\nsweep:\n  scenarios: [circle.yaml, square.yaml]\n"
                                  "  position_tolerance_m: [1e-3, 1e-6]\nsolvers: {srs: {}}\n");
  const ScenarioPlan plan = LoadScenarioPlan(sweep);
  EXPECT_TRUE(plan.sweep);
  EXPECT_EQ(plan.name, "table4");
  ASSERT_EQ(plan.runs.size(), 4u);
  EXPECT_EQ(plan.runs[0].run_name, "circle_tol_1e-03");
  EXPECT_EQ(plan.runs[1].run_name, "circle_tol_1e-06");
  EXPECT_EQ(plan.runs[2].run_name, "square_tol_1e-03");
  EXPECT_EQ(plan.runs[0].spec.ik.position_tolerance_m, 1e-3);
  for (const auto& run : plan.runs) {
    ASSERT_EQ(run.spec.solvers.size(), 1u);  // the sweep's solvers replace the files'
    EXPECT_EQ(run.spec.solvers[0].label, "srs");
    EXPECT_EQ(run.spec.solvers[0].config.srs.epsilon_tol_m, run.spec.ik.position_tolerance_m);
  }
  const std::string bad = Write("bad_sweep.yaml", "sweep: {scenarios: [circle.yaml], position_tolerance_m: [0]}\n");
  try {
    LoadScenarioPlan(bad);
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_sweep.yaml: sweep.position_tolerance_m[0]: expected a positive number, got 0"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(LoaderTest, WaypointsAndJointLine) {
  const Scenario w = std::move(Load(Robot() +
                                    "initial_joints: [0.526, -0.609, 0, 1.431, 0, -1.102, 0.526]\n"
                                    "solvers: {kdl: {}}\n"
                                    "task:\n  kind: waypoints\n  cycles: 2\n  poses:\n"
                                    "    - {position_m: [-0.5, -0.3, 0.4]}\n"
                                    "    - {position_m: [-0.5, -0.2, 0.4], rpy_rad: [3.14159, 0, 0]}\n"
                                    "    - {position_m: [-0.4, -0.2, 0.4], quaternion_wxyz: [0, 1, 0, 0]}\n")
                                   .runs[0]);
  EXPECT_EQ(Path(w).size(), 7);
  EXPECT_TRUE(Path(w).closed);
  const Scenario j = std::move(Load(Robot() +
                                    "initial_joints: [0, 0, 0, 0, 0, 0, 0]\nsolvers: {kdl: {}}\n"
                                    "task: {kind: joint_line, points: 5, to: {values: [0.144, -0.027, 2.805, "
                                    "-0.869, 1.610, 0.112, 1.649], convention: paper}}\n")
                                   .runs[0]);
  EXPECT_EQ(Path(j).size(), 5);
  EXPECT_EQ(std::get<planner::JointLineTask>(j.spec.task).q_to[3], 0.869);
}

// One case per kind of mistake: the file, the field and what was expected.
struct BadCase {
  const char* what;
  std::string text;
  const char* message;
};

TEST_F(LoaderTest, EveryMistakeNamesTheFileTheFieldAndWhatWasExpected) {
  const std::string init = "initial_joints: [0.526, -0.609, 0, 1.431, 0, -1.102, 0.526]\n";
  const std::string base = Robot() + init + "solvers: {kdl: {}}\n";
  const BadCase cases[] = {
      {"malformed YAML", Robot() + "task: {kind: circle\n", "circle.yaml:3:1: malformed YAML"},
      {"not a map", "- a\n- b\n", "circle.yaml: expected a map"},
      {"unknown top-level key", base + "taks: {kind: circle}\n", "circle.yaml: taks: unknown key (expected one of: name,"},
      {"unknown nested key", base + "task: {kind: circle, radius_m: 0.1, radiuss_m: 1}\n",
       "circle.yaml: task.radiuss_m: unknown key"},
      {"duplicate key", base + "task: {kind: circle, radius_m: 0.1, radius_m: 0.2}\n", "task.radius_m: duplicate key"},
      {"negative radius", base + "task: {kind: circle, radius_m: -0.1}\n",
       "circle.yaml: task.radius_m: expected a positive number, got -0.1"},
      {"wrong type", base + "task: {kind: circle, radius_m: big}\n", "task.radius_m: expected a positive number, got big"},
      {"quoted number", base + "task: {kind: circle, radius_m: \"0.1\"}\n",
       "task.radius_m: expected a positive number, got \"0.1\""},
      {"missing field", base + "task: {kind: circle}\n", "task.radius_m: missing (expected a positive number)"},
      {"unknown kind", base + "task: {kind: spiral}\n",
       "task.kind: expected one of circle, square, screw, joint_line, waypoints, plan, got spiral"},
      {"non-integer count", base + "task: {kind: circle, radius_m: 0.1, cycles: 2.5}\n",
       "task.cycles: expected a positive integer, got 2.5"},
      {"too few points", base + "task: {kind: circle, radius_m: 0.1, points_per_cycle: 2}\n",
       "task.points_per_cycle: expected an integer >= 3, got 2"},
      {"square count", base + "task: {kind: square, side_m: 0.2, points_per_cycle: 90}\n",
       "task.points_per_cycle: expected a multiple of 4, got 90"},
      {"bad plane", base + "task: {kind: circle, radius_m: 0.1, plane: xz}\n", "task.plane: expected one of xy, yz, zx, got xz"},
      {"centre off the plane", base + "task: {kind: circle, radius_m: 0.1, center_direction: [0, 0, 1]}\n",
       "task.center_direction: expected a non-zero vector in the xy plane"},
      {"vector size", base + "task: {kind: circle, radius_m: 0.1, center_direction: [0, 1]}\n",
       "task.center_direction: expected a list of 3 numbers, got a list of 2"},
      {"unknown solver", Robot() + init + "solvers: {fancy: {}}\ntask: {kind: circle, radius_m: 0.1}\n",
       "circle.yaml: solvers.fancy: unknown solver 'fancy' (expected one of: kdl,"},
      {"no solvers", Robot() + init + "task: {kind: circle, radius_m: 0.1}\n", "circle.yaml: solvers: missing"},
      // Found by the scenario fuzz target: yaml-cpp's InvalidNode escaped without file or field.
      {"no task", base, "circle.yaml: task: missing (expected a map with kind: "},
      {"option of another solver", Robot() + init + "solvers: {kdl: {timeout_ms: 5}}\ntask: {kind: circle, radius_m: 0.1}\n",
       "solvers.kdl.timeout_ms: unknown key (expected one of: solver, max_iterations, eps)"},
      {"solve type against the name", Robot() + init +
                                          "solvers: {tracik_distance: {solve_type: manip1}}\ntask: {kind: circle, radius_m: 0.1}\n",
       "solvers.tracik_distance.solve_type: expected distance (the solve type of tracik_distance), got manip1"},
      {"workers", Robot() + init + "solvers: {tracik: {workers: 3}}\ntask: {kind: circle, radius_m: 0.1}\n",
       "solvers.tracik.workers: expected 1 or 2, got 3"},
      {"bool", Robot() + init + "solvers: {srs: {fallback: yes}}\ntask: {kind: circle, radius_m: 0.1}\n",
       "solvers.srs.fallback: expected true or false, got yes"},
      {"name that is a parent folder", "name: '..'\n" + base + "task: {kind: circle, radius_m: 0.1}\n",
       "circle.yaml: name: expected letters, digits, '_', '-' or '.' (not first), got \"..\""},
      {"missing URDF", "robot: {urdf: nowhere/arm.urdf}\n" + init + "solvers: {kdl: {}}\ntask: {kind: circle, radius_m: 0.1}\n",
       "circle.yaml: robot.urdf: "},
      {"joint count", Robot() + "initial_joints: [0, 0, 0]\nsolvers: {kdl: {}}\ntask: {kind: circle, radius_m: 0.1}\n",
       "initial_joints: expected a list of 7 numbers, got a list of 3"},
      {"bad convention", Robot() + "initial_joints: {values: [0, 0, 0, 0, 0, 0, 0], convention: dh}\n"
                                   "solvers: {kdl: {}}\ntask: {kind: circle, radius_m: 0.1}\n",
       "initial_joints.convention: expected one of urdf, paper, got dh"},
      {"out-of-limit start", Robot() + "initial_joints: [0, 2.5, 0, 0, 0, 0, 0]\nsolvers: {kdl: {}}\n"
                                       "task: {kind: circle, radius_m: 0.1}\n",
       "circle.yaml: initial_joints[1]: expected a value inside the limits of joint 2 'iiwa_joint_2' [-2.0944, 2.0944] "
       "rad, got 2.5"},
      {"out-of-limit start, paper convention",
       Robot() + "initial_joints: {values: [0, 0, 0, -2.5, 0, 0, 0], convention: paper}\nsolvers: {kdl: {}}\n"
                 "task: {kind: circle, radius_m: 0.1}\n",
       "initial_joints.values[3]: expected a value inside the limits of joint 4 'iiwa_joint_4' [-2.0944, 2.0944] rad, "
       "got -2.5 (2.5 in the URDF convention)"},
      {"screw range start", base + "task: {kind: screw, theta7_range_rad: [-3.0, 1.714]}\n",
       "task.theta7_range_rad[0]: expected the initial joints' theta7 (0.526), got -3"},
      {"screw range limit", base + "task: {kind: screw, theta7_range_rad: [0.526, 3.2]}\n",
       "task.theta7_range_rad[1]: expected a value inside the limits of joint 7"},
      {"empty waypoints", base + "task: {kind: waypoints, poses: []}\n", "task.poses: expected a non-empty list"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string message = Error(c.text);
    EXPECT_NE(message.find(c.message), std::string::npos) << "got: " << message;
    EXPECT_NE(message.find("circle.yaml"), std::string::npos) << "got: " << message;
  }
}

TEST_F(LoaderTest, NewFieldsReachTheSpec) {
  const Scenario s = std::move(Load(Robot() +
                                    "initial_joints: [0.526, -0.609, 0, 1.431, 0, -1.102, 0.526]\n"
                                    "solvers:\n"
                                    "  tracik: {max_work: 1234, workers: 1}\n"
                                    "  srs: {coupled_sum_2pi_shifts: false}\n"
                                    "  both: {solver: srs_exact, fallback: true}\n"
                                    "task: {kind: circle, radius_m: 0.1}\n")
                                   .runs[0]);
  EXPECT_EQ(*s.spec.solvers[0].config.tracik.max_work, 1234);
  EXPECT_FALSE(s.spec.solvers[1].config.srs.coupled_sum_2pi_shifts);
  EXPECT_EQ(s.spec.solvers[2].config.name, "srs_exact_fallback");
  EXPECT_DOUBLE_EQ(s.spec.srs_tolerance_m, 1e-4);  // robot.srs_tolerance_mm's default, 0.1 mm
  const Scenario t = std::move(Load("robot: {urdf: " + srsplan::testing::IiwaUrdfPath() + ", srs_tolerance_mm: 0.5}\n" +
                                    kCircleBody)
                                   .runs[0]);
  EXPECT_DOUBLE_EQ(t.spec.srs_tolerance_m, 5e-4);
  EXPECT_DOUBLE_EQ(t.spec.solvers[2].config.srs.structure_tolerance_m, 5e-4);
  EXPECT_NE(Error(Robot() + "initial_joints: [0, 0, 0, 0, 0, 0, 0]\nsolvers: {tracik: {max_work: 0}}\n"
                            "task: {kind: circle, radius_m: 0.1}\n")
                .find("solvers.tracik.max_work: expected a positive integer, got 0"),
            std::string::npos);
}

TEST_F(LoaderTest, SrsWorkCapAndRefinementKeysReachTheSolver) {
  const Scenario s = std::move(Load(Robot() +
                                    "initial_joints: [0.526, -0.609, 0, 1.431, 0, -1.102, 0.526]\n"
                                    "solvers:\n"
                                    "  srs: {max_total_iterations: 1234, refine_on_model: true}\n"
                                    "  plain: {solver: srs_exact, refine_on_model: false}\n"
                                    "  tracik: {}\n"
                                    "task: {kind: circle, radius_m: 0.1}\n")
                                   .runs[0]);
  EXPECT_EQ(*s.spec.solvers[0].config.srs.max_total_iterations, 1234);
  EXPECT_EQ(*s.spec.solvers[0].config.srs.refine_on_model, true);
  EXPECT_EQ(*s.spec.solvers[1].config.srs.refine_on_model, false);
  EXPECT_FALSE(s.spec.solvers[1].config.srs.max_total_iterations.has_value());
  EXPECT_EQ(*s.spec.solvers[2].config.tracik.max_work, 50000);  // TRAC-IK's work is capped by default
  EXPECT_NE(Error(Robot() + "initial_joints: [0, 0, 0, 0, 0, 0, 0]\nsolvers: {srs: {max_total_iterations: 0}}\n"
                            "task: {kind: circle, radius_m: 0.1}\n")
                .find("solvers.srs.max_total_iterations: expected a positive integer, got 0"),
            std::string::npos);
  EXPECT_NE(Error(Robot() + "initial_joints: [0, 0, 0, 0, 0, 0, 0]\nsolvers: {srs: {refine_on_model: 3}}\n"
                            "task: {kind: circle, radius_m: 0.1}\n")
                .find("solvers.srs.refine_on_model"),
            std::string::npos);
}

TEST_F(LoaderTest, TheSrsIkOnANonSrsArmIsAnErrorSayingHowToAcceptIt) {
  // Joint 2 moved 0.436 mm sideways, as in a vendor description: KDL still runs, the SRS IK is refused
  // at its solver entry with the offset and the field that accepts it.
  const std::string urdf = (dir_ / "vendor.urdf").string();
  WriteText(urdf, srsplan::testing::ReplaceOnce(srsplan::testing::ReadText(srsplan::testing::IiwaUrdfPath()),
                                                R"(<origin xyz="0 0 0.2025" rpy="0 0 0"/>)",
                                                R"(<origin xyz="0.000436 0 0.2025" rpy="0 0 0"/>)"));
  const std::string robot = "robot: {urdf: vendor.urdf, package_path: [" + srsplan::testing::MeshesDir() + "]}\n";
  const std::string body = "initial_joints: [0.526, -0.609, 0, 1.431, 0, -1.102, 0.526]\ntask: {kind: circle, radius_m: 0.1}\n";
  EXPECT_EQ(Load(robot + "solvers: {kdl: {}}\n" + body).runs[0].spec.solvers.size(), 1u);
  const std::string message = Error(robot + "solvers: {kdl: {}, srs: {}}\n" + body);
  EXPECT_NE(message.find("circle.yaml: solvers.srs: the SRS IK needs an SRS arm: "), std::string::npos) << message;
  EXPECT_NE(message.find("0.436 mm (tolerance 0.100 mm)"), std::string::npos) << message;
  EXPECT_NE(message.find("robot.srs_tolerance_mm"), std::string::npos) << message;
  const std::string accepted = "robot: {urdf: vendor.urdf, srs_tolerance_mm: 0.5, package_path: [" +
                               srsplan::testing::MeshesDir() + "]}\n";
  EXPECT_EQ(Load(accepted + "solvers: {kdl: {}, srs: {}}\n" + body).runs[0].spec.solvers.size(), 2u);
}

TEST_F(LoaderTest, AnUnreachablePathIsThePipelinesErrorNamingTheTask) {
  const Scenario s = std::move(Load(Robot() + "initial_joints: [0.526, -0.609, 0, 1.431, 0, -1.102, 0.526]\n"
                                              "solvers: {kdl: {}}\n"
                                              "task: {kind: circle, radius_m: 0.5, center_direction: [-1, 0, 0]}\n")
                                   .runs[0]);
  try {
    Path(s);
    ADD_FAILURE() << "expected RunSpecError";
  } catch (const planner::RunSpecError& e) {
    EXPECT_EQ(e.field(), "task");
    EXPECT_NE(std::string(e.what()).find("m is out of the arm's reach: its wrist point would be "), std::string::npos)
        << e.what();
  }
}

TEST(ScenarioReference, TheDocsTableIsTheFieldTable) {
  // docs/scenario-files.md's key tables are generated from the loader's field table (srsplan reference
  // prints them, tools/update_scenario_reference.sh splices them in); this keeps the two from drifting apart.
  const std::string page = srsplan::testing::ReadText(SRSPLAN_SOURCE_DIR "/docs/scenario-files.md");
  const std::string begin = "<!-- scenario-reference:begin (srsplan reference) -->\n";
  const std::string end = "<!-- scenario-reference:end -->";
  const auto a = page.find(begin), b = page.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(page.substr(a + begin.size(), b - a - begin.size()), ScenarioReferenceMarkdown())
      << "regenerate it: tools/update_scenario_reference.sh";
}

TEST_F(LoaderTest, UnreadableFile) {
  try {
    LoadScenarioPlan((dir_ / "missing.yaml").string());
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.yaml: cannot read the scenario file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace srsplan::scenario
