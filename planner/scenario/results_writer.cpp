#include "planner/scenario/results_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "ik/statistics.h"
#include "planner/constrained/tool_constraint.h"
#include "planner/scenario/atomic_file.h"
#include "planner/scenario/gnuplot_plots.h"
#include "planner/scenario/srs_approximation.h"

namespace srsplan::scenario {

namespace {

namespace fs = std::filesystem;

void Append(std::string* out, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, ",%.17g", v);
  *out += buf;
}

double Quantile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return Percentile(v, p);
}

std::vector<double> Values(const Eigen::VectorXd& q) { return std::vector<double>(q.data(), q.data() + q.size()); }

constexpr const char* kDriftMeasuredAt =
    "the first point of every cycle: drift_per_cycle_rad[k-1] = ||q(k * points_per_cycle) - q(0)||_2, k = 1..cycles "
    "(the last at the closing point)";

// A plan's result (the keys of the former per-projection object, unchanged).
nlohmann::json PlanJson(const planner::PlanResult& r) {
  const auto& p = r.projection;
  return {
      {"status", planner::to_string(r.status)},
      {"message", r.message},
      {"solved", r.solved()},
      {"planning_time_s", r.timings.planning_s},
      {"timings_s", {{"setup", r.timings.setup_s}, {"planning", r.timings.planning_s}, {"simplify", r.timings.simplify_s},
                     {"interpolate_and_check", r.timings.interpolate_s}, {"total", r.timings.total_s}}},
      {"states", r.path.size()},
      {"raw_states", r.raw_states},
      {"simplified_states", r.simplified_states},
      {"path_length_joint_rad", r.joint_length_rad},
      {"path_length_tool_m", r.tool_length_m},
      {"max_violation", r.max_violation},
      {"elbow_travel_rad", r.elbow_travel_rad},
      {"max_joint_step_rad", r.max_joint_step_rad},
      {"projection", {{"calls", p.calls},
                      {"successes", p.successes},
                      {"on_held_branch", p.on_held_branch},
                      {"median_us", p.call_us.empty() ? nlohmann::json(nullptr) : nlohmann::json(Quantile(p.call_us, 0.5))},
                      {"p99_us", p.call_us.empty() ? nlohmann::json(nullptr) : nlohmann::json(Quantile(p.call_us, 0.99))},
                      {"samples", p.samples},
                      {"sample_draws", p.sample_attempts}}},
  };
}

}  // namespace

std::string TrajectoryCsv(const RobotModel& model, const planner::CartesianPath& path, const SolverOutcome& outcome) {
  const int n = model.num_joints();
  std::string out = "index,cycle,x_m,y_m,z_m,qw,qx,qy,qz";
  for (int j = 1; j <= n; ++j) out += ",q" + std::to_string(j);
  out += ",position_error_m,rotation_error_rad,solve_time_us,iterations,status,elbow_x_m,elbow_y_m,elbow_z_m,"
         "elbow_displacement_mm,manipulability\n";
  const auto& points = outcome.solution.points;
  const auto& m = outcome.metrics;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    const Eigen::Isometry3d& X = path.X_BT[i];
    const Eigen::Quaterniond quat(X.linear());
    out += std::to_string(i) + "," + std::to_string(static_cast<int>(i) / std::max(1, path.points_per_cycle));
    for (int k = 0; k < 3; ++k) Append(&out, X.translation()[k]);
    Append(&out, quat.w());
    Append(&out, quat.x());
    Append(&out, quat.y());
    Append(&out, quat.z());
    for (int j = 0; j < n; ++j) Append(&out, p.q[j]);
    Append(&out, p.position_error_m);
    Append(&out, p.rotation_error_rad);
    Append(&out, p.solve_time_s * 1e6);
    out += "," + std::to_string(p.iterations) + "," + to_string(p.status);
    for (int k = 0; k < 3; ++k) Append(&out, m.elbow_m[i][k]);
    Append(&out, 1e3 * (m.elbow_m[i] - m.elbow_m.front()).norm());
    Append(&out, m.manipulability[i]);
    out += "\n";
  }
  return out;
}

