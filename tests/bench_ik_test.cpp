// Unit tests of bench/ik_benchmark (RunIkBenchmark) and of the `srsplan bench ik` command run as a
// separate process.
#include "bench/ik_benchmark.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "ik/solver_registry.h"
#include "ik/kdl_solver.h"
#include "ik/kinematics.h"
#include "tests/test_support.h"

namespace srsplan {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using srsplan::testing::IiwaUrdfPath;
using srsplan::testing::ReadText;
using srsplan::testing::ScopedTempDir;

using srsplan::testing::Iiwa;

int SumOfStatuses(const SolverBenchmark& b) {
  int sum = 0;
  for (const auto& [status, count] : b.status_counts) sum += count;
  return sum;
}

// What the benchmark's counts must be, recounted here from every (target, result) pair it saw: the
// strict check by the tests' independent DH model and the limits, the own flag by the status.
struct Recount {
  std::map<std::string, int> strict, own, solves;
  std::map<std::string, double> iterations;
  void Observe(IkBenchmarkConfig* config, double tol) {
    config->observe = [this, tol](const IkSolver& solver, const IkWorkspace&, const Eigen::Isometry3d& X,
                                  const IkResult& r) {
      const auto gap = srsplan::testing::IiwaPoseGap(r.q, X);
      const bool inside = r.q.size() == 7 && r.q.allFinite() && Iiwa().WithinLimits(r.q);
      strict[solver.name()] += inside && gap.position_m <= tol && gap.rotation_rad <= tol;
      own[solver.name()] += r.status == IkStatus::kSolved;
      solves[solver.name()] += 1;
      iterations[solver.name()] += r.iterations;
    };
  }
};

void ExpectConsistent(const SolverBenchmark& b, int samples, const Recount& recount) {
  EXPECT_EQ(b.samples, samples);
  EXPECT_EQ(recount.solves.at(b.name), samples);
  EXPECT_EQ(b.strict_solved, recount.strict.at(b.name));
  EXPECT_EQ(b.own_solved, recount.own.at(b.name));
  EXPECT_NEAR(b.mean_iterations, recount.iterations.at(b.name) / samples, 1e-9);
  EXPECT_EQ(SumOfStatuses(b), samples);
  int own_from_statuses = 0;
  for (const auto& [status, count] : b.status_counts) {
    EXPECT_GT(count, 0) << to_string(status);
    if (status == IkStatus::kSolved) own_from_statuses = count;
  }
  EXPECT_EQ(own_from_statuses, b.own_solved);
  EXPECT_LE(b.median_us, b.p99_us);
  EXPECT_LE(b.p99_us, b.max_us);
  EXPECT_LE(b.mean_us, b.max_us);
}

// A solver that says "solved" for everything and returns its initial joints: the benchmark must not
// trust it.
class LyingSolver final : public IkSolver {
 public:
  explicit LyingSolver(const RobotModel& model) : model_(model) {}
  std::string name() const override { return "liar"; }
  const RobotModel& model() const override { return model_; }
  std::unique_ptr<IkWorkspace> MakeWorkspace() const override { return std::make_unique<IkWorkspace>(); }
  using IkSolver::Solve;
  void Solve(const Eigen::Isometry3d& X_BT, const Eigen::Ref<const Eigen::VectorXd>& theta_init, const IkOptions&,
             IkWorkspace&, IkResult* result) const override {
    result->status = IkStatus::kSolved;
    result->q = theta_init;
    result->iterations = 1;
    FillPoseError(model_, X_BT, result);
  }

 private:
  const RobotModel& model_;
};

// KDL's answer with joint 1 turned a full revolution: the same pose, but outside the joint limits.
class WrappingSolver final : public IkSolver {
 public:
  explicit WrappingSolver(const RobotModel& model) : model_(model), kdl_(model) {}
  std::string name() const override { return "wrap"; }
  const RobotModel& model() const override { return model_; }
  std::unique_ptr<IkWorkspace> MakeWorkspace() const override { return kdl_.MakeWorkspace(); }
  using IkSolver::Solve;
  void Solve(const Eigen::Isometry3d& X_BT, const Eigen::Ref<const Eigen::VectorXd>& theta_init,
             const IkOptions& options, IkWorkspace& workspace, IkResult* result) const override {
    kdl_.Solve(X_BT, theta_init, options, workspace, result);
    result->q[0] += 2 * M_PI;
  }

