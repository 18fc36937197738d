// The screw task's sequence in the physics world (planner/screw_sequence): a stroke starts only once both
// pads press on the head, the gripper opens fully before every reset, the slip metric is the tool's roll
// less the bolt's, timeouts and states the thread forbids come back as statuses. The trajectory is the
// screw path (planner's GeneratePath) solved point by point by damped least squares, two short strokes;
// expected values come from the task (roll per stroke, pitch), the parts' geometry and the fingers'
// speed, never from a run.
#include <cmath>

#include <gtest/gtest.h>

#include "ik/kinematics.h"
#include "planner/cartesian_task.h"
#include "planner/screw_sequence.h"
#include "test_support.h"

namespace srsplan::planner {
namespace {

using srsplan::testing::Iiwa;
using srsplan::testing::MeshesDir;

const RobotGeometry& ScrewIiwaGeometry() {
  static const RobotGeometry geometry = RobotGeometry::FromModel(Iiwa());
  return geometry;
}

Eigen::VectorXd ScrewStart() {
  Eigen::VectorXd q(7);
  q << 0.527, -0.609, 0.0, 1.430, 0.0, -1.102, -2.9;
  return q;
}

Eigen::VectorXd ScrewSolvePose(const Eigen::Isometry3d& X, Eigen::VectorXd q) {
  Jacobian J;
  for (int it = 0; it < 100; ++it) {
    const Eigen::Isometry3d F = ForwardKinematics(Iiwa(), q);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = X.translation() - F.translation();
    const Eigen::AngleAxisd aa(X.linear() * F.linear().transpose());
    e.tail<3>() = aa.angle() * aa.axis();
    if (e.norm() < 1e-12) break;
    GeometricJacobian(Iiwa(), q, &J);
    q += J.transpose() * (J * J.transpose() + 1e-9 * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(e);
  }
  return q;
}

constexpr double kRollPerStroke = M_PI / 2.0;

// Two strokes of a quarter turn (30 points each), a reset of 16 points between them.
ScrewSimulationInput Task(double pitch_m) {
  ScrewTask task;
  task.theta7_from_rad = ScrewStart()[6];
  task.theta7_to_rad = ScrewStart()[6] + kRollPerStroke;
  task.pitch_m = pitch_m;
  task.strokes = 2;
  task.screw_points = 30;
  task.reset_points = 16;
  const CartesianPath path = GeneratePath(Iiwa(), task, ScrewStart());
  ScrewSimulationInput input;
  Eigen::VectorXd q = ScrewStart();
  for (const auto& X : path.X_BT) {
    q = ScrewSolvePose(X, q);
    input.q.push_back(q);
  }
  input.strokes = task.strokes;
  input.screw_points = task.screw_points;
  input.reset_points = task.reset_points;
  input.roll_per_stroke_rad = kRollPerStroke;
  input.q_start = ScrewStart();
  input.world.robot = &Iiwa();
  input.world.geometry = &ScrewIiwaGeometry();
  physics::GripperMount g;
  g.part = physics::LoadPartModel(MeshesDir() + "/gripper_2f85/urdf/gripper_2f85.urdf");
  g.open_position_m = 0.0345;  // 3 mm beside the 10 mm head
  input.world.gripper = g;
  physics::BoltMount b;
  b.part = physics::LoadPartModel(MeshesDir() + "/m6_bolt/urdf/m6_bolt.urdf");
  b.pitch_m = pitch_m;
  input.world.bolt = b;
  input.options.approach_lift_m = 0.01;
  input.options.settle_time_s = 0.05;
  return input;
}

// The first sample of each phase change into `phase`.
std::vector<const ScrewSample*> FirstSamplesOf(const ScrewSimulationResult& r, ScrewPhase phase) {
  std::vector<const ScrewSample*> out;
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    if (r.samples[i].phase == phase && (i == 0 || r.samples[i - 1].phase != phase)) out.push_back(&r.samples[i]);
  }
  return out;
}

TEST(ScrewSequence, AStrokeStartsOnlyOnceBothPadsPressWithTheGripForce) {
  ScrewSimulationInput input = Task(0.001);
  // Slow fingers: from fully open, the pads reach the 10 mm head after (85 - 10) / 2 mm at 10 mm/s.
  input.world.gripper->open_position_m.reset();
  input.world.gripper->finger_speed_m_s = 0.01;
  input.options.close_timeout_s = 6.0;
  input.options.open_timeout_s = 6.0;
  const ScrewSimulationResult r = SimulateScrewTask(input);
  ASSERT_EQ(r.status, ScrewSimulationStatus::kOk) << r.message;
  ASSERT_EQ(r.stroke_start_s.size(), 2u);
  const double travel_s = 0.5 * (0.085 - 0.010) / 0.01;
  const double close_begins_s = r.stroke_start_s[0] - travel_s;
  // The closing began after the approach; the stroke waited for the fingers' whole travel.
  const auto closes = FirstSamplesOf(r, ScrewPhase::kClose);
  ASSERT_FALSE(closes.empty());
  EXPECT_GE(close_begins_s, closes[0]->time_s - 0.02);
  for (const ScrewSample* s : FirstSamplesOf(r, ScrewPhase::kStroke)) {
    EXPECT_GE(s->grip_force_n, kGripEstablishedFraction * 40.0) << "at " << s->time_s << " s";
    EXPECT_NEAR(s->finger_m, 0.5 * (0.085 - 0.010), 2e-4);
  }
  // No catch-up: the pads held from the stroke's first step (thread torque 0.05 N m, 15 % of 2 mu F r).
  for (double slip : r.slip_deg_per_stroke) EXPECT_LT(slip, 0.5);
}

TEST(ScrewSequence, TheGripperOpensFullyBeforeEveryResetAndTheResetLeavesTheBoltAlone) {
  const ScrewSimulationInput input = Task(0.00125);  // the pitch at which the gripper once stayed shut
  const ScrewSimulationResult r = SimulateScrewTask(input);
  ASSERT_EQ(r.status, ScrewSimulationStatus::kOk) << r.message;
  ASSERT_EQ(r.reset_start_s.size(), 1u);
  bool in_reset = false;
  double depth_at_reset = 0.0;
  for (const ScrewSample& s : r.samples) {
    if (s.phase != ScrewPhase::kReset) {
      in_reset = false;
      continue;
    }
    if (!in_reset) {
      // The reset begins with the fingers at their open position and no pad on the head.
      EXPECT_NEAR(s.finger_m, *input.world.gripper->open_position_m, 2 * kFingerOpenTolerance_m);
      EXPECT_EQ(s.pad_force_n, 0.0);
      depth_at_reset = s.depth_m;
      in_reset = true;
    }
    // Nothing touches the bolt during the reset: no torque, no turn, no depth change.
    EXPECT_NEAR(s.depth_m, depth_at_reset, 1e-6) << "at " << s.time_s << " s";
  }
  // Both strokes drove the thread: pitch x quarter turns.
  EXPECT_NEAR(r.depth_m, 0.00125 * 2 * 0.25, 0.05 * 0.00125 * 0.5);
}

TEST(ScrewSequence, SlipIsTheToolsRollLessTheBoltsRoll) {
  ScrewSimulationInput input = Task(0.001);
  // A thread far stiffer than the pads' 2 mu F r = 0.324 N m: the pads slip for the whole stroke, the
  // bolt stays, so the slip is the stroke's whole roll and the bolt goes nowhere.
  input.world.bolt->friction_torque_nm = 1.0;
  const ScrewSimulationResult r = SimulateScrewTask(input);
  ASSERT_EQ(r.status, ScrewSimulationStatus::kOk) << r.message;
  ASSERT_EQ(r.slip_deg_per_stroke.size(), 2u);
  for (double slip : r.slip_deg_per_stroke) EXPECT_NEAR(slip, kRollPerStroke * 180.0 / M_PI, 5.0);
  EXPECT_LT(std::abs(r.depth_m), 0.02 * r.commanded_depth_m);
  // And with a light thread the pads hold: no slip, the commanded depth.
  input.world.bolt->friction_torque_nm = 0.05;
  const ScrewSimulationResult held = SimulateScrewTask(input);
  ASSERT_EQ(held.status, ScrewSimulationStatus::kOk) << held.message;
  EXPECT_LT(held.max_slip_deg_per_stroke, 0.5);
  EXPECT_NEAR(held.depth_m, held.commanded_depth_m, 0.02 * held.commanded_depth_m);
}

TEST(ScrewSequence, TimeoutsComeBackAsStatusesNamingTheirOption) {
  ScrewSimulationInput input = Task(0.001);
  input.world.gripper->open_position_m.reset();
  input.world.gripper->finger_speed_m_s = 0.01;  // 3.75 s to the head
  input.options.close_timeout_s = 0.5;
  const ScrewSimulationResult r = SimulateScrewTask(input);
  EXPECT_EQ(r.status, ScrewSimulationStatus::kGripNotEstablished);
  EXPECT_NE(r.message.find("close_timeout_s"), std::string::npos) << r.message;
  EXPECT_TRUE(r.stroke_start_s.empty());
  input = Task(0.001);
  input.world.gripper->finger_speed_m_s = 0.01;
  input.options.open_timeout_s = 0.05;  // 3 mm at 10 mm/s take 0.3 s
  const ScrewSimulationResult o = SimulateScrewTask(input);
  EXPECT_EQ(o.status, ScrewSimulationStatus::kGripperDidNotOpen);
  EXPECT_NE(o.message.find("open_timeout_s"), std::string::npos) << o.message;
  EXPECT_TRUE(o.reset_start_s.empty());
}

TEST(ScrewSequence, ABoltOffItsHelixIsReportedAsAStateNotAsDepth) {
  // Without the helix's projection, Bullet's gear and the pads fight over the light bolt: with the
  // tool descending 2 mm per turn on a 1 mm thread the slide leaves the helix (the sequence checks every
  // step against slide = pitch x turns).
  ScrewSimulationInput input = Task(0.001);
  input.world.bolt->pitch_m = 0.0005;
  input.world.bolt->project_helix = false;
  input.world.settings.bullet_gear_constraint = true;
  input.world.settings.fresh_contacts = false;
  const ScrewSimulationResult r = SimulateScrewTask(input);
  EXPECT_EQ(r.status, ScrewSimulationStatus::kImpossibleState);
  EXPECT_NE(r.message.find("off_helix"), std::string::npos) << r.message;
  int marked = 0;
  for (const ScrewSample& s : r.samples) marked += s.bolt_state == BoltState::kOffHelix ? 1 : 0;
  EXPECT_GT(marked, 0);
  // The shipped world keeps it on the helix: the same task is ok.
  input.world.bolt->project_helix = true;
  input.world.settings = physics::PhysicsSettings{};
  const ScrewSimulationResult ok = SimulateScrewTask(input);
  EXPECT_EQ(ok.status, ScrewSimulationStatus::kOk) << ok.message;
  for (const ScrewSample& s : ok.samples) EXPECT_NE(s.bolt_state, BoltState::kOffHelix);
}

TEST(ScrewSequence, TheReportedGripNeverExceedsTheMotorBound) {
  for (double grip : {1.0, 40.0}) {
    ScrewSimulationInput input = Task(0.001);
    input.world.gripper->grip_force_n = grip;
    const ScrewSimulationResult r = SimulateScrewTask(input);
    // At 1 N the pads' capacity, 2 mu F r = 0.008 N m, is below the thread's 0.05 N m: they slip through
    // stroke 1, and after the reset so weak a grip cannot pull the arm's few micrometres of tracking
    // error onto the head, so stroke 2 may not start (one pad presses, its mimic stops short). Whatever
    // the status, the grip reported is the motors'.
    if (grip >= 40.0) {
      ASSERT_EQ(r.status, ScrewSimulationStatus::kOk) << r.message;
    } else {
      ASSERT_TRUE(r.status == ScrewSimulationStatus::kOk || r.status == ScrewSimulationStatus::kGripNotEstablished)
          << r.message;
    }
    ASSERT_GE(r.stroke_start_s.size(), 1u);
    // The grip is the fingers' drive, bounded by the motor's force (a mean over a sample's steps: up
    // to rounding).
    EXPECT_LE(r.max_grip_force_n, grip * (1.0 + 1e-12)) << "grip " << grip << " N";
    EXPECT_GE(r.max_grip_force_n, kGripEstablishedFraction * grip);
  }
}

}  // namespace
}  // namespace srsplan::planner