std::string PlanTrajectoryCsv(const RobotModel& model, const planner::PlanOutcome& plan) {
  const planner::ToolConstraintFunction f(model, plan.request.constraint);
  const auto& path = plan.result.path;
  std::string out = "index";
  const int n = model.num_joints();
  for (int i = 0; i < n; ++i) out += ",q" + std::to_string(i + 1) + "_rad";
  out += ",x_m,y_m,z_m,violation\n";
  char buf[64];
  for (std::size_t k = 0; k < path.size(); ++k) {
    out += std::to_string(k);
    for (int i = 0; i < n; ++i) Append(&out, path[k][i]);
    const Eigen::Vector3d p = f.ToolPose(path[k]).translation();
    std::snprintf(buf, sizeof buf, ",%.9g,%.9g,%.9g,%.3e\n", p.x(), p.y(), p.z(), f.Violation(path[k]));
    out += buf;
  }
  return out;
}

std::string DriftCsv(const std::vector<SolverOutcome>& outcomes) {
  std::string out = "cycle";
  for (const auto& o : outcomes) out += "," + o.label;
  out += "\n";
  const std::size_t cycles = outcomes.empty() ? 0 : outcomes.front().metrics.drift_per_cycle_rad.size();
  for (std::size_t k = 0; k < cycles; ++k) {
    out += std::to_string(k + 1);
    for (const auto& o : outcomes) Append(&out, o.metrics.drift_per_cycle_rad[k]);
    out += "\n";
  }
  return out;
}

nlohmann::json SolverMetricsJson(const SolverOutcome& outcome, const planner::RunResults& results) {
  nlohmann::json j;
  if (outcome.plan) {
    j = PlanJson(outcome.plan->result);
  } else {
    const planner::PathMetrics& m = outcome.metrics;
    j["drift_per_cycle_rad"] = m.drift_per_cycle_rad;
    j["final_drift_rad"] = m.final_drift_rad ? nlohmann::json(*m.final_drift_rad) : nlohmann::json(nullptr);
    if (m.joint_drift_rad) {
      j["joint_drift_rad"] = std::vector<double>(m.joint_drift_rad->data(), m.joint_drift_rad->data() + m.joint_drift_rad->size());
    } else {
      j["joint_drift_rad"] = nullptr;
    }
    j["solve_us"] = {{"mean", m.solve_time.mean_us}, {"median", m.solve_time.median_us}, {"p99", m.solve_time.p99_us}};
    j["max_position_error_m"] = m.max_position_error_m;
    j["max_rotation_error_rad"] = m.max_rotation_error_rad;
    j["failures"] = m.failures;
    j["strict_failures"] = m.strict_failures;
    j["elbow_max_displacement_mm"] = m.elbow_max_displacement_mm;
    j["elbow_path_length_mm"] = m.elbow_path_length_mm;
    j["w_avg"] = m.w_avg;
  }
  if (outcome.clearance) {
    const TrajectoryClearance& c = *outcome.clearance;
    const auto& links = results.geometry->links();
    const auto& obstacles = results.world->obstacles();
    auto finite = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    j["min_clearance_m"] = finite(c.min_clearance_m);
    j["min_clearance_point"] = c.min_clearance_point;
    j["min_elbow_clearance_m"] = finite(c.min_elbow_clearance_m);
    j["collision_points"] = c.collision_points;
    if (c.first_collision) {
      j["first_collision"] = {{"point", c.first_collision->point},
                              {"between_points", c.first_collision->between},
                              {"link", c.first_collision->link},
                              {"obstacle", c.first_collision->obstacle},
                              {"self", c.first_collision->self}};
    } else {
      j["first_collision"] = nullptr;
    }
    j["mesh_min_clearance_m"] = finite(c.mesh_min_clearance_m);
    if (c.mesh_closest_link >= 0) {
      j["mesh_closest"] = {{"link", links[static_cast<std::size_t>(c.mesh_closest_link)].name},
                           {"obstacle", c.mesh_closest_obstacle >= 0
                                            ? obstacles[static_cast<std::size_t>(c.mesh_closest_obstacle)].name
                                            : std::string()}};
    }
    j["min_clearance_between_points_m"] = finite(c.min_clearance_between_m);
    j["motion_checks"] = c.motion_checks;
    // Points the solver did not solve keep the last solved joints: their clearance is measured, but the
    // path is not the task's.
    j["unsolved_points"] = outcome.metrics.failures;
  }
  if (outcome.start_motion) {
    const MotionCheckResult& s = *outcome.start_motion;
    nlohmann::json start = {{"collision", s.status == MotionStatus::kCollision},
                            {"min_clearance_m", std::isfinite(s.min_clearance_m) ? nlohmann::json(s.min_clearance_m)
                                                                                 : nlohmann::json(nullptr)},
                            {"checks", s.checks}};
    if (s.status == MotionStatus::kCollision) {
      const auto [link, other] = planner::CollidingPair(results, s.at);
      start["link"] = link;
      start["obstacle"] = other;
      start["self"] = !s.at.obstacle_collision;
    }
    j["start_motion"] = start;
  }
  if (outcome.q0_search) {
    // -inf: no free path with that q0 (a point unsolved, a self collision, a start move through an obstacle).
    auto finite_or_null = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    const planner::Q0SearchResult& q = *outcome.q0_search;
    j["q0_search"] = {{"q0", std::vector<double>(q.q0.data(), q.q0.data() + q.q0.size())},
                      {"improved", q.improved},
                      {"swivel_rad", std::isfinite(q.swivel_rad) ? nlohmann::json(q.swivel_rad) : nlohmann::json(nullptr)},
                      {"min_clearance_m", finite_or_null(q.min_clearance_m)},
                      {"baseline_min_clearance_m", finite_or_null(q.baseline_min_clearance_m)},
                      {"gain_m", finite_or_null(q.min_clearance_m - q.baseline_min_clearance_m)},
                      {"evaluations", q.evaluations}};
  }
  return j;
}