 private:
  const RobotModel& model_;
  KdlSolver kdl_;
};

TEST(IkBenchmark, KdlCountsAndPercentilesAreConsistent) {
  const KdlSolver kdl(Iiwa());
  IkBenchmarkConfig config;
  config.samples = 100;
  config.tol = 1e-5;
  Recount recount;
  recount.Observe(&config, config.tol);
  const IkBenchmarkReport report = RunIkBenchmark(Iiwa(), {&kdl}, config);
  EXPECT_EQ(report.samples, 100);
  EXPECT_DOUBLE_EQ(report.tol, 1e-5);
  EXPECT_GT(report.fk_us, 0.0);
  ASSERT_EQ(report.solvers.size(), 1u);
  const SolverBenchmark& b = report.solvers[0];
  EXPECT_EQ(b.name, "kdl");
  ExpectConsistent(b, 100, recount);
  // From zero seeds KDL solves some targets and fails others; both must show up.
  EXPECT_GT(b.strict_solved, 0);
  EXPECT_GT(b.mean_iterations, 0.0);
}

TEST(IkBenchmark, SameSeedGivesTheSameTargetsAndCounts) {
  const KdlSolver kdl(Iiwa());
  IkBenchmarkConfig config;
  config.samples = 100;
  config.seed = 2024;
  const IkBenchmarkReport a = RunIkBenchmark(Iiwa(), {&kdl}, config);
  const IkBenchmarkReport b = RunIkBenchmark(Iiwa(), {&kdl}, config);
  EXPECT_EQ(a.solvers[0].strict_solved, b.solvers[0].strict_solved);
  EXPECT_EQ(a.solvers[0].own_solved, b.solvers[0].own_solved);
  EXPECT_DOUBLE_EQ(a.solvers[0].mean_iterations, b.solvers[0].mean_iterations);
  EXPECT_EQ(a.solvers[0].status_counts, b.solvers[0].status_counts);
}

TEST(IkBenchmark, EverySolverSolvesTheSameTargets) {
  // Two copies of one solver in a run see the same targets and seeds, so they count the same.
  const KdlSolver kdl_a(Iiwa());
  const KdlSolver kdl_b(Iiwa());
  IkBenchmarkConfig config;
  config.samples = 60;
  config.seed_policy = SeedPolicy::kRandom;
  std::vector<Eigen::Isometry3d> seen;
  config.observe = [&seen](const IkSolver&, const IkWorkspace&, const Eigen::Isometry3d& X, const IkResult&) {
    seen.push_back(X);
  };
  int progress_calls = 0;
  config.progress = [&](const std::string& solver, int done, int total) {
    EXPECT_EQ(solver, "kdl");
    EXPECT_GE(done, 1);
    EXPECT_LE(done, total);
    ++progress_calls;
  };
  const IkBenchmarkReport report = RunIkBenchmark(Iiwa(), {&kdl_a, &kdl_b}, config);
  ASSERT_EQ(report.solvers.size(), 2u);
  EXPECT_EQ(progress_calls, 120);
  ASSERT_EQ(seen.size(), 120u);
  for (std::size_t i = 0; i < 60; ++i) EXPECT_TRUE(seen[i].isApprox(seen[60 + i], 0.0)) << "target " << i;
  EXPECT_EQ(report.solvers[0].strict_solved, report.solvers[1].strict_solved);
  EXPECT_DOUBLE_EQ(report.solvers[0].mean_iterations, report.solvers[1].mean_iterations);
}

TEST(IkBenchmark, OwnSuccessFlagIsNotTrusted) {
  const LyingSolver liar(Iiwa());
  const WrappingSolver wrap(Iiwa());
  IkBenchmarkConfig config;
  config.samples = 50;
  config.seed_policy = SeedPolicy::kMid;
  Recount recount;
  recount.Observe(&config, config.tol);
  const IkBenchmarkReport report = RunIkBenchmark(Iiwa(), {&liar, &wrap}, config);
  ASSERT_EQ(report.solvers.size(), 2u);
  const SolverBenchmark& l = report.solvers[0];
  ExpectConsistent(l, 50, recount);
  EXPECT_EQ(l.name, "liar");
  EXPECT_EQ(l.own_solved, 50);
  EXPECT_EQ(l.strict_solved, 0);  // FK of the seed is not the target
  const SolverBenchmark& w = report.solvers[1];
  ExpectConsistent(w, 50, recount);
  EXPECT_GT(w.own_solved, 0);
  EXPECT_EQ(w.strict_solved, 0);  // exact poses, but joint 1 outside its limits
}

TEST(IkBenchmark, SeedPolicyNames) {
  EXPECT_STREQ(to_string(SeedPolicy::kZeros), "zeros");
  EXPECT_STREQ(to_string(SeedPolicy::kMid), "mid");
  EXPECT_STREQ(to_string(SeedPolicy::kRandom), "random");
}

using srsplan::testing::CliRun;

CliRun RunCli(const ScopedTempDir& dir, const std::string& args) { return srsplan::testing::RunSrsplan(dir.path(), args); }

TEST(BenchIkCommand, WritesTheJsonReport) {
  ScopedTempDir dir("cli");
  const fs::path json_path = dir / "out.json";
  const CliRun run = RunCli(dir, "bench ik --solvers kdl --samples 50 --json '" + json_path.string() + "' --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("FK floor"));
  EXPECT_THAT(run.out, HasSubstr("kdl"));
  ASSERT_TRUE(fs::exists(json_path));
  const nlohmann::json j = nlohmann::json::parse(ReadText(json_path));
  ASSERT_TRUE(j.contains("machine"));
  EXPECT_TRUE(j["machine"].is_string());
  EXPECT_FALSE(j["machine"].get<std::string>().empty());
  EXPECT_EQ(j.at("samples").get<int>(), 50);
  EXPECT_DOUBLE_EQ(j.at("tol").get<double>(), 1e-5);
  EXPECT_TRUE(j.at("fk_us").is_number());
  EXPECT_GT(j.at("fk_us").get<double>(), 0.0);
  ASSERT_TRUE(j.at("solvers").is_array());
  ASSERT_EQ(j["solvers"].size(), 1u);
  const nlohmann::json& s = j["solvers"][0];
  EXPECT_EQ(s.at("name").get<std::string>(), "kdl");
  for (const char* key : {"solve_rate", "own_success_rate", "mean_us", "median_us", "p99_us", "max_us"}) {
    ASSERT_TRUE(s.contains(key)) << key;
    EXPECT_TRUE(s[key].is_number()) << key;
    EXPECT_GE(s[key].get<double>(), 0.0) << key;
  }
  EXPECT_LE(s["solve_rate"].get<double>(), 1.0);
  EXPECT_LE(s["own_success_rate"].get<double>(), 1.0);
  EXPECT_LE(s["median_us"].get<double>(), s["p99_us"].get<double>());
  EXPECT_LE(s["p99_us"].get<double>(), s["max_us"].get<double>());

  // The program runs the library's experiment with its documented defaults (seed 42, zero seeds): its
  // rates are the counts of that experiment recounted here by the independent DH check.
  const KdlSolver kdl(Iiwa());
  IkBenchmarkConfig config;
  config.samples = 50;
  Recount recount;
  recount.Observe(&config, 1e-5);
  RunIkBenchmark(Iiwa(), {&kdl}, config);
  EXPECT_DOUBLE_EQ(s["solve_rate"].get<double>(), recount.strict.at("kdl") / 50.0);
  EXPECT_DOUBLE_EQ(s["own_success_rate"].get<double>(), recount.own.at("kdl") / 50.0);
}

TEST(BenchIkCommand, UnknownSolverFailsAndWritesNoJson) {
  ScopedTempDir dir("cli");
  const fs::path json_path = dir / "out.json";
  const CliRun run = RunCli(dir, "bench ik --solvers nope --samples 5 --json '" + json_path.string() + "' --quiet");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.err, HasSubstr("'nope'"));
  EXPECT_THAT(run.err, HasSubstr("--solvers"));
  EXPECT_FALSE(fs::exists(json_path));
}

TEST(BenchIkCommand, MissingUrdfFailsNamingTheFile) {
  ScopedTempDir dir("cli");
  const fs::path urdf = dir / "no_such_robot.urdf";
  const fs::path json_path = dir / "out.json";
  const CliRun run =
      RunCli(dir, "bench ik --urdf '" + urdf.string() + "' --samples 5 --json '" + json_path.string() + "' --quiet");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.err, HasSubstr(urdf.string()));
  EXPECT_FALSE(fs::exists(json_path));
}

