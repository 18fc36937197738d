#include "app/run_results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace srsplan::app {

namespace {

void Append(std::string* out, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, ",%.17g", v);
  *out += buf;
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

std::pair<std::string, std::string> CollidingPair(const planner::RunResults& results, const ClearanceResult& at) {
  if (at.obstacle_collision && at.closest_link >= 0 && at.closest_obstacle >= 0) {
    return {results.geometry->link(at.closest_link).name,
            results.world->obstacles()[static_cast<std::size_t>(at.closest_obstacle)].name};
  }
  if (at.self_collision) return {results.geometry->link(at.self.link_a).name, results.geometry->link(at.self.link_b).name};
  return {"", ""};
}

nlohmann::json SolverMetricsJson(const SolverOutcome& outcome, const planner::RunResults& results) {
  const planner::PathMetrics& m = outcome.metrics;
  nlohmann::json j;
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
    j["unsolved_points"] = m.failures;
  }
  if (outcome.start_motion) {
    const MotionCheckResult& s = *outcome.start_motion;
    nlohmann::json start = {{"collision", s.status == MotionStatus::kCollision},
                            {"min_clearance_m", std::isfinite(s.min_clearance_m) ? nlohmann::json(s.min_clearance_m)
                                                                                 : nlohmann::json(nullptr)},
                            {"checks", s.checks}};
    if (s.status == MotionStatus::kCollision) {
      const auto [link, other] = CollidingPair(results, s.at);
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

std::string SceneTopViewCsv(const planner::SceneSpec& scene) {
  std::string out = "x_m,y_m\n";
  auto point = [&](const Eigen::Vector3d& p) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g,%.9g\n", p.x(), p.y());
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
      case ObstacleShape::kSphere: circle(Eigen::Isometry3d(Eigen::Translation3d(X.translation())), o.radius_m, 0.0); break;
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

std::string SimulationCsv(const planner::ScrewSimulationResult& result) {
  std::string out =
      "time_s,phase,stroke,depth_m,commanded_depth_m,slip_deg,tracking_error_rad,grip_force_n,finger_m,bolt_state\n";
  for (const auto& sample : result.samples) {
    char time[40];
    std::snprintf(time, sizeof time, "%.17g", sample.time_s);
    out += std::string(time) + "," + planner::to_string(sample.phase) + "," + std::to_string(sample.stroke);
    for (double v : {sample.depth_m, sample.commanded_depth_m, sample.slip_deg, sample.tracking_error_rad,
                     sample.grip_force_n, sample.finger_m}) {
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

}  // namespace srsplan::app