std::string ClearanceCsv(const planner::RunResults& results, const SolverOutcome& outcome) {
  const auto& links = results.geometry->links();
  const auto& obstacles = results.world->obstacles();
  std::string out = "index,min_clearance_m,elbow_clearance_m,closest_link,closest_obstacle,collision";
  for (const auto& l : links) out += ",d_" + l.name;
  out += "\n";
  const auto& points = outcome.clearance->points;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PointClearance& p = points[i];
    out += std::to_string(i);
    Append(&out, p.min_clearance_m);
    Append(&out, p.elbow_clearance_m);
    out += "," + (p.closest_link >= 0 ? links[static_cast<std::size_t>(p.closest_link)].name : std::string());
    out += "," + (p.closest_obstacle >= 0 ? obstacles[static_cast<std::size_t>(p.closest_obstacle)].name : std::string());
    out += (p.collision || p.motion_collision) ? ",1" : ",0";
    for (const double d : p.link_distance_m) Append(&out, d);
    out += "\n";
  }
  return out;
}

nlohmann::json SceneJson(const planner::SceneSpec& scene, const RobotGeometry& geometry) {
  nlohmann::json j;
  j["collision_model"] = to_string(scene.world.model);
  j["clearance_margin_m"] = scene.world.clearance_margin_m;
  j["motion_step_rad"] = scene.check.motion.max_step_rad;
  nlohmann::json links = nlohmann::json::array(), elbow = nlohmann::json::array();
  for (const auto& l : geometry.links()) links.push_back(l.name);
  for (const int i : geometry.elbow_links()) elbow.push_back(geometry.link(i).name);
  j["links"] = links;
  j["elbow_links"] = elbow;
  j["capsules"] = nlohmann::json::array();
  for (const auto& l : geometry.links()) {
    j["capsules"].push_back({{"link", l.name},
                             {"a_m", {l.capsule.a_m.x(), l.capsule.a_m.y(), l.capsule.a_m.z()}},
                             {"b_m", {l.capsule.b_m.x(), l.capsule.b_m.y(), l.capsule.b_m.z()}},
                             {"radius_m", l.capsule.radius_m}});
  }
  j["obstacles"] = nlohmann::json::array();
  for (const Obstacle& o : scene.obstacles) {
    const Eigen::Quaterniond q(o.X_BO.linear());
    const Eigen::Vector3d p = o.X_BO.translation();
    nlohmann::json e = {{"name", o.name},
                        {"shape", to_string(o.shape)},
                        {"position_m", {p.x(), p.y(), p.z()}},
                        {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
    switch (o.shape) {
      case ObstacleShape::kBox: e["size_m"] = {o.size_m.x(), o.size_m.y(), o.size_m.z()}; break;
      case ObstacleShape::kSphere: e["radius_m"] = o.radius_m; break;
      case ObstacleShape::kCylinder:
      case ObstacleShape::kCapsule:
        e["radius_m"] = o.radius_m;
        e["length_m"] = o.length_m;
        break;
      case ObstacleShape::kPlane: break;
      case ObstacleShape::kMesh:
        e["mesh_file"] = std::filesystem::absolute(o.mesh_file).lexically_normal().string();
        e["scale"] = {o.scale.x(), o.scale.y(), o.scale.z()};
        break;
    }
    j["obstacles"].push_back(e);
  }
  return j;
}

namespace {

// The obstacles' outlines projected onto the base frame's coordinates (a, b), under `header`.
std::string SceneOutlineCsv(const planner::SceneSpec& scene, int a_axis, int b_axis, const char* header) {
  std::string out = std::string(header) + "\n";
  auto point = [&](const Eigen::Vector3d& p) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g,%.9g\n", p[a_axis], p[b_axis]);
    out += buf;
  };
  auto segment = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    point(a);
    point(b);
    out += "\n";
  };
  // A circle of radius r about the frame's z axis at height z (in the frame), as 48 segments.
  auto circle = [&](const Eigen::Isometry3d& X, double r, double z) {
    for (int k = 0; k <= 48; ++k) {
      const double t = 2 * M_PI * k / 48;
      point(X * Eigen::Vector3d(r * std::cos(t), r * std::sin(t), z));
    }
    out += "\n";
  };
  for (const Obstacle& o : scene.obstacles) {
    const Eigen::Isometry3d& X = o.X_BO;
    switch (o.shape) {
      case ObstacleShape::kBox: {
        const Eigen::Vector3d h = 0.5 * o.size_m;
        for (int a = 0; a < 3; ++a) {  // the 12 edges: along axis a, at the 4 corners of the other two
          for (int s1 : {-1, 1}) {
            for (int s2 : {-1, 1}) {
              Eigen::Vector3d p0, p1;
              const int b = (a + 1) % 3, c = (a + 2) % 3;
              p0[a] = -h[a];
              p1[a] = h[a];
              p0[b] = p1[b] = s1 * h[b];
              p0[c] = p1[c] = s2 * h[c];
              segment(X * p0, X * p1);
            }
          }
        }
        break;
      }
      case ObstacleShape::kSphere: {
        // Its outline in the view: a circle about the axis the view looks along.
        Eigen::Isometry3d view = Eigen::Isometry3d(Eigen::Translation3d(X.translation()));
        const int look = 3 - a_axis - b_axis;
        if (look != 2) view.linear() = Eigen::Matrix3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::Unit(look == 0 ? 1 : 0)));
        circle(view, o.radius_m, 0.0);
        break;
      }
      case ObstacleShape::kCylinder:
      case ObstacleShape::kCapsule:
        circle(X, o.radius_m, -0.5 * o.length_m);
        circle(X, o.radius_m, 0.5 * o.length_m);
        segment(X * Eigen::Vector3d(0, 0, -0.5 * o.length_m), X * Eigen::Vector3d(0, 0, 0.5 * o.length_m));
        break;
      case ObstacleShape::kPlane: break;  // the table top: not an outline
      case ObstacleShape::kMesh:
        for (const auto& t : o.mesh.triangles) {
          for (int e = 0; e < 3; ++e) {
            segment(X * o.mesh.vertices[static_cast<std::size_t>(t[e])],
                    X * o.mesh.vertices[static_cast<std::size_t>(t[(e + 1) % 3])]);
          }
        }
        break;
    }
  }
  return out;
}

}  // namespace

