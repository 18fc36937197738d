// The SRS projection and sampler: outputs on the manifold and inside the limits (by an independent DH
// model), idempotent, keeping the input's elbow swivel, continuous, failing instead of jumping, and
// allocation-free per call.
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "ik/kinematics.h"
#include "ik/srs_solver.h"
#include "planner/constrained/srs_projection.h"
#include "test_support.h"

namespace srsplan::planner {
namespace {

using srsplan::testing::Iiwa;
using srsplan::testing::IiwaDhForwardKinematics;
using srsplan::testing::RandomJoints;
using srsplan::testing::Reproducer;

// The iiwa's shoulder P2, elbow P3 and wrist P4 from the DH chain written out in test_support.
using ArmPoints = srsplan::testing::IiwaArmPoints;
ArmPoints DhArmPoints(const Eigen::VectorXd& q) { return srsplan::testing::IiwaDhArmPoints(q); }

// The angle (rad) between the elbow's offsets from the shoulder-wrist axis of two configurations.
double SwivelChange(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  auto offset = [](const ArmPoints& p) {
    const Eigen::Vector3d u = (p.wrist - p.shoulder).normalized(), e = p.elbow - p.shoulder;
    return Eigen::Vector3d(e - e.dot(u) * u);
  };
  const Eigen::Vector3d ea = offset(DhArmPoints(a)), eb = offset(DhArmPoints(b));
  return std::atan2(ea.cross(eb).norm(), ea.dot(eb));
}

// ||F|| of a pointing-down axis constraint with a tool offset, and of an orientation + line constraint,
// by the DH model.
Eigen::Isometry3d ProjectionOffset() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.0, 0.0, 0.10);
  return X;
}
ToolConstraintSpec AxisDown() {
  ToolConstraintSpec s;
  s.X_TE = ProjectionOffset();
  s.axis_B = Eigen::Vector3d(0, 0, -1);
  return s;
}
ToolConstraintSpec OrientationOnLine() {
  ToolConstraintSpec s;
  s.X_TE = ProjectionOffset();
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  s.orientation_B = R;
  s.line = ToolConstraintSpec::Line{Eigen::Vector3d(0.55, 0.0, 0.3), Eigen::Vector3d(0, 0, 1)};
  return s;
}
ToolConstraintSpec AxisOnPlane() {
  ToolConstraintSpec s = AxisDown();
  s.plane = ToolConstraintSpec::Plane{Eigen::Vector3d(0, 0, 0.25), Eigen::Vector3d(0, 0, 1)};
  return s;
}
double OracleViolation(const ToolConstraintSpec& s, const Eigen::VectorXd& q) {
  const Eigen::Isometry3d X = IiwaDhForwardKinematics(q) * s.X_TE;
  double sq = 0;
  if (s.axis_B) sq += (X.linear().col(2) - s.axis_B->normalized()).squaredNorm();
  if (s.orientation_B) sq += (X.linear() - *s.orientation_B).squaredNorm();
  if (s.plane) sq += std::pow(s.plane->normal_B.normalized().dot(X.translation() - s.plane->point_B), 2);
  if (s.line) {
    const Eigen::Vector3d u = s.line->direction_B.normalized(), r = X.translation() - s.line->point_B;
    sq += (r - r.dot(u) * u).squaredNorm();
  }
  return std::sqrt(sq);
}

ToolRegion Region() { return {Eigen::Vector3d(0.2, -0.6, 0.1), Eigen::Vector3d(0.8, 0.6, 0.8)}; }

TEST(SrsSampler, EverySampleIsOnTheManifoldInsideTheLimits) {
  const RobotModel& model = Iiwa();
  for (const ToolConstraintSpec& spec : {AxisDown(), OrientationOnLine(), AxisOnPlane()}) {
    const ToolConstraintFunction f(model, spec);
    const SrsProjection srs(model, f);
    auto ws = srs.MakeWorkspace();
    std::mt19937_64 rng(21);
    Eigen::VectorXd q(7);
    int solved = 0;
    for (int k = 0; k < 300; ++k) {
      if (!srs.Sample(Region(), rng, q, ws)) continue;
      ++solved;
      SCOPED_TRACE(Reproducer("sample", 21, k, q));
      // The oracle's ||F|| counts the held axis as a vector difference: a tool pointing up would fail.
      EXPECT_LT(OracleViolation(spec, q), 1e-9);
      EXPECT_TRUE(model.WithinLimits(q));
    }
    EXPECT_GE(solved, 290);
  }
}

