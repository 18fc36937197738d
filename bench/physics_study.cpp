#include "bench/physics_study.h"

#include <algorithm>
#include <cmath>

#include <time.h>

#include "ik/kinematics.h"

namespace srsplan::bench {
namespace {

using namespace srsplan::physics;

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

constexpr double kGripN = 40.0;
constexpr double kHeadRadiusM = 0.005;
constexpr double kRollRad = 270.0 * M_PI / 180.0;
constexpr double kRateRadS = 1.18;
constexpr double kRampS = 0.2;
constexpr int kWaypoints = 240;

// The screw task's start (URDF convention), joint 7 near its lower limit so that 270 deg fit.
Eigen::VectorXd StartJoints() {
  Eigen::VectorXd q(7);
  q << 0.527, -0.609, 0.0, 1.430, 0.0, -1.102, -2.9;
  return q;
}

Eigen::VectorXd SolvePose(const RobotModel& model, const Eigen::Isometry3d& X, Eigen::VectorXd q) {
  Jacobian J;
  for (int it = 0; it < 100; ++it) {
    const Eigen::Isometry3d F = ForwardKinematics(model, q);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = X.translation() - F.translation();
    const Eigen::AngleAxisd aa(X.linear() * F.linear().transpose());
    e.tail<3>() = aa.angle() * aa.axis();
    if (e.norm() < 1e-12) break;
    GeometricJacobian(model, q, &J);
    q += J.transpose() * (J * J.transpose() + 1e-9 * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(e);
  }
  return q;
}

struct Trial {
  double thread_nm{0.05};
  double friction{0.9};
  double descent_per_turn_m{0.001};
  bool grip{true};
  double bolt_torque_nm{0.0};
  double bolt_force_n{0.0};
  bool seated{false};
};

struct TrialOut {
  double tool_deg{0.0}, bolt_deg{0.0}, advance_m{0.0}, max_off_helix_m{0.0};
  int steps{0}, fallbacks{0};
  double cpu_s{0.0};
};

TrialOut RunTrial(const RobotModel& model, const RobotGeometry& geometry, const PartModel& gripper_part,
                  const PartModel& bolt_part, const StudyConfig& config, const Trial& trial) {
  WorldSpec spec;
  spec.robot = &model;
  spec.geometry = &geometry;
  spec.settings = config.settings;
  spec.settings.friction = trial.friction;
  GripperMount g;
  g.part = gripper_part;
  g.grip_force_n = kGripN;
  spec.gripper = g;
  BoltMount b = config.thread;
  b.part = bolt_part;
  b.pitch_m = 0.001;
  b.friction_torque_nm = trial.thread_nm;
  b.seating_torque_nm = 10.0;
  const Eigen::VectorXd q0 = StartJoints();
  const Eigen::Isometry3d X_TC = g.part.links[static_cast<std::size_t>(g.part.LinkIndex(g.tcp_link))].X_PL;
  b.X_WH = HoleFrameUnderTool(b.part, ForwardKinematics(model, q0) * X_TC);
  spec.bolt = b;
  TrialOut out;
  auto built = PhysicsWorld::Build(spec);
  if (!built.world) return out;
  PhysicsWorld& w = *built.world;
  const double dt = spec.settings.time_step_s;
  const double k = b.pitch_m / (2.0 * M_PI);
  w.ResetRobot(q0, 0.0);
  if (trial.seated) w.ResetBolt(w.bolt_seat_slide_m() / k);
  w.CommandGripper(trial.grip ? GripperCommand::kClose : GripperCommand::kOpen);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(7);
  auto step = [&] {
    const double start = ThreadCpuSeconds();
    w.Step();
    out.cpu_s += ThreadCpuSeconds() - start;
    ++out.steps;
    if (!w.bolt_seated()) out.max_off_helix_m = std::max(out.max_off_helix_m, std::abs(w.bolt_slide_m() - k * w.bolt_turn_rad()));
  };
  for (int i = 0; i < static_cast<int>(std::lround(1.0 / dt)); ++i) {
    w.SetJointTargets(q0, zero);
    step();
  }
  const double slide0 = w.bolt_slide_m(), turn0 = w.bolt_turn_rad();
  const Eigen::Vector3d x0 = w.ToolFrame().linear().col(0);
  if (!trial.grip) {
    for (int i = 0; i < static_cast<int>(std::lround(1.0 / dt)); ++i) {
      w.ApplyBoltTorque(trial.bolt_torque_nm);
      w.ApplyBoltForce(trial.bolt_force_n);
      w.SetJointTargets(q0, zero);
      step();
    }
  } else {
    const double descent = trial.descent_per_turn_m * kRollRad / (2.0 * M_PI);
    const Eigen::Isometry3d X0 = ForwardKinematics(model, q0);
    std::vector<Eigen::VectorXd> wp{q0};
    for (int i = 1; i <= kWaypoints; ++i) {
      const double u = static_cast<double>(i) / kWaypoints;
      Eigen::Isometry3d X = X0 * Eigen::AngleAxisd(u * kRollRad, Eigen::Vector3d::UnitZ());
      X.translation() += X0.linear().col(2) * (u * descent);
      wp.push_back(SolvePose(model, X, wp.back()));
    }
    // A trapezoidal roll: ramps of kRampS at each end, kRateRadS between.
    const double T = kRollRad / kRateRadS + kRampS;
    const double v = 1.0 / (T - kRampS);
    auto fraction = [&](double t) {
      if (t >= T) return std::make_pair(1.0, 0.0);
      if (t < kRampS) return std::make_pair(0.5 * v * t * t / kRampS, v * t / kRampS);
      if (t > T - kRampS) return std::make_pair(1.0 - 0.5 * v * (T - t) * (T - t) / kRampS, v * (T - t) / kRampS);
      return std::make_pair(0.5 * v * kRampS + v * (t - kRampS), v);
    };
    const int steps = static_cast<int>(std::ceil(T / dt)) + static_cast<int>(std::lround(0.2 / dt));
    for (int i = 1; i <= steps; ++i) {
      const auto [u, du] = fraction(i * dt);
      const double s = u * kWaypoints;
      const int seg = std::min(kWaypoints - 1, static_cast<int>(s));
      const Eigen::VectorXd& a = wp[static_cast<std::size_t>(seg)];
      const Eigen::VectorXd& c = wp[static_cast<std::size_t>(seg + 1)];
      w.SetJointTargets(a + (s - seg) * (c - a), Eigen::VectorXd((c - a) * kWaypoints * du));
      step();
    }
  }
  const Eigen::Vector3d x1 = w.ToolFrame().linear().col(0), z = w.ToolFrame().linear().col(2);
  out.tool_deg = std::atan2(x0.cross(x1).dot(z), x0.dot(x1)) * 180.0 / M_PI;
  if (trial.grip && out.tool_deg < 0.0) out.tool_deg += 360.0;
  out.bolt_deg = -(w.bolt_turn_rad() - turn0) * 180.0 / M_PI;
  out.advance_m = slide0 - w.bolt_slide_m();
  out.fallbacks = w.mlcp_fallbacks();
  return out;
}

}  // namespace

StudyFigures RunStudy(const RobotModel& model, const RobotGeometry& geometry, const PartModel& gripper,
                      const PartModel& bolt, const StudyConfig& config) {
  StudyFigures f;
  const double capacity = 2.0 * 0.81 * kGripN * kHeadRadiusM;
  double cpu = 0.0;
  int turn_steps = 0;
  auto run = [&](const Trial& t, bool timed) {
    const TrialOut o = RunTrial(model, geometry, gripper, bolt, config, t);
    f.max_off_helix_mm = std::max(f.max_off_helix_mm, 1e3 * o.max_off_helix_m);
    f.mlcp_fallbacks += o.fallbacks;
    f.steps += o.steps;
    if (timed) {
      cpu += o.cpu_s;
      turn_steps += o.steps;
    }
    return o;
  };
  Trial below;
  below.thread_nm = 0.85 * capacity;
  TrialOut o = run(below, true);
  f.slip_deg_below = o.tool_deg - o.bolt_deg;
  Trial above;
  above.thread_nm = 1.15 * capacity;
  o = run(above, true);
  f.slip_deg_above = o.tool_deg - o.bolt_deg;
  Trial mu0;
  mu0.friction = 0.0;
  o = run(mu0, false);
  f.mu0_turn_deg = o.bolt_deg;
  Trial mismatch;
  mismatch.descent_per_turn_m = 0.002;
  o = run(mismatch, false);
  f.mismatch_advance_error_pct = o.bolt_deg != 0.0 ? 100.0 * (o.advance_m / (0.001 * o.bolt_deg / 360.0) - 1.0) : 0.0;
  Trial push;
  push.grip = false;
  push.bolt_force_n = -10.0;
  o = run(push, false);
  f.push_mm = 1e3 * o.advance_m;
  Trial seat;
  seat.grip = false;
  seat.seated = true;
  seat.bolt_torque_nm = -0.4;
  o = run(seat, false);
  f.seated_turn_deg = o.bolt_deg;
  f.us_per_step = turn_steps > 0 ? 1e6 * cpu / turn_steps : 0.0;
  return f;
}

std::vector<StudyConfig> StudyConfigs() {
  std::vector<StudyConfig> out;
  PhysicsSettings si;
  si.solver = SolverKind::kSequentialImpulse;
  BoltMount thread;
  auto add = [&](const char* label, PhysicsSettings s, BoltMount b) { out.push_back({label, s, b}); };
  {
    PhysicsSettings landed = si;
    landed.fresh_contacts = false;
    landed.bullet_gear_constraint = true;
    landed.global_cfm = 0.0;
    BoltMount b = thread;
    b.project_helix = false;
    add("landed world (SI 100 it, kept contacts)", landed, b);
  }
  {
    PhysicsSettings s = si;
    s.global_cfm = 0.0;
    BoltMount b = thread;
    b.project_helix = false;
    add("SI + fresh contacts", s, b);
    b.project_helix = true;
    add("SI + fresh contacts + helix projection", s, b);
    si = s;  // the SI base of the rows below
  }
  {
    BoltMount b = thread;
    b.thread_friction = ThreadFriction::kExplicit;
    add("SI + explicit Coulomb torque (w0 0.05)", si, b);
  }
  for (double a : {1e-5, 1e-4}) {
    BoltMount b = thread;
    b.turn_armature_kg_m2 = a;
    add(a < 5e-5 ? "SI + turn armature 1e-5 kg m2" : "SI + turn armature 1e-4 kg m2", si, b);
  }
  {
    BoltMount b = thread;
    b.slide_armature_kg = 0.1;
    add("SI + slide armature 0.1 kg", si, b);
  }
  {
    PhysicsSettings s = si;
    s.residual_threshold = 1e-9;
    add("SI + residual threshold 1e-9", s, thread);
    s = si;
    s.split_impulse = false;
    add("SI + split impulse off", s, thread);
    s = si;
    s.non_contact_inner_iterations = 10;
    add("SI + 10 passes over joint rows", s, thread);
    s = si;
    s.solver_iterations = 1000;
    add("SI, 1000 iterations", s, thread);
    s = si;
    s.time_step_s = 2.5e-4;
    add("SI, 0.25 ms step (whole world)", s, thread);
  }
  {
    BoltMount b = thread;
    b.turn_armature_kg_m2 = 1e-5;
    PhysicsSettings s = si;
    s.solver_iterations = 20;
    add("SI + turn armature 1e-5, 20 iterations", s, b);
  }
  PhysicsSettings shipped;  // the shipped settings (sequential impulse, fresh contacts, CFM 1e-8)
  {
    PhysicsSettings s = shipped;
    s.bullet_gear_constraint = true;
    add("shipped, Bullet's gear constraint", s, thread);
    s = shipped;
    s.global_cfm = 0.0;
    add("shipped, CFM 0", s, thread);
    s.global_cfm = 1e-6;
    add("shipped, CFM 1e-6", s, thread);
    add("shipped (CFM 1e-8)", shipped, thread);
    s = shipped;
    s.fresh_contacts = false;
    add("shipped, kept contacts", s, thread);
    BoltMount b = thread;
    b.project_helix = false;
    add("shipped, no helix projection", shipped, b);
    s = shipped;
    s.solver = SolverKind::kMlcpDantzig;
    add("shipped, MLCP (Dantzig)", s, thread);
  }
  return out;
}

}  // namespace srsplan::bench
