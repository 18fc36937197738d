#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "ik/robot_model.h"
#include "planner/cartesian_task.h"
#include "planner/path_metrics.h"
#include "planner/path_runner.h"
#include "planner/run_pipeline.h"
#include "planner/scenario/scenario_loader.h"
#include "planner/simulation_spec.h"
#include "planner/screw_sequence.h"

namespace srsplan::scenario {

/**
 * @file
 * The results folder of a run, one writer for every kind of run (docs/results-schema.md): the files of
 * each solver (trajectory_<label>.csv; with a scene clearance_<label>.csv; simulated simulation_<label>.csv),
 * the scene's outlines, drift.csv for closed paths, metrics.json and plots.gp.
 */

/** Version of metrics.json's schema (its top-level `schema_version`); raised when a key changes meaning
 *  or goes away. */
inline constexpr int kResultsSchemaVersion = 1;

/**
 * Writes one run's files into `dir` (an existing folder: a StagedDirectory's path, or its sub-folder for a
 * sweep's run; every file is written atomically) and returns metrics.json's object. `machine` is
 * MachineDescription(). Throws std::runtime_error naming a file that cannot be written.
 */
nlohmann::json WriteRunFiles(const Scenario& s, const planner::RunResults& results, const std::filesystem::path& dir,
                             const std::string& machine);

/** metrics.json's object of one run (what WriteRunFiles writes), without writing anything. */
nlohmann::json RunMetricsJson(const Scenario& s, const planner::RunResults& results, const std::string& machine);

/** Writes a sweep's sweep.json into `dir`: the sweep's name, file, machine and per run its folder, scenario,
 *  position tolerance and solvers' metrics (`metrics`, as WriteRunFiles returned them, in plan.runs' order). */
void WriteSweepFile(const ScenarioPlan& plan, const std::vector<nlohmann::json>& metrics, const std::filesystem::path& dir,
                    const std::string& machine);

/** sweep.json's object (what WriteSweepFile writes), without writing anything. */
nlohmann::json SweepJson(const ScenarioPlan& plan, const std::vector<nlohmann::json>& metrics, const std::string& machine);

using planner::SolverOutcome;

/** 1-based columns of trajectory_<label>.csv, for the plot script. */
struct TrajectoryColumns {
  static constexpr int kIndex = 1;
  static constexpr int kTipZ = 5;
  static constexpr int kFirstJoint = 10;
  /** Columns after the n joints. */
  static int ElbowX(int num_joints) { return kFirstJoint + num_joints + 5; }
  static int ElbowY(int num_joints) { return ElbowX(num_joints) + 1; }
  static int ElbowDisplacement(int num_joints) { return ElbowX(num_joints) + 3; }
};

/**
 * trajectory_<label>.csv: one row per path point with a header row. Columns: index, cycle, the target
 * (x_m, y_m, z_m, qw, qx, qy, qz; base frame), q1..qn (rad, URDF convention), position_error_m,
 * rotation_error_rad (Eq. 40 by FK), solve_time_us, iterations, status, elbow_x_m, elbow_y_m,
 * elbow_z_m, elbow_displacement_mm (from point 0) and manipulability (Eq. 4). Numbers with 17
 * significant digits, so a file reproduces the run's joints exactly.
 */
std::string TrajectoryCsv(const RobotModel& model, const planner::CartesianPath& path, const SolverOutcome& outcome);

/** A plan's trajectory_<projection>.csv: one row per interpolated state: `index, q1_rad..qn_rad, x_m, y_m,
 *  z_m` (the constrained tool point, base frame) and `violation` (|F| of the constraint). */
std::string PlanTrajectoryCsv(const RobotModel& model, const planner::PlanOutcome& plan);

/** drift.csv: cycle k = 1..cycles and ||Θ(k) - Θ(0)||_2 of each solver (closed paths only). */
std::string DriftCsv(const std::vector<SolverOutcome>& outcomes);

/** The per-solver object of metrics.json (docs/results-schema.md): a path's figures or a plan's result,
 *  and the clearance keys when the run has a scene (`q0_search` with `q0: auto`). */
nlohmann::json SolverMetricsJson(const SolverOutcome& outcome, const planner::RunResults& results);

/** clearance_<label>.csv: one row per path point: `index, min_clearance_m, elbow_clearance_m,
 *  closest_link, closest_obstacle, collision` (0/1: the point, or the motion reaching it, collides), then
 *  `d_<link>` per link (signed distance to its nearest obstacle, m). */
std::string ClearanceCsv(const planner::RunResults& results, const SolverOutcome& outcome);

/** metrics.json's `scene` object: the collision model, the margin, the links (in the CSV's order), the
 *  elbow links and every obstacle with its shape and pose. */
nlohmann::json SceneJson(const planner::SceneSpec& scene, const RobotGeometry& geometry);

/** scene_topview.csv: the obstacles' outlines seen from above (x_m, y_m; a blank line between
 *  polylines), for the plots. */
std::string SceneTopViewCsv(const planner::SceneSpec& scene);
/** scene_sideview.csv (plans): the same seen from the side (x_m, z_m). */
std::string SceneSideViewCsv(const planner::SceneSpec& scene);

/** Columns (1-based, gnuplot's numbering) of simulation_<label>.csv that the plots read. */
struct SimulationColumns {
  static constexpr int kTime = 1;
  static constexpr int kDepth = 4;
  static constexpr int kCommandedDepth = 5;
  static constexpr int kSlip = 6;
  static constexpr int kBoltState = 11;
};

/** simulation_<label>.csv: the physics run's time series, one row per sample: `time_s, phase, stroke,
 *  depth_m, commanded_depth_m, slip_deg, tracking_error_rad, grip_force_n, pad_force_n, finger_m,
 *  bolt_state` (grip_force_n: the fingers' motor force; pad_force_n: the larger pad's normal force;
 *  bolt_state: threaded, seated, or off_helix / past_seat: states the thread forbids, whose depth is not
 *  a depth). */
std::string SimulationCsv(const planner::ScrewSimulationResult& result);

/** The per-solver object of metrics.json's `simulation` section: depth_m, commanded_depth_m,
 *  max_slip_deg_per_stroke, slip_deg_per_stroke, max_penetration_m, max_contact_force_n, max_grip_force_n,
 *  max_pad_force_n, max_pad_overload_n, max_tracking_error_rad, robot_scene_contacts (a list of {link, obstacle, begin_s, end_s, max_depth_m,
 *  max_force_n}), real_time_factor (simulated over CPU time), wall_real_time_factor, us_per_step, steps,
 *  simulated_s, mlcp_fallbacks, status and message. */
nlohmann::json SimulationJson(const planner::ScrewSimulationResult& result);

/** metrics.json's `simulation_settings`: the world's solver, step, iterations, gravity, friction,
 *  restitution, margins, gripper and thread figures and the parts' files. */
nlohmann::json SimulationSettingsJson(const planner::SimulationSpec& spec);

}  // namespace srsplan::scenario