std::string SceneTopViewCsv(const planner::SceneSpec& scene) { return SceneOutlineCsv(scene, 0, 1, "x_m,y_m"); }
std::string SceneSideViewCsv(const planner::SceneSpec& scene) { return SceneOutlineCsv(scene, 0, 2, "x_m,z_m"); }

std::string SimulationCsv(const planner::ScrewSimulationResult& result) {
  std::string out =
      "time_s,phase,stroke,depth_m,commanded_depth_m,slip_deg,tracking_error_rad,grip_force_n,pad_force_n,finger_m,bolt_state\n";
  for (const auto& sample : result.samples) {
    char time[40];
    std::snprintf(time, sizeof time, "%.17g", sample.time_s);
    out += std::string(time) + "," + planner::to_string(sample.phase) + "," + std::to_string(sample.stroke);
    for (double v : {sample.depth_m, sample.commanded_depth_m, sample.slip_deg, sample.tracking_error_rad,
                     sample.grip_force_n, sample.pad_force_n, sample.finger_m}) {
      Append(&out, v);  // ",value"
    }
    out += std::string(",") + planner::to_string(sample.bolt_state) + "\n";
  }
  return out;
}

nlohmann::json SimulationJson(const planner::ScrewSimulationResult& r) {
  nlohmann::json contacts = nlohmann::json::array();
  for (const auto& c : r.robot_scene_contacts) {
    contacts.push_back({{"link", c.robot_link},
                        {"obstacle", c.obstacle},
                        {"begin_s", c.begin_s},
                        {"end_s", c.end_s},
                        {"max_depth_m", c.max_depth_m},
                        {"max_force_n", c.max_force_n}});
  }
  nlohmann::json j;
  j["status"] = planner::to_string(r.status);
  j["message"] = r.message;
  j["depth_m"] = r.depth_m;
  j["commanded_depth_m"] = r.commanded_depth_m;
  j["max_slip_deg_per_stroke"] = r.max_slip_deg_per_stroke;
  j["slip_deg_per_stroke"] = r.slip_deg_per_stroke;
  j["max_penetration_m"] = r.max_penetration_m;
  j["max_contact_force_n"] = r.max_contact_force_n;
  j["max_grip_force_n"] = r.max_grip_force_n;
  j["max_pad_force_n"] = r.max_pad_force_n;
  j["max_pad_overload_n"] = r.max_pad_overload_n;
  j["max_tracking_error_rad"] = r.max_tracking_error_rad;
  j["seated"] = r.seated;
  j["seated_at_s"] = r.seated_at_s;
  j["turn_while_seated_deg"] = r.turn_while_seated_deg;
  j["stroke_start_s"] = r.stroke_start_s;
  j["reset_start_s"] = r.reset_start_s;
  j["robot_scene_contacts"] = contacts;
  j["real_time_factor"] = r.real_time_factor;
  j["wall_real_time_factor"] = r.wall_real_time_factor;
  j["us_per_step"] = r.us_per_step;
  j["steps"] = r.steps;
  j["simulated_s"] = r.simulated_s;
  j["mlcp_fallbacks"] = r.mlcp_fallbacks;
  const Eigen::Quaterniond q_WH(r.X_WH.linear());
  j["hole_frame"] = {{"position_m", {r.X_WH.translation().x(), r.X_WH.translation().y(), r.X_WH.translation().z()}},
                     {"quaternion_wxyz", {q_WH.w(), q_WH.x(), q_WH.y(), q_WH.z()}}};
  j["pitch_m"] = r.pitch_m;
  j["frame_time_s"] = r.point_time_s;
  return j;
}

