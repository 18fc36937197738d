// The thread and the pads against the laws (scene/physics): Coulomb friction at the pads, 2 mu F r,
// static and while the tool turns at the screw task's rate; frictionless pads transmit no torque; the
// helix advances by the pitch per turn, gripped or not and whatever the tool's descent; a push without
// torque moves nothing; nothing passes the seat, and a seated bolt turns only above the seating torque;
// gravity changes no contact figure. Every expected value comes from the law and the parts' URDFs
// (mu is the product of the two colliders' coefficients, Bullet's combination rule; r the head's
// radius), never from a run. Loops are capped by step counts; no verdict depends on time.
#include <cmath>

#include <gtest/gtest.h>

#include "ik/kinematics.h"
#include "scene/physics/physics_world.h"
#include "test_support.h"

namespace srsplan::physics {
namespace {

using srsplan::testing::Iiwa;
using srsplan::testing::MeshesDir;

const RobotGeometry& ThreadIiwaGeometry() {
  static const RobotGeometry geometry = RobotGeometry::FromModel(Iiwa());
  return geometry;
}
const PartModel& ThreadGripper() {
  static const PartModel part = LoadPartModel(MeshesDir() + "/gripper_2f85/urdf/gripper_2f85.urdf");
  return part;
}
const PartModel& ThreadBolt() {
  static const PartModel part = LoadPartModel(MeshesDir() + "/m6_bolt/urdf/m6_bolt.urdf");
  return part;
}

// The head's radius from the bolt's URDF: its widest cylinder.
double HeadRadius() {
  double r = 0.0;
  for (const auto& c : ThreadBolt().links[2].collisions) {
    if (c.kind == PartCollision::Kind::kCylinder) r = std::max(r, c.dimensions_m.x());
  }
  return r;
}

// The screw task's start joints (URDF convention), joint 7 near its lower limit so that a 270 deg
// roll stays within its range.
Eigen::VectorXd ThreadStart() {
  Eigen::VectorXd q(7);
  q << 0.527, -0.609, 0.0, 1.430, 0.0, -1.102, -2.9;
  return q;
}

Eigen::VectorXd ThreadSolvePose(const Eigen::Isometry3d& X, Eigen::VectorXd q) {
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

struct Bench {
  double grip_n{40.0};
  double friction{0.9};
  double thread_nm{0.05};
  double seating_nm{10.0};
  double pitch_m{0.001};
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  bool free_bolt{false};
};

std::unique_ptr<PhysicsWorld> BuildAtStart(const Bench& s) {
  WorldSpec spec;
  spec.robot = &Iiwa();
  spec.geometry = &ThreadIiwaGeometry();
  spec.settings.friction = s.friction;
  spec.settings.gravity_m_s2 = s.gravity;
  GripperMount g;
  g.part = ThreadGripper();
  g.grip_force_n = s.grip_n;
  spec.gripper = g;
  BoltMount b;
  b.part = ThreadBolt();
  b.pitch_m = s.pitch_m;
  b.friction_torque_nm = s.thread_nm;
  b.seating_torque_nm = s.seating_nm;
  b.free = s.free_bolt;
  const Eigen::Isometry3d X_TC = g.part.links[static_cast<std::size_t>(g.part.LinkIndex(g.tcp_link))].X_PL;
  b.X_WH = HoleFrameUnderTool(b.part, ForwardKinematics(Iiwa(), ThreadStart()) * X_TC);
  spec.bolt = b;
  auto built = PhysicsWorld::Build(spec);
  EXPECT_EQ(built.status, BuildStatus::kOk) << built.message;
  // The fingers start 1 mm short of the head (the pads touch a centred 10 mm head at 37.5 mm).
  if (built.world) built.world->ResetRobot(ThreadStart(), 0.0365);
  return std::move(built.world);
}

// Holds the start pose for `steps` steps with the gripper commanded as given.
void Hold(PhysicsWorld& w, GripperCommand command, int steps) {
  w.CommandGripper(command);
  for (int i = 0; i < steps; ++i) {
    w.SetJointTargets(ThreadStart(), Eigen::VectorXd::Zero(7));
    w.Step();
  }
}

struct TurnResult {
  double tool_deg{0.0};
  double bolt_deg{0.0};
  double advance_m{0.0};
  double max_penetration_m{0.0};
  double mean_grip_n{0.0};  // the pads' mean normal force on the head
};

// Closes on the head (0.3 s for the last millimetre and the grip to settle), then turns the tool by
// `roll_deg` about its axis at 1.18 rad/s (half of joint 7's limit, the screw task's rate) with 0.2 s
// ramps, descending `descent_per_turn_m` per turn (joints by damped least squares every 1.1 deg).
TurnResult Turn(PhysicsWorld& w, double roll_deg, double descent_per_turn_m) {
  Hold(w, GripperCommand::kClose, 300);
  const double roll = roll_deg * M_PI / 180.0, rate = 1.18, ramp = 0.2, dt = w.settings().time_step_s;
  const int waypoints = std::max(4, static_cast<int>(roll_deg / 1.125));
  const Eigen::Isometry3d X0 = ForwardKinematics(Iiwa(), ThreadStart());
  std::vector<Eigen::VectorXd> wp{ThreadStart()};
  for (int i = 1; i <= waypoints; ++i) {
    const double u = static_cast<double>(i) / waypoints;
    Eigen::Isometry3d X = X0 * Eigen::AngleAxisd(u * roll, Eigen::Vector3d::UnitZ());
    X.translation() += X0.linear().col(2) * (u * descent_per_turn_m * roll / (2.0 * M_PI));
    wp.push_back(ThreadSolvePose(X, wp.back()));
  }
  const double T = roll / rate + ramp, v = 1.0 / (T - ramp);
  TurnResult r;
  const double slide0 = w.bolt_slide_m(), turn0 = w.bolt_turn_rad();
  const Eigen::Vector3d x0 = w.ToolFrame().linear().col(0);
  const int steps = static_cast<int>(std::ceil(T / dt)) + 200;
  for (int i = 1; i <= steps; ++i) {
    const double t = std::min(i * dt, T);
    double u = 0.5 * v * ramp + v * (t - ramp), du = v;
    if (t < ramp) u = 0.5 * v * t * t / ramp, du = v * t / ramp;
    if (t > T - ramp) u = 1.0 - 0.5 * v * (T - t) * (T - t) / ramp, du = v * (T - t) / ramp;
    const double s = u * waypoints;
    const int seg = std::min(waypoints - 1, static_cast<int>(s));
    const Eigen::VectorXd& a = wp[static_cast<std::size_t>(seg)];
    const Eigen::VectorXd& b = wp[static_cast<std::size_t>(seg + 1)];
    w.SetJointTargets(a + (s - seg) * (b - a), Eigen::VectorXd((b - a) * waypoints * du));
    const StepContacts c = w.Step();
    r.max_penetration_m = std::max(r.max_penetration_m, c.max_penetration_m);
    r.mean_grip_n += 0.5 * (c.pad_force_n[0] + c.pad_force_n[1]) / steps;  // the pads' contact force
  }
  const Eigen::Vector3d x1 = w.ToolFrame().linear().col(0), z = w.ToolFrame().linear().col(2);
  r.tool_deg = std::atan2(x0.cross(x1).dot(z), x0.dot(x1)) * 180.0 / M_PI;
  if (r.tool_deg < -1.0) r.tool_deg += 360.0;
  r.bolt_deg = -(w.bolt_turn_rad() - turn0) * 180.0 / M_PI;  // about the tool's z, the hole's -z
  r.advance_m = slide0 - w.bolt_slide_m();
  return r;
}

// The pads' torque capacity by Coulomb's law: two pads, each pressing with F, friction mu = f * f.
double Capacity(const Bench& s) { return 2.0 * s.friction * s.friction * s.grip_n * HeadRadius(); }

TEST(PhysicsThread, PadsHoldBelowAndSlipAboveTwoMuFrWhileTurningAtTheTasksRate) {
  for (double grip : {20.0, 40.0}) {
    for (double friction : {0.7071, 0.9}) {
      for (double factor : {0.85, 1.15}) {
        Bench s;
        s.grip_n = grip;
        s.friction = friction;
        s.thread_nm = factor * Capacity(s);
        SCOPED_TRACE("grip " + std::to_string(grip) + " N, friction " + std::to_string(friction) + ", thread " +
                     std::to_string(factor) + " x 2 mu F r");
        auto w = BuildAtStart(s);
        ASSERT_TRUE(w);
        const TurnResult r = Turn(*w, 90.0, s.pitch_m);
        EXPECT_NEAR(r.tool_deg, 90.0, 0.5);
        if (factor < 1.0) {
          EXPECT_NEAR(r.bolt_deg, r.tool_deg, 1.0) << "the pads must hold: the bolt turns with the tool";
        } else {
          EXPECT_LT(std::abs(r.bolt_deg), 0.1 * r.tool_deg) << "the pads must slip: the thread holds the bolt";
        }
      }
    }
  }
}

TEST(PhysicsThread, PadsHoldBelowAndSlipAboveTwoMuFrStatically) {
  for (double grip : {20.0, 40.0}) {
    for (double friction : {0.7071, 0.9}) {
      Bench s;
      s.grip_n = grip;
      s.friction = friction;
      // Enough thread friction to hold the bolt's weight (a frictionless helix lets it screw itself in:
      // m g pitch / 2 pi = 1.3e-5 N m), at most 1 % of the pads' capacity.
      s.thread_nm = 0.001;
      for (double factor : {0.85, 1.15}) {
        SCOPED_TRACE("grip " + std::to_string(grip) + " N, friction " + std::to_string(friction) + ", torque " +
                     std::to_string(factor) + " x 2 mu F r");
        auto w = BuildAtStart(s);
        ASSERT_TRUE(w);
        Hold(*w, GripperCommand::kClose, 300);
        const double turn0 = w->bolt_turn_rad();
        for (int i = 0; i < 500; ++i) {
          w->ApplyBoltTorque(-factor * Capacity(s));  // into the hole
          w->SetJointTargets(ThreadStart(), Eigen::VectorXd::Zero(7));
          w->Step();
        }
        const double turned_deg = -(w->bolt_turn_rad() - turn0) * 180.0 / M_PI;
        if (factor < 1.0) {
          EXPECT_LT(std::abs(turned_deg), 0.5);
        } else {
          EXPECT_GT(turned_deg, 30.0);
        }
      }
    }
  }
}

TEST(PhysicsThread, FrictionlessPadsTurnTheBoltLessThanOneDegree) {
  Bench s;
  s.friction = 0.0;
  auto w = BuildAtStart(s);
  ASSERT_TRUE(w);
  const TurnResult r = Turn(*w, 180.0, s.pitch_m);
  EXPECT_NEAR(r.tool_deg, 180.0, 0.5);
  EXPECT_LT(std::abs(r.bolt_deg), 1.0);
}

TEST(PhysicsThread, TheThreadTorqueChangesSlipMonotonically) {
  double previous = -1.0;
  std::vector<double> slips;
  for (double factor : {0.5, 0.9, 1.1, 1.5}) {
    Bench s;
    s.thread_nm = factor * Capacity(s);
    auto w = BuildAtStart(s);
    ASSERT_TRUE(w);
    const TurnResult r = Turn(*w, 90.0, s.pitch_m);
    const double slip = r.tool_deg - r.bolt_deg;
    slips.push_back(slip);
    EXPECT_GE(slip, previous - 0.01) << "thread " << factor << " x 2 mu F r";
    previous = slip;
  }
  EXPECT_LT(slips.front(), 1.0);
  EXPECT_GT(slips.back(), 0.9 * 90.0);
}

TEST(PhysicsThread, AdvancePerTurnIsThePitchGrippedOrNotWhateverTheToolsDescent) {
  for (double pitch : {0.0005, 0.001, 0.0015}) {
    SCOPED_TRACE("pitch " + std::to_string(pitch));
    Bench s;
    s.pitch_m = pitch;
    // Gripped, the tool descending 1 mm per turn: on the 0.5 and 1.5 mm threads the mismatch is the
    // pads' to take.
    auto w = BuildAtStart(s);
    ASSERT_TRUE(w);
    const TurnResult r = Turn(*w, 180.0, 0.001);
    ASSERT_GT(r.bolt_deg, 170.0);
    EXPECT_NEAR(r.advance_m / (r.bolt_deg / 360.0), pitch, 0.01 * pitch);
    // Free of the gripper, a torque above the thread's friction drives it in.
    auto f = BuildAtStart(s);
    ASSERT_TRUE(f);
    Hold(*f, GripperCommand::kOpen, 200);
    const double slide0 = f->bolt_slide_m(), turn0 = f->bolt_turn_rad();
    for (int i = 0; i < 20000 && f->bolt_turn_rad() - turn0 > -2.0 * M_PI; ++i) {
      f->ApplyBoltTorque(-1.2 * s.thread_nm);
      f->SetJointTargets(ThreadStart(), Eigen::VectorXd::Zero(7));
      f->Step();
    }
    const double turns = -(f->bolt_turn_rad() - turn0) / (2.0 * M_PI);
    ASSERT_GT(turns, 0.99);
    EXPECT_NEAR((slide0 - f->bolt_slide_m()) / turns, pitch, 0.01 * pitch);
  }
}

TEST(PhysicsThread, AnAxialPushWithoutTorqueMovesTheBoltLessThanTenMicrometres) {
  for (double force : {-10.0, 10.0}) {  // into the hole, then out of it
    auto w = BuildAtStart(Bench{});
    ASSERT_TRUE(w);
    Hold(*w, GripperCommand::kOpen, 100);
    const double slide0 = w->bolt_slide_m();
    double worst = 0.0;
    for (int i = 0; i < 1000; ++i) {
      w->ApplyBoltForce(force);
      w->SetJointTargets(ThreadStart(), Eigen::VectorXd::Zero(7));
      w->Step();
      worst = std::max(worst, std::abs(w->bolt_slide_m() - slide0));
    }
    EXPECT_LT(worst, 1e-5) << "push " << force << " N";
  }
}

TEST(PhysicsThread, NothingPassesTheSeatAndTheSeatedBoltTurnsOnlyAboveTheSeatingTorque) {
  Bench s;
  s.seating_nm = 0.5;
  auto w = BuildAtStart(s);
  ASSERT_TRUE(w);
  Hold(*w, GripperCommand::kOpen, 100);
  const double seat = w->bolt_seat_slide_m();
  // Driven in far harder than the thread's friction: it runs to the seat and stops there.
  double lowest = 0.0;
  for (int i = 0; i < 20000 && !w->bolt_seated(); ++i) {
    w->ApplyBoltTorque(-0.1);
    w->SetJointTargets(ThreadStart(), Eigen::VectorXd::Zero(7));
    w->Step();
    lowest = std::min(lowest, w->bolt_slide_m());
  }
  ASSERT_TRUE(w->bolt_seated());
  // The helix's closed form: the seat is reached after |seat| / pitch turns.
  EXPECT_NEAR(-w->bolt_turn_rad() / (2.0 * M_PI), -seat / s.pitch_m, 1e-6);
  auto load = [&](double torque, int steps) {
    const double turn0 = w->bolt_turn_rad();
    for (int i = 0; i < steps; ++i) {
      w->ApplyBoltTorque(torque);
      w->SetJointTargets(ThreadStart(), Eigen::VectorXd::Zero(7));
      w->Step();
      lowest = std::min(lowest, w->bolt_slide_m());
      EXPECT_NEAR(w->bolt_slide_m(), seat, 1e-9);
    }
    return -(w->bolt_turn_rad() - turn0) * 180.0 / M_PI;
  };
  EXPECT_LT(std::abs(load(-0.4, 1000)), 0.1) << "below the 0.5 N m seating torque the seated bolt holds";
  EXPECT_GT(load(-0.6, 200), 10.0) << "above it, it turns further (tightening) with the head on the plate";
  EXPECT_GE(lowest, seat - 1e-9);
}

TEST(PhysicsThread, GravityOnOrOffChangesNoContactFigure) {
  // Stated bounds: slip 0.05 deg, penetration 2 um, mean grip 0.1 N (measured differences: 0).
  Bench on, off;
  off.gravity.setZero();
  auto a = BuildAtStart(on), b = BuildAtStart(off);
  ASSERT_TRUE(a && b);
  const TurnResult ra = Turn(*a, 180.0, on.pitch_m), rb = Turn(*b, 180.0, off.pitch_m);
  EXPECT_NEAR(ra.tool_deg - ra.bolt_deg, rb.tool_deg - rb.bolt_deg, 0.05);
  EXPECT_NEAR(ra.max_penetration_m, rb.max_penetration_m, 2e-6);
  EXPECT_NEAR(ra.mean_grip_n, rb.mean_grip_n, 0.1);
  EXPECT_NEAR(ra.advance_m, rb.advance_m, 1e-6);
}

// The grip is the fingers' drive; a load on a pad from outside it is not grip. The fingers are one
// linkage (the second mimics the first), each closed by F: a free bolt pushed sideways by P into the
// first finger's pad is held while P < 2F, with pad forces F + P/2 and F - P/2 (the linkage's two
// equations: the pads' sum is 2F, their difference P); for P > 2F the drive yields, the linkage opens
// and the far pad lifts off. The reported grip is F in both, never more.
TEST(PhysicsThread, ABoltPushedIntoAPadLoadsItBeyondTheGripAndTheFingersYieldAboveTwiceTheGrip) {
  for (const double push_in_grips : {1.0, 3.0}) {
    Bench bench;
    bench.free_bolt = true;
    bench.gravity.setZero();
    auto w = BuildAtStart(bench);
    ASSERT_TRUE(w);
    Hold(*w, GripperCommand::kClose, 300);
    const double F = bench.grip_n, P = push_in_grips * F;
    // Finger 0 closes along the tool's +x: pushing the bolt along -x presses it into finger 0's pad.
    const Eigen::Vector3d push = -P * w->ToolFrame().linear().col(0);
    const double finger0 = w->finger_position_m();
    double pad0 = 0.0, pad1 = 0.0, overload = 0.0, max_grip = 0.0;
    const int steps = 400, averaged = 100;
    for (int i = 1; i <= steps; ++i) {
      w->ApplyFreeBoltForce(push);
      w->SetJointTargets(ThreadStart(), Eigen::VectorXd::Zero(7));
      const StepContacts c = w->Step();
      max_grip = std::max(max_grip, c.grip_force_n);
      if (i > steps - averaged) {
        pad0 += c.pad_force_n[0] / averaged;
        pad1 += c.pad_force_n[1] / averaged;
        overload += c.pad_overload_n / averaged;
      }
    }
    SCOPED_TRACE("push " + std::to_string(P) + " N, grip " + std::to_string(F) + " N");
    EXPECT_LE(max_grip, F);
    if (P < 2.0 * F) {
      EXPECT_NEAR(pad0, F + P / 2.0, 0.05 * F);
      EXPECT_NEAR(pad1, F - P / 2.0, 0.05 * F);
      EXPECT_NEAR(overload, P / 2.0, 0.05 * F);
      EXPECT_NEAR(w->finger_position_m(), finger0, 5e-5);
    } else {
      // The linkage opens (by up to the 1 mm between the shank and the plate's opening) and the far pad
      // is clear of the head.
      EXPECT_LT(w->finger_position_m(), finger0 - 5e-4);
      EXPECT_EQ(pad1, 0.0);
    }
  }
}

}  // namespace
}  // namespace srsplan::physics
