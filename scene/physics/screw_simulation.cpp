#include "scene/physics/screw_simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include <time.h>

#include "ik/kinematics.h"

namespace srsplan::physics {

const char* to_string(ScrewPhase phase) {
  switch (phase) {
    case ScrewPhase::kApproach: return "approach";
    case ScrewPhase::kClose: return "close";
    case ScrewPhase::kStroke: return "stroke";
    case ScrewPhase::kOpen: return "open";
    case ScrewPhase::kReset: return "reset";
  }
  return "?";
}

const char* to_string(ScrewSimulationStatus status) {
  switch (status) {
    case ScrewSimulationStatus::kOk: return "ok";
    case ScrewSimulationStatus::kWorldInvalid: return "world_invalid";
    case ScrewSimulationStatus::kTrajectoryInvalid: return "trajectory_invalid";
    case ScrewSimulationStatus::kApproachUnreachable: return "approach_unreachable";
  }
  return "?";
}

namespace {

// CPU time of the calling thread (s): the step cost without the time other processes take the core.
double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double Wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// One piece of the timeline: a straight joint-space move (or a hold when q_from == q_to).
struct Segment {
  double begin_s{0.0};
  double duration_s{0.0};
  Eigen::VectorXd q_from, q_to;
  ScrewPhase phase{ScrewPhase::kApproach};
  int stroke{0};
};

// Time for a straight joint move with every joint within speed_fraction of its velocity limit.
double MoveTime(const RobotModel& model, const Eigen::VectorXd& a, const Eigen::VectorXd& b, double fraction,
                double min_s) {
  double t = min_s;
  for (int i = 0; i < model.num_joints(); ++i) {
    const double v = model.joint(i).velocity_rad_s > 0.0 ? model.joint(i).velocity_rad_s : 1.0;
    t = std::max(t, std::abs(b[i] - a[i]) / (fraction * v));
  }
  return t;
}

// Damped least squares on the tip pose from q (deterministic, fixed iteration cap).
bool SolveLifted(const RobotModel& model, const Eigen::Isometry3d& X_target, Eigen::VectorXd* q) {
  Jacobian J;
  for (int it = 0; it < 200; ++it) {
    const Eigen::Isometry3d X = ForwardKinematics(model, *q);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = X_target.translation() - X.translation();
    const Eigen::AngleAxisd aa(X_target.linear() * X.linear().transpose());
    e.tail<3>() = aa.angle() * aa.axis();
    if (e.norm() < 1e-10) return model.WithinLimits(*q);
    GeometricJacobian(model, *q, &J);
    const Eigen::Matrix<double, 6, 6> A = J * J.transpose() + 1e-6 * Eigen::Matrix<double, 6, 6>::Identity();
    *q += J.transpose() * A.ldlt().solve(e);
  }
  return false;
}

}  // namespace

ScrewSimulationResult SimulateScrewTask(const ScrewSimulationInput& input) {
  ScrewSimulationResult result;
  const ScrewSimulationOptions& opt = input.options;
  const RobotModel& model = *input.world.robot;
  const int n = model.num_joints();
  const int expected = input.strokes * input.screw_points + (input.strokes - 1) * input.reset_points;
  if (input.strokes < 1 || input.screw_points < 2 || static_cast<int>(input.q.size()) != expected ||
      input.q_start.size() != n || !input.world.bolt || !input.world.gripper) {
    result.status = ScrewSimulationStatus::kTrajectoryInvalid;
    result.message = "the trajectory has " + std::to_string(input.q.size()) + " points, the screw task " +
                     std::to_string(expected) + " (or no gripper or bolt is given)";
    return result;
  }
  for (const auto& q : input.q) {
    if (q.size() != n || !q.allFinite()) {
      result.status = ScrewSimulationStatus::kTrajectoryInvalid;
      result.message = "a trajectory point is not a finite " + std::to_string(n) + "-joint vector";
      return result;
    }
  }

  // The tool centre in the flange frame, from the gripper's URDF.
  const PartModel& gripper = input.world.gripper->part;
  Eigen::Isometry3d X_TC = input.world.gripper->X_TG;
  const int tcp = gripper.LinkIndex(input.world.gripper->tcp_link);
  if (tcp >= 0) X_TC = X_TC * gripper.links[static_cast<std::size_t>(tcp)].X_PL;

  WorldSpec spec = input.world;
  spec.bolt->X_WH = HoleFrameUnderTool(spec.bolt->part, ForwardKinematics(model, input.q_start) * X_TC);
  result.X_WH = spec.bolt->X_WH;
  result.pitch_m = spec.bolt->pitch_m;
  auto built = PhysicsWorld::Build(spec);
  if (built.status != BuildStatus::kOk) {
    result.status = ScrewSimulationStatus::kWorldInvalid;
    result.message = built.message;
    return result;
  }
  PhysicsWorld& world = *built.world;
  const double dt = spec.settings.time_step_s;
  const Eigen::Matrix3d R_HW = spec.bolt->X_WH.linear().transpose();

  // Approach: the grip pose of the first point lifted along world +z.
  Eigen::VectorXd q_above = input.q.front();
  Eigen::Isometry3d X_above = ForwardKinematics(model, input.q.front());
  X_above.translation().z() += opt.approach_lift_m;
  if (!SolveLifted(model, X_above, &q_above)) {
    result.status = ScrewSimulationStatus::kApproachUnreachable;
    result.message = "no joints within the limits put the tool " + std::to_string(opt.approach_lift_m) +
                     " m above the bolt (approach_lift_m)";
    return result;
  }

  std::vector<Segment> timeline;
  double t = 0.0;
  auto add = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, double duration, ScrewPhase phase, int stroke) {
    timeline.push_back({t, duration, a, b, phase, stroke});
    t += duration;
  };
  auto move = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, ScrewPhase phase, int stroke) {
    add(a, b, MoveTime(model, a, b, opt.speed_fraction, dt), phase, stroke);
  };
  // The time the reference first reaches each path point (a move ends there or starts there first).
  result.point_time_s.assign(input.q.size(), -1.0);
  auto reached = [&](int k) {
    double& slot = result.point_time_s[static_cast<std::size_t>(k)];
    if (slot < 0.0) slot = t;
  };
  move(q_above, input.q.front(), ScrewPhase::kApproach, 0);
  add(input.q.front(), input.q.front(), opt.settle_time_s, ScrewPhase::kApproach, 0);
  for (int s = 0; s < input.strokes; ++s) {
    const int first = s * (input.screw_points + input.reset_points);
    const int last = first + input.screw_points - 1;
    const auto& q0 = input.q[static_cast<std::size_t>(first)];
    add(q0, q0, opt.close_time_s, ScrewPhase::kClose, s);
    reached(first);
    for (int k = first; k < last; ++k) {
      move(input.q[static_cast<std::size_t>(k)], input.q[static_cast<std::size_t>(k + 1)], ScrewPhase::kStroke, s);
      reached(k + 1);
    }
    const auto& q1 = input.q[static_cast<std::size_t>(last)];
    add(q1, q1, opt.open_time_s, ScrewPhase::kOpen, s);
    if (s + 1 < input.strokes) {
      for (int k = last; k < last + input.reset_points + 1; ++k) {
        move(input.q[static_cast<std::size_t>(k)], input.q[static_cast<std::size_t>(k + 1)], ScrewPhase::kReset, s);
        reached(k + 1);
      }
    }
  }
  const double total_s = t;

  world.ResetRobot(q_above, 0.0);
  world.CommandGripper(GripperCommand::kOpen);
  const double slide0 = world.bolt_slide_m();
  const double roll_to_depth = spec.bolt->pitch_m / (2.0 * M_PI);
  result.commanded_depth_m = roll_to_depth * input.strokes * std::abs(input.roll_per_stroke_rad);
  result.slip_deg_per_stroke.assign(static_cast<std::size_t>(input.strokes), 0.0);

  // Roll of a tool frame about the hole's axis, seen as a rotation about the tool's z (into the hole).
  auto tool_angle = [&](const Eigen::Matrix3d& R_WT) {
    const Eigen::Vector3d x = R_HW * R_WT.col(0);
    return -std::atan2(x.y(), x.x());
  };
  double ref_prev = tool_angle((ForwardKinematics(model, q_above) * X_TC).linear());
  double act_prev = tool_angle(world.ToolFrame().linear());
  double ref_roll = 0.0, act_roll = 0.0;
  double stroke_act0 = 0.0, stroke_bolt0 = 0.0;
  ScrewPhase prev_phase = ScrewPhase::kApproach;
  std::map<std::pair<std::string, std::string>, std::size_t> open_contacts;

  std::size_t seg = 0;
  const int steps = static_cast<int>(std::ceil(total_s / dt - 1e-9));
  Eigen::VectorXd q_ref(n), qd_ref(n);
  double wall = 0.0, cpu = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const double time = k * dt;
    while (seg + 1 < timeline.size() && time > timeline[seg].begin_s + timeline[seg].duration_s) ++seg;
    const Segment& sg = timeline[seg];
    const double u = std::clamp((time - sg.begin_s) / sg.duration_s, 0.0, 1.0);
    q_ref = sg.q_from + u * (sg.q_to - sg.q_from);
    qd_ref = (u < 1.0) ? Eigen::VectorXd((sg.q_to - sg.q_from) / sg.duration_s) : Eigen::VectorXd::Zero(n);
    world.SetJointTargets(q_ref, qd_ref);
    const bool closed = sg.phase == ScrewPhase::kClose || sg.phase == ScrewPhase::kStroke;
    world.CommandGripper(closed ? GripperCommand::kClose : GripperCommand::kOpen);

    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = ThreadCpuSeconds();
    const StepContacts contacts = world.Step();
    cpu += ThreadCpuSeconds() - cpu_start;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    // Rolls, unwrapped step by step; the commanded depth follows the reference roll in strokes.
    const double ref_angle = tool_angle((ForwardKinematics(model, q_ref) * X_TC).linear());
    const double act_angle = tool_angle(world.ToolFrame().linear());
    const double d_ref = Wrap(ref_angle - ref_prev);
    act_roll += Wrap(act_angle - act_prev);
    ref_prev = ref_angle;
    act_prev = act_angle;
    if (sg.phase == ScrewPhase::kStroke) ref_roll += d_ref;
    const double bolt_roll = -world.bolt_turn_rad();  // about the tool's z, the hole's -z
    if (sg.phase == ScrewPhase::kStroke && prev_phase != ScrewPhase::kStroke) {
      stroke_act0 = act_roll;
      stroke_bolt0 = bolt_roll;
    }
    prev_phase = sg.phase;
    double slip_deg = 0.0;
    if (sg.phase == ScrewPhase::kStroke) {
      slip_deg = ((act_roll - stroke_act0) - (bolt_roll - stroke_bolt0)) * 180.0 / M_PI;
      double& worst = result.slip_deg_per_stroke[static_cast<std::size_t>(sg.stroke)];
      worst = std::max(worst, std::abs(slip_deg));
    }
    const Eigen::VectorXd q_act = world.joint_positions();
    const double tracking = (q_act - q_ref).cwiseAbs().maxCoeff();
    result.max_tracking_error_rad = std::max(result.max_tracking_error_rad, tracking);
    result.max_penetration_m = std::max(result.max_penetration_m, contacts.max_penetration_m);
    result.max_contact_force_n = std::max(result.max_contact_force_n, contacts.max_contact_force_n);
    result.max_grip_force_n = std::max(result.max_grip_force_n, contacts.grip_force_n);

    for (const auto& c : contacts.robot_scene) {
      const auto key = std::make_pair(c.robot_link, c.obstacle);
      auto it = open_contacts.find(key);
      if (it == open_contacts.end() || result.robot_scene_contacts[it->second].end_s < time - 1.5 * dt) {
        result.robot_scene_contacts.push_back({c.robot_link, c.obstacle, time, time, 0.0, 0.0});
        open_contacts[key] = result.robot_scene_contacts.size() - 1;
        it = open_contacts.find(key);
      }
      ContactInterval& interval = result.robot_scene_contacts[it->second];
      interval.end_s = time;
      interval.max_depth_m = std::max(interval.max_depth_m, c.depth_m);
      interval.max_force_n = std::max(interval.max_force_n, c.force_n);
    }

    if (k % std::max(1, opt.sample_every_steps) == 0 || k == steps) {
      ScrewSample sample;
      sample.time_s = time;
      sample.phase = sg.phase;
      sample.stroke = sg.stroke;
      sample.depth_m = slide0 - world.bolt_slide_m();
      sample.commanded_depth_m = roll_to_depth * ref_roll;
      sample.slip_deg = slip_deg;
      sample.tracking_error_rad = tracking;
      sample.grip_force_n = contacts.grip_force_n;
      sample.finger_m = world.finger_position_m();
      result.samples.push_back(sample);
    }
  }
  for (double s : result.slip_deg_per_stroke) result.max_slip_deg_per_stroke = std::max(result.max_slip_deg_per_stroke, s);
  result.depth_m = slide0 - world.bolt_slide_m();
  result.steps = steps;
  result.mlcp_fallbacks = world.mlcp_fallbacks();
  result.simulated_s = steps * dt;
  result.wall_s = wall;
  result.cpu_s = cpu;
  result.us_per_step = steps > 0 ? 1e6 * cpu / steps : 0.0;
  result.real_time_factor = cpu > 0.0 ? result.simulated_s / cpu : 0.0;
  result.wall_real_time_factor = wall > 0.0 ? result.simulated_s / wall : 0.0;
  return result;
}

}  // namespace srsplan::physics