TEST(BenchIkCommand, BadNumbersAreRejected) {
  ScopedTempDir dir("cli");
  CliRun run = RunCli(dir, "bench ik --solvers kdl --samples 0 --quiet");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.err, HasSubstr("--samples"));
  run = RunCli(dir, "bench ik --solvers kdl --samples 5 --tol -1 --quiet");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.err, HasSubstr("--tol"));
  run = RunCli(dir, "bench ik --solvers kdl --seed-policy sideways --quiet");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.err, HasSubstr("sideways"));
}

TEST(BenchIkCommand, UnwritableJsonPathFailsNamingIt) {
  ScopedTempDir dir("cli");
  const fs::path json_path = dir / "no_such_folder/out.json";
  const CliRun run = RunCli(dir, "bench ik --solvers kdl --samples 5 --json '" + json_path.string() + "' --quiet");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.err, HasSubstr(json_path.string()));
  EXPECT_FALSE(fs::exists(json_path));
}

TEST(BenchIkCommand, RobotOptionsReachTheModel) {
  ScopedTempDir dir("cli");
  // The iiwa package copied without its manifest under another name: package:// URIs then resolve
  // only through --package-path or ROS_PACKAGE_PATH.
  const fs::path copy = dir / "robot_copy";
  fs::copy(SRSPLAN_SOURCE_DIR "/meshes/iiwa14", copy, fs::copy_options::recursive);
  fs::remove(copy / "package.xml");
  const std::string urdf = (copy / "urdf/iiwa14.urdf").string();

  CliRun run = RunCli(dir, "bench ik --solvers kdl --samples 5 --quiet --urdf '" + urdf + "'");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.err, HasSubstr(urdf));
  EXPECT_THAT(run.err, HasSubstr("package://iiwa14_description/"));

  run = RunCli(dir, "bench ik --solvers kdl --samples 5 --quiet --urdf '" + urdf + "' --package-path '/nowhere:" +
                        SRSPLAN_SOURCE_DIR "/meshes' --tip iiwa_link_7");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("tip 'iiwa_link_7'"));

  const std::string env = std::string("ROS_PACKAGE_PATH='") + SRSPLAN_SOURCE_DIR "/meshes' ";
  const fs::path out = dir / "env_stdout.txt";
  const int status = std::system((env + "'" + SRSPLAN_BINARY + "' bench ik --solvers kdl --samples 5 --quiet --urdf '" +
                                  urdf + "' --base iiwa_link_0 >'" + out.string() + "' 2>&1")
                                     .c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << ReadText(out);
  EXPECT_THAT(ReadText(out), HasSubstr("tip 'iiwa_flange'"));

  run = RunCli(dir, "bench ik --solvers kdl --samples 5 --quiet --tip no_such_link");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.err, HasSubstr("tip link 'no_such_link' not found"));
}

}  // namespace
}  // namespace srsplan

