#include "planner/screw_sequence.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include <time.h>

#include "ik/kinematics.h"

namespace srsplan::planner {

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

const char* to_string(BoltState state) {
  switch (state) {
    case BoltState::kThreaded: return "threaded";
    case BoltState::kSeated: return "seated";
    case BoltState::kOffHelix: return "off_helix";
    case BoltState::kPastSeat: return "past_seat";
  }
  return "?";
}

const char* to_string(ScrewSimulationStatus status) {
  switch (status) {
    case ScrewSimulationStatus::kOk: return "ok";
    case ScrewSimulationStatus::kWorldInvalid: return "world_invalid";
    case ScrewSimulationStatus::kTrajectoryInvalid: return "trajectory_invalid";
    case ScrewSimulationStatus::kApproachUnreachable: return "approach_unreachable";
    case ScrewSimulationStatus::kGripNotEstablished: return "grip_not_established";
    case ScrewSimulationStatus::kGripperDidNotOpen: return "gripper_did_not_open";
    case ScrewSimulationStatus::kImpossibleState: return "impossible_state";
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

std::string Seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", t);
  return buf;
}

// One piece of the sequence: a straight joint move over `steps` steps (reaching path point
// `reaches`, or -1), or a hold at q_from that ends on an event of the world (or its timeout).
struct Segment {
  enum class Kind { kMove, kHold, kWaitGrip, kWaitOpen };
  Kind kind{Kind::kMove};
  ScrewPhase phase{ScrewPhase::kApproach};
  int stroke{0};
  Eigen::VectorXd q_from, q_to;
  int steps{1};
  int reaches{-1};
};

// Time for a straight joint move with every joint within speed_fraction of its velocity limit.
double MoveTime(const RobotModel& model, const Eigen::VectorXd& a, const Eigen::VectorXd& b, double fraction) {
  double t = 0.0;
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
  const physics::PartModel& gripper = input.world.gripper->part;
  Eigen::Isometry3d X_TC = input.world.gripper->X_TG;
  const int tcp = gripper.LinkIndex(input.world.gripper->tcp_link);
  if (tcp >= 0) X_TC = X_TC * gripper.links[static_cast<std::size_t>(tcp)].X_PL;

  physics::WorldSpec spec = input.world;
  spec.bolt->X_WH = physics::HoleFrameUnderTool(spec.bolt->part, ForwardKinematics(model, input.q_start) * X_TC);
  result.X_WH = spec.bolt->X_WH;
  result.pitch_m = spec.bolt->pitch_m;
  auto built = physics::PhysicsWorld::Build(spec);
  if (built.status != physics::BuildStatus::kOk) {
    result.status = ScrewSimulationStatus::kWorldInvalid;
    result.message = built.message;
    return result;
  }
  physics::PhysicsWorld& world = *built.world;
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

  // The sequence. Moves are timed in whole steps; holds end on the world's events.
  std::vector<Segment> sequence;
  auto steps_of = [&](double seconds) { return std::max(1, static_cast<int>(std::ceil(seconds / dt - 1e-9))); };
  auto move = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, ScrewPhase phase, int stroke, int reaches) {
    sequence.push_back({Segment::Kind::kMove, phase, stroke, a, b, steps_of(MoveTime(model, a, b, opt.speed_fraction)), reaches});
  };
  auto hold = [&](Segment::Kind kind, const Eigen::VectorXd& q, ScrewPhase phase, int stroke, double seconds) {
    sequence.push_back({kind, phase, stroke, q, q, steps_of(seconds), -1});
  };
  move(q_above, input.q.front(), ScrewPhase::kApproach, 0, 0);
  hold(Segment::Kind::kHold, input.q.front(), ScrewPhase::kApproach, 0, opt.settle_time_s);
  for (int s = 0; s < input.strokes; ++s) {
    const int first = s * (input.screw_points + input.reset_points);
    const int last = first + input.screw_points - 1;
    hold(Segment::Kind::kWaitGrip, input.q[static_cast<std::size_t>(first)], ScrewPhase::kClose, s, opt.close_timeout_s);
    for (int k = first; k < last; ++k) {
      move(input.q[static_cast<std::size_t>(k)], input.q[static_cast<std::size_t>(k + 1)], ScrewPhase::kStroke, s, k + 1);
    }
    hold(Segment::Kind::kWaitOpen, input.q[static_cast<std::size_t>(last)], ScrewPhase::kOpen, s, opt.open_timeout_s);
    if (s + 1 < input.strokes) {
      for (int k = last; k < last + input.reset_points + 1; ++k) {
        move(input.q[static_cast<std::size_t>(k)], input.q[static_cast<std::size_t>(k + 1)], ScrewPhase::kReset, s, k + 1);
      }
    }
  }

  world.ResetRobot(q_above, world.finger_open_position_m());
  world.CommandGripper(physics::GripperCommand::kOpen);
  const double slide0 = world.bolt_slide_m();
  const double helix_k = spec.bolt->pitch_m / (2.0 * M_PI);
  const double seat = world.bolt_seat_slide_m();
  const double grip_n = spec.gripper->grip_force_n;
  result.commanded_depth_m = helix_k * input.strokes * std::abs(input.roll_per_stroke_rad);
  result.slip_deg_per_stroke.assign(static_cast<std::size_t>(input.strokes), 0.0);
  result.point_time_s.assign(input.q.size(), -1.0);

  // Roll of a tool frame about the hole's axis, seen as a rotation about the tool's z (into the hole).
  auto tool_angle = [&](const Eigen::Matrix3d& R_WT) {
    const Eigen::Vector3d x = R_HW * R_WT.col(0);
    return -std::atan2(x.y(), x.x());
  };
  double ref_prev = tool_angle((ForwardKinematics(model, q_above) * X_TC).linear());
  double act_prev = tool_angle(world.ToolFrame().linear());
  double ref_roll = 0.0, act_roll = 0.0;
  double stroke_act0 = 0.0, stroke_bolt0 = 0.0;
  double turn_prev = world.bolt_turn_rad();
  ScrewPhase prev_phase = ScrewPhase::kApproach;
  std::map<std::pair<std::string, std::string>, std::size_t> open_contacts;
  std::string state_message;

  Eigen::VectorXd q_ref(n), qd_ref(n);
  double wall = 0.0, cpu = 0.0;
  double grip_sum = 0.0;
  double pad_sum = 0.0;
  int grip_count = 0;
  int k = 0;
  for (std::size_t si = 0; si < sequence.size() && result.status == ScrewSimulationStatus::kOk; ++si) {
    const Segment& sg = sequence[si];
    const bool wait = sg.kind == Segment::Kind::kWaitGrip || sg.kind == Segment::Kind::kWaitOpen;
    const bool closed = sg.phase == ScrewPhase::kClose || sg.phase == ScrewPhase::kStroke;
    world.CommandGripper(closed ? physics::GripperCommand::kClose : physics::GripperCommand::kOpen);
    if (sg.phase == ScrewPhase::kStroke && prev_phase != ScrewPhase::kStroke) result.stroke_start_s.push_back(k * dt);
    if (sg.phase == ScrewPhase::kReset && prev_phase != ScrewPhase::kReset) result.reset_start_s.push_back(k * dt);
    int in_a_row = 0;
    bool done = false;
    for (int j = 1; j <= sg.steps && !done; ++j) {
      ++k;
      const double time = k * dt;
      const double u = static_cast<double>(j) / sg.steps;
      q_ref = sg.q_from + u * (sg.q_to - sg.q_from);
      qd_ref = (sg.q_to - sg.q_from) / (sg.steps * dt);
      world.SetJointTargets(q_ref, qd_ref);

      const auto start = std::chrono::steady_clock::now();
      const double cpu_start = ThreadCpuSeconds();
      const physics::StepContacts contacts = world.Step();
      cpu += ThreadCpuSeconds() - cpu_start;
      wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

      // The events that end a hold.
      if (sg.kind == Segment::Kind::kWaitGrip) {
        const bool pressing = contacts.pad_gap_m[0] <= kPadTouchTolerance_m && contacts.pad_gap_m[1] <= kPadTouchTolerance_m &&
                              0.5 * (contacts.pad_force_n[0] + contacts.pad_force_n[1]) >= kGripEstablishedFraction * grip_n;
        in_a_row = pressing ? in_a_row + 1 : 0;
        done = in_a_row >= kGripHoldSteps;
      } else if (sg.kind == Segment::Kind::kWaitOpen) {
        const bool open = std::abs(world.finger_position_m() - world.finger_open_position_m()) <= kFingerOpenTolerance_m &&
                          contacts.pad_force_n[0] == 0.0 && contacts.pad_force_n[1] == 0.0;
        in_a_row = open ? in_a_row + 1 : 0;
        done = in_a_row >= kGripHoldSteps;
      }
      if (j == sg.steps && sg.reaches >= 0) {
        double& slot = result.point_time_s[static_cast<std::size_t>(sg.reaches)];
        if (slot < 0.0) slot = time;
      }

      // Rolls, unwrapped step by step; the commanded depth follows the reference roll in strokes.
      const double ref_angle = tool_angle((ForwardKinematics(model, q_ref) * X_TC).linear());
      const double act_angle = tool_angle(world.ToolFrame().linear());
      const double d_ref = Wrap(ref_angle - ref_prev);
      act_roll += Wrap(act_angle - act_prev);
      ref_prev = ref_angle;
      act_prev = act_angle;
      if (sg.phase == ScrewPhase::kStroke) ref_roll += d_ref;
      const double turn = world.bolt_turn_rad();
      const double bolt_roll = -turn;  // about the tool's z, the hole's -z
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

      // The bolt against its thread: on the helix above the seat, on the seat, nothing else.
      const double slide = world.bolt_slide_m();
      const bool seated = world.bolt_seated();
      BoltState state = seated ? BoltState::kSeated : BoltState::kThreaded;
      if (slide < seat - kHelixTolerance_m) {
        state = BoltState::kPastSeat;
      } else if (!seated && std::abs(slide - helix_k * turn) > kHelixTolerance_m) {
        state = BoltState::kOffHelix;
      }
      if (state == BoltState::kOffHelix || state == BoltState::kPastSeat) {
        if (state_message.empty()) {
          char buf[160];
          std::snprintf(buf, sizeof buf, "the bolt is %s at %.3f s (%s, stroke %d): slide %.6f m, helix %.6f m, seat %.6f m",
                        to_string(state), time, to_string(sg.phase), sg.stroke + 1, slide, helix_k * turn, seat);
          state_message = buf;
        }
      }
      if (seated) {
        if (!result.seated) result.seated_at_s = time;
        result.seated = true;
        result.turn_while_seated_deg += std::abs(turn - turn_prev) * 180.0 / M_PI;
      }
      turn_prev = turn;

      const Eigen::VectorXd q_act = world.joint_positions();
      const double tracking = (q_act - q_ref).cwiseAbs().maxCoeff();
      result.max_tracking_error_rad = std::max(result.max_tracking_error_rad, tracking);
      result.max_penetration_m = std::max(result.max_penetration_m, contacts.max_penetration_m);
      result.max_contact_force_n = std::max(result.max_contact_force_n, contacts.max_contact_force_n);
      grip_sum += contacts.grip_force_n;
      pad_sum += std::max(contacts.pad_force_n[0], contacts.pad_force_n[1]);
      ++grip_count;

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

      const bool last_step = si + 1 == sequence.size() && (j == sg.steps || done);
      if (k % std::max(1, opt.sample_every_steps) == 0 || last_step) {
        ScrewSample sample;
        sample.time_s = time;
        sample.phase = sg.phase;
        sample.stroke = sg.stroke;
        sample.depth_m = slide0 - slide;
        sample.commanded_depth_m = helix_k * ref_roll;
        sample.slip_deg = slip_deg;
        sample.tracking_error_rad = tracking;
        sample.grip_force_n = grip_sum / std::max(1, grip_count);
        sample.pad_force_n = pad_sum / std::max(1, grip_count);
        sample.finger_m = world.finger_position_m();
        sample.bolt_state = state;
        result.max_grip_force_n = std::max(result.max_grip_force_n, sample.grip_force_n);
        result.max_pad_force_n = std::max(result.max_pad_force_n, sample.pad_force_n);
        result.max_pad_overload_n = std::max(result.max_pad_overload_n, sample.pad_force_n - grip_n);
        result.samples.push_back(sample);
        grip_sum = 0.0;
        pad_sum = 0.0;
        grip_count = 0;
      }
    }
    if (wait && !done) {
      char buf[200];
      if (sg.kind == Segment::Kind::kWaitGrip) {
        result.status = ScrewSimulationStatus::kGripNotEstablished;
        std::snprintf(buf, sizeof buf,
                      "stroke %d: the pads did not both touch the head and press it with %.0f %% of the grip force (%g N) "
                      "within %s (close_timeout_s)",
                      sg.stroke + 1, 100.0 * kGripEstablishedFraction, grip_n, Seconds(opt.close_timeout_s).c_str());
      } else {
        result.status = ScrewSimulationStatus::kGripperDidNotOpen;
        std::snprintf(buf, sizeof buf, "stroke %d: the fingers were not open and clear of the head within %s (open_timeout_s)",
                      sg.stroke + 1, Seconds(opt.open_timeout_s).c_str());
      }
      result.message = buf;
    }
  }
  if (result.status == ScrewSimulationStatus::kOk && !state_message.empty()) {
    result.status = ScrewSimulationStatus::kImpossibleState;
    result.message = state_message;
  }
  for (double s : result.slip_deg_per_stroke) result.max_slip_deg_per_stroke = std::max(result.max_slip_deg_per_stroke, s);
  result.depth_m = slide0 - world.bolt_slide_m();
  result.steps = k;
  result.mlcp_fallbacks = world.mlcp_fallbacks();
  result.simulated_s = k * dt;
  result.wall_s = wall;
  result.cpu_s = cpu;
  result.us_per_step = k > 0 ? 1e6 * cpu / k : 0.0;
  result.real_time_factor = cpu > 0.0 ? result.simulated_s / cpu : 0.0;
  result.wall_real_time_factor = wall > 0.0 ? result.simulated_s / wall : 0.0;
  return result;
}

}  // namespace srsplan::planner