nlohmann::json SimulationSettingsJson(const planner::SimulationSpec& spec) {
  const physics::PhysicsSettings& p = spec.settings;
  nlohmann::json j;
  j["engine"] = "Bullet 3.24 btMultiBodyDynamicsWorld, double precision";
  j["solver"] = physics::to_string(p.solver);
  j["time_step_s"] = p.time_step_s;
  j["iterations"] = p.solver_iterations;
  j["gravity_m_s2"] = {p.gravity_m_s2.x(), p.gravity_m_s2.y(), p.gravity_m_s2.z()};
  j["friction"] = p.friction;
  j["restitution"] = p.restitution;
  j["collision_margin_m"] = p.collision_margin_m;
  j["link_collider"] = physics::to_string(p.link_collider);
  j["residual_threshold"] = p.residual_threshold;
  j["position_gain"] = p.position_gain;
  j["gear_erp"] = p.gear_erp;
  j["max_coordinate_velocity"] = p.max_coordinate_velocity;
  j["grip_force_n"] = spec.grip_force_n;
  j["finger_speed_m_s"] = spec.finger_speed_m_s;
  j["thread_friction_torque_nm"] = spec.thread_friction_torque_nm;
  j["seating_torque_nm"] = spec.seating_torque_nm;
  j["global_cfm"] = p.global_cfm;
  j["open_clearance_m"] = spec.open_clearance_m;
  j["speed_fraction"] = spec.options.speed_fraction;
  j["approach_lift_m"] = spec.options.approach_lift_m;
  j["close_timeout_s"] = spec.options.close_timeout_s;
  j["open_timeout_s"] = spec.options.open_timeout_s;
  j["gripper_urdf"] = spec.gripper_urdf;
  j["bolt_urdf"] = spec.bolt_urdf;
  return j;
}