TEST(SrsSampler, SamplesOnABranchKeepItsSignsAndTheSwivelBand) {
  // The planner's sampler: on the start's branch, swivels within the band (signs of q2, -q4, q6 and the
  // swivel read off the DH model here).
  const RobotModel& model = Iiwa();
  const ToolConstraintFunction f(model, AxisDown());
  const SrsProjection srs(model, f);
  auto ws = srs.MakeWorkspace();
  std::mt19937_64 rng(22);
  Eigen::VectorXd q(7);
  for (const std::array<int, 3> signs : {std::array<int, 3>{1, 1, 1}, std::array<int, 3>{1, 1, -1}, std::array<int, 3>{-1, 1, -1}}) {
    SrsSampleBias bias;
    bias.branch.sign = signs;
    bias.swivel_centre_rad = 0.4;
    bias.swivel_half_width_rad = 0.3;
    bias.theta_init = Eigen::VectorXd::Zero(7);
    int solved = 0;
    for (int k = 0; k < 300; ++k) {
      if (!srs.SampleOnBranch(Region(), bias, rng, q, ws)) continue;
      ++solved;
      SCOPED_TRACE(Reproducer("sample", 22, k, q));
      EXPECT_LT(OracleViolation(AxisDown(), q), 1e-9);
      EXPECT_TRUE(model.WithinLimits(q));
      EXPECT_EQ(q[1] > 0 ? 1 : -1, signs[0]);
      EXPECT_EQ(-q[3] > 0 ? 1 : -1, signs[1]);
      EXPECT_EQ(q[5] > 0 ? 1 : -1, signs[2]);
      EXPECT_LE(std::abs(std::remainder(srsplan::testing::IiwaDhSwivel(q) - 0.4, 2 * M_PI)), 0.3 + 1e-7);
    }
    EXPECT_GE(solved, 100);
  }
}

TEST(SrsProjection, LandsOnTheManifoldKeepsTheSwivelAndIsIdempotent) {
  const RobotModel& model = Iiwa();
  for (const ToolConstraintSpec& spec : {AxisDown(), OrientationOnLine(), AxisOnPlane()}) {
    const ToolConstraintFunction f(model, spec);
    const SrsProjection srs(model, f);
    auto ws = srs.MakeWorkspace();
    std::mt19937_64 rng(22);
    std::normal_distribution<double> noise(0.0, 0.02);
    Eigen::VectorXd on(7);
    int projected = 0, tried = 0;
    double worst_swivel = 0.0;
    std::vector<double> swivel_changes;
    for (int k = 0; k < 300; ++k) {
      if (!srs.Sample(Region(), rng, on, ws)) continue;
      Eigen::VectorXd x = on;
      for (int i = 0; i < 7; ++i) x[i] += noise(rng);  // off the manifold by a geodesic step
      const Eigen::VectorXd input = x;
      ++tried;
      const ProjectionStatus status = srs.Project(x, ws);
      SCOPED_TRACE(Reproducer("input", 22, k, input));
      if (status != ProjectionStatus::kProjected) {
        EXPECT_EQ(x, input);  // left unchanged on failure
        continue;
      }
      ++projected;
      EXPECT_LT(OracleViolation(spec, x), 1e-9);
      EXPECT_TRUE(model.WithinLimits(x));
      EXPECT_LE((x - input).cwiseAbs().maxCoeff(), srs.options().max_joint_step_rad);
      worst_swivel = std::max(worst_swivel, SwivelChange(input, x));
      swivel_changes.push_back(SwivelChange(input, x));
      Eigen::VectorXd again = x;
      ASSERT_EQ(srs.Project(again, ws), ProjectionStatus::kProjected);
      EXPECT_LT((again - x).cwiseAbs().maxCoeff(), 1e-8);
    }
    // Nearly every input near the manifold projects, and the elbow keeps its swivel: h starts from the
    // input's swivel, so the elbow's offset turns by about as much as the shoulder-wrist axis does (1-2
    // mrad for these inputs); where h's limit corrections act it moves further, but never by as much as
    // the 0.2 rad jump bound (the other elbow would be pi away).
    EXPECT_GE(projected, tried * 9 / 10);
    std::sort(swivel_changes.begin(), swivel_changes.end());
    ASSERT_FALSE(swivel_changes.empty());
    EXPECT_LT(swivel_changes[swivel_changes.size() / 2], 0.03);
    EXPECT_LT(worst_swivel, 0.2);
  }
}