nlohmann::json WriteRunFiles(const Scenario& s, const planner::RunResults& results, const fs::path& dir,
                             const std::string& machine) {
  const auto& outcomes = results.solvers;
  const planner::CartesianPath& path = results.path;
  const bool plan = s.spec.kind() == planner::RunKind::kPlan;
  fs::create_directories(dir);
  for (const auto& o : outcomes) {
    WriteFileAtomically((dir / ("trajectory_" + o.label + ".csv")).string(),
                        o.plan ? PlanTrajectoryCsv(*s.model, *o.plan) : TrajectoryCsv(*s.model, path, o));
    if (o.clearance) WriteFileAtomically((dir / ("clearance_" + o.label + ".csv")).string(), ClearanceCsv(results, o));
    if (o.simulation) WriteFileAtomically((dir / ("simulation_" + o.label + ".csv")).string(), SimulationCsv(*o.simulation));
  }
  if (s.spec.scene) {
    WriteFileAtomically((dir / "scene_topview.csv").string(), SceneTopViewCsv(*s.spec.scene));
    if (plan) WriteFileAtomically((dir / "scene_sideview.csv").string(), SceneSideViewCsv(*s.spec.scene));
  }
  if (path.closed) WriteFileAtomically((dir / "drift.csv").string(), DriftCsv(outcomes));
  const nlohmann::json j = RunMetricsJson(s, results, machine);
  WriteFileAtomically((dir / "metrics.json").string(), j.dump(2) + "\n");
  if (s.plots) {
    PlotSpec spec;
    spec.title = s.run_name.empty() ? s.name : s.run_name;
    for (const auto& o : outcomes) {
      if (!plan || o.plan->result.solved()) spec.labels.push_back(o.label);
    }
    spec.num_joints = s.model->num_joints();
    spec.closed = path.closed;
    spec.plan = plan;
    spec.tip_height = std::holds_alternative<planner::ScrewTask>(s.spec.task) && !plan;
    spec.scene = s.spec.scene.has_value();
    if (s.spec.scene) spec.clearance_margin_m = s.spec.scene->world.clearance_margin_m;
    spec.simulation = s.spec.simulate.has_value();
    if (!spec.labels.empty()) WriteFileAtomically((dir / "plots.gp").string(), PlotScript(spec));
  }
  return j;
}