TEST(SrsProjection, IsContinuous) {
  // Inputs 1e-3 rad apart give outputs within lambda * delta = 2 * 0.05 of each other.
  const RobotModel& model = Iiwa();
  const ToolConstraintFunction f(model, AxisDown());
  const SrsProjection srs(model, f);
  auto ws = srs.MakeWorkspace();
  std::mt19937_64 rng(23);
  std::normal_distribution<double> noise(0.0, 0.02);
  Eigen::VectorXd on(7);
  int pairs = 0;
  for (int k = 0; k < 300; ++k) {
    if (!srs.Sample(Region(), rng, on, ws)) continue;
    Eigen::VectorXd a = on, d(7);
    for (int i = 0; i < 7; ++i) {
      a[i] += noise(rng);
      d[i] = noise(rng);
    }
    Eigen::VectorXd b = a + 1e-3 * d.normalized();
    if (srs.Project(a, ws) != ProjectionStatus::kProjected || srs.Project(b, ws) != ProjectionStatus::kProjected) continue;
    ++pairs;
    EXPECT_LT((a - b).norm(), 0.1) << Reproducer("pair", 23, k, a);
  }
  EXPECT_GE(pairs, 250);
}

TEST(SrsProjection, FailsInsteadOfJumping) {
  const RobotModel& model = Iiwa();
  const ToolConstraintFunction f(model, AxisDown());
  SrsProjectionOptions options;
  options.max_joint_step_rad = 1e-3;
  const SrsProjection srs(model, f, options);
  auto ws = srs.MakeWorkspace();
  // The tool 0.3 rad off vertical: the nearest satisfying configuration is farther than 1e-3 rad.
  Eigen::VectorXd x(7);
  x << 0.1, 0.6, 0.0, -1.4, 0.0, 1.1 + 0.3, 0.0;
  const Eigen::VectorXd input = x;
  EXPECT_EQ(srs.Project(x, ws), ProjectionStatus::kJumped);
  EXPECT_EQ(x, input);
  Eigen::VectorXd bad = x;
  bad[2] = std::nan("");
  EXPECT_EQ(srs.Project(bad, ws), ProjectionStatus::kInvalidInput);
}

TEST(SrsProjection, ProjectionAndSolveFromDoNotAllocate) {
  const RobotModel& model = Iiwa();
  const ToolConstraintFunction f(model, AxisDown());
  const SrsProjection srs(model, f);
  auto ws = srs.MakeWorkspace();
  std::mt19937_64 rng(24);
  std::vector<Eigen::VectorXd> inputs;
  Eigen::VectorXd q(7);
  while (inputs.size() < 100) {
    if (srs.Sample(Region(), rng, q, ws)) inputs.push_back(q + 0.01 * Eigen::VectorXd::Ones(7));
  }
  int projected = 0;
  long allocations = 0;
  {
    const srsplan::testing::CountAllocations count;
    for (auto& x : inputs) projected += srs.Project(x, ws) == ProjectionStatus::kProjected;
    for (int k = 0; k < 100; ++k) projected += srs.Sample(Region(), rng, q, ws);
    allocations = count.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(projected, 150);
}

TEST(SrsRefinement, ARefinedSolveOnTheOffsetArmDoesNotAllocate) {
  // The SRS IK on tests/data/iiwa14_offset.urdf (SRS within 0.5 mm) refines every answer on the URDF's
  // kinematics; the Newton steps work in the solver's workspace. Counted: this program's operator new (the
  // standard library's containers and buffers); Eigen's dynamic matrices go through malloc and are not
  // counted, the refinement's are fixed-size.
  const RobotModel model = RobotModel::FromUrdfFile(SRSPLAN_SOURCE_DIR "/tests/data/iiwa14_offset.urdf");
  SrsSolverOptions options;
  options.structure_tolerance_m = 5e-4;
  const SrsSolver solver(model, options);
  ASSERT_TRUE(solver.refines_on_model());
  auto ws = solver.MakeWorkspace();
  std::mt19937_64 rng(5);
  std::vector<Eigen::Isometry3d> targets;
  for (int s = 0; s < 200; ++s) targets.push_back(ForwardKinematics(model, RandomJoints(model, rng)));
  IkOptions ik;
  ik.position_tolerance_m = 1e-6;
  ik.rotation_tolerance_rad = 1e-6;
  const Eigen::VectorXd seed = Eigen::VectorXd::Zero(7);
  IkResult r;
  solver.Solve(targets[0], seed, ik, *ws, &r);  // sizes r.q
  int solved = 0, stepped = 0;
  long allocations = 0;
  {
    const srsplan::testing::CountAllocations count;
    for (const auto& X : targets) {
      solver.Solve(X, seed, ik, *ws, &r);
      solved += r.solved();
      stepped += SrsSolver::Stats(*ws).refine_steps > 0;
    }
    allocations = count.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GE(solved, 195);
  EXPECT_GE(stepped, 150);  // the Newton steps ran
}

}  // namespace
}  // namespace srsplan::planner