nlohmann::json RunMetricsJson(const Scenario& s, const planner::RunResults& results, const std::string& machine) {
  const auto& outcomes = results.solvers;
  const planner::CartesianPath& path = results.path;
  const bool plan = s.spec.kind() == planner::RunKind::kPlan;
  nlohmann::json j;
  j["schema_version"] = kResultsSchemaVersion;
  j["scenario"] = s.name;
  j["description"] = s.description;
  j["file"] = s.file;
  j["task"] = planner::TaskName(s.spec);
  if (plan) {
    const planner::PlanRequest& r = s.spec.plan->request;
    j["planner"] = r.planner;
    j["seed"] = r.seed;
    j["time_limit_s"] = r.time_limit_s;
    j["max_iterations"] = r.max_iterations ? nlohmann::json(*r.max_iterations) : nlohmann::json(nullptr);
    j["clearance_margin_m"] = r.clearance_margin_m;
    j["simplify"] = r.simplify;
    j["tolerance"] = r.constraint.tolerance;
    j["newton_tolerance"] = planner::OmplDefaultProjectionTolerance();
    j["start_joints"] = Values(s.spec.initial_joints);
    // The goal as planned (a pose goal solved by the SRS IK): every projection plans the same one.
    if (!outcomes.empty() && outcomes.front().plan) j["goal_joints"] = Values(outcomes.front().plan->request.goal);
  } else {
    j["points"] = path.size();
    j["points_per_cycle"] = path.points_per_cycle;
    j["cycles"] = path.cycles;
    j["closed"] = path.closed;
    j["drift_measured_at"] = path.closed ? kDriftMeasuredAt : "not measured: the path is open";
  }
  j["tolerances"] = {{"position_m", s.spec.ik.position_tolerance_m}, {"rotation_rad", s.spec.ik.rotation_tolerance_rad}};
  j["initial_joints_urdf"] = Values(s.spec.initial_joints);
  j["machine"] = machine;
  // The robot as loaded, so that results can be re-read with the same model (srsplan report).
  j["robot"] = {{"urdf", fs::absolute(s.robot.urdf).lexically_normal().string()},
                {"base_link", s.model->base_link()},
                {"tip_link", s.model->tip_link()},
                {"package_path", s.robot.package_path},
                {"srs_tolerance_mm", s.robot.srs_tolerance_mm}};
  SrsSolverLabels srs_labels;
  if (const auto srs = RunSrsStructure(s, &srs_labels)) {
    AddSrsToleranceJson(*srs, s.spec.ik.position_tolerance_m, srs_labels, &j["robot"]);
  }
  // The registered name of the solver that ran under each label (its name(), from the registry; a
  // plan's projection).
  nlohmann::json names = nlohmann::json::object();
  for (const auto& o : outcomes) names[o.label] = o.solver_name;
  j["solver_names"] = names;
  if (s.spec.scene) j["scene"] = SceneJson(*s.spec.scene, *results.geometry);
  nlohmann::json solvers = nlohmann::json::object();
  for (const auto& o : outcomes) solvers[o.label] = SolverMetricsJson(o, results);
  j["solvers"] = solvers;
  if (s.spec.simulate) {
    j["simulation_settings"] = SimulationSettingsJson(*s.spec.simulate);
    nlohmann::json sim = nlohmann::json::object();
    for (const auto& o : outcomes) {
      if (o.simulation) sim[o.label] = SimulationJson(*o.simulation);
    }
    j["simulation"] = sim;
  }
  return j;
}

void WriteSweepFile(const ScenarioPlan& plan, const std::vector<nlohmann::json>& metrics, const fs::path& dir,
                    const std::string& machine) {
  WriteFileAtomically((dir / "sweep.json").string(), SweepJson(plan, metrics, machine).dump(2) + "\n");
}

nlohmann::json SweepJson(const ScenarioPlan& plan, const std::vector<nlohmann::json>& metrics, const std::string& machine) {
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t i = 0; i < plan.runs.size() && i < metrics.size(); ++i) {
    const Scenario& s = plan.runs[i];
    runs.push_back({{"dir", s.run_name},
                    {"scenario", s.name},
                    {"position_tolerance_m", s.spec.ik.position_tolerance_m},
                    {"solvers", metrics[i]["solvers"]}});
  }
  nlohmann::json j;
  j["schema_version"] = kResultsSchemaVersion;
  j["scenario"] = plan.name;
  j["file"] = plan.file;
  j["machine"] = machine;
  j["runs"] = runs;
  return j;
}

}  // namespace srsplan::scenario
