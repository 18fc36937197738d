#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "app/robot_args.h"
#include "ik/solver_registry.h"
#include "ik/ik_solver.h"
#include "ik/robot_model.h"
#include "planner/cartesian_task.h"

namespace srsplan::app {

/**
 * @file
 * Scenario files of `srsplan run`: the one place where every field and its default is stated (the
 * README's "Scenario file reference" is this table). Unknown keys are errors; so is any value of the
 * wrong type or out of range. Angles in rad, lengths in m, as the key names say.
 *
 * A single-run scenario:
 *
 * | field                          | default                         | meaning                                                  |
 * |--------------------------------|---------------------------------|----------------------------------------------------------|
 * | name                           | file name without extension     | names the results; letters, digits, `_`, `-`, `.`         |
 * | description                    | ""                              | free text                                                |
 * | robot.urdf                     | the bundled LBR iiwa 14 URDF    | relative to the scenario file                            |
 * | robot.base_link                | the URDF's root link            |                                                          |
 * | robot.tip_link                 | the single leaf below the base  |                                                          |
 * | robot.package_path             | []                              | folders for package:// URIs (relative to the file), searched before ROS_PACKAGE_PATH |
 * | initial_joints                 | required                        | Θ_init: `{values: [q1..q7], convention: urdf or paper}` (convention default urdf) or a plain list (urdf); `paper` maps by SrsStructure::FromPaper (θ4 sign flipped on the iiwa). Must lie inside the joint limits. The path starts at FK(Θ_init) and the first point is solved from it |
 * | tolerances.position_m          | 1e-6                            | IkOptions::position_tolerance_m of every solve           |
 * | tolerances.rotation_rad        | 1e-6                            | IkOptions::rotation_tolerance_rad                        |
 * | solvers                        | required, at least one          | map LABEL -> options ({} for defaults); LABEL names the results (trajectory_LABEL.csv, metrics.json) and is, unless `solver` says otherwise, the solver's name |
 * | solvers.L.solver               | L                               | kdl, srs, srs_exact, srs_fallback, srs_exact_fallback, tracik, tracik_distance, tracik_manip1, tracik_manip2 |
 * | kdl: max_iterations            | 100                             | KDL's Newton iterations                                  |
 * | kdl: eps                       | min(position_m, rotation_rad)   | KDL's eps on each twist component                        |
 * | tracik*: timeout_ms            | 5                               | time budget per point                                    |
 * | tracik*: solve_type            | from the name (tracik = speed)  | speed, distance, manip1, manip2; must agree with the name |
 * | tracik*: seed                  | 2059518174 (0x7AC1C0DE)         | seed of the random restarts (re-seeded every solve)      |
 * | tracik*: workers               | 2                               | 1 = one thread, deterministic; 2 = one helper thread     |
 * | srs*: q0                       | zeros                           | q0 of the first mapping (a joint list like initial_joints) |
 * | srs*: eps1                     | 1e-3                            | ε1 of Eq. (14)                                           |
 * | srs*: epsilon_tol_m            | tolerances.position_m           | ε_tol of h and the bound of E (Eq. 39)                   |
 * | srs*: fixed_point_tol_m        | 0 (the paper's stopping rule)   | keep iterating h until the elbow moves less than this    |
 * | srs*: exact_fixed_point        | false (true for srs_exact)      | take h's limit point in closed form                      |
 * | srs*: max_iterations           | 100000                          | iteration cap of h                                       |
 * | srs*: omit_from_distance       | []                              | joint numbers (1..7) left out of Eq. (41)                |
 * | srs*: fallback                 | false (true for srs*_fallback)  | retry from SrsSolver::DefaultFallbackQ0 when q0 fails    |
 * | task.kind                      | required                        | circle, square, screw, joint_line, waypoints             |
 * | outputs.plots                  | true                            | gnuplot PNG + SVG (skipped with a warning without gnuplot) |
 *
 * Task fields (all paths start at FK(Θ_init) and hold its orientation unless the task turns it):
 *
 * | kind       | field             | default        | meaning                                                         |
 * |------------|-------------------|----------------|-----------------------------------------------------------------|
 * | circle     | radius_m          | required       | > 0                                                             |
 * |            | plane             | xy             | xy, yz or zx (normal +z, +x, +y)                                |
 * |            | center_direction  | e2 (+y for xy) | unit vector from the start to the centre, in the plane          |
 * |            | direction         | ccw            | ccw or cw, seen from the normal's tip (from above for xy)       |
 * |            | points_per_cycle  | 100            | >= 3                                                            |
 * |            | cycles            | 1              | >= 1                                                            |
 * | square     | side_m            | required       | > 0; starts at a corner, ccw edges +e1, +e2, -e1, -e2           |
 * |            | plane, direction  | xy, ccw        | as for the circle                                               |
 * |            | points_per_cycle  | 100            | a multiple of 4                                                 |
 * |            | cycles            | 1              |                                                                 |
 * | screw      | theta7_range_rad  | required       | [from, to]: from = Θ_init's θ7; both inside joint 7's limits    |
 * |            | pitch_m           | 0.001          | descent per full turn (2π) of the tool (an M6 thread)           |
 * |            | lift_m            | 0.002          | rise while θ7 is reset between strokes                          |
 * |            | strokes           | 2              | screwing strokes                                                |
 * |            | screw_points      | 250            | points per stroke (>= 2)                                        |
 * |            | reset_points      | 164            | points per reset (>= 2): half rising and turning back, half descending |
 * | joint_line | to                | required       | joints at the end of the line (a joint list like initial_joints) |
 * |            | points            | 100            | >= 2, both ends included                                        |
 * | waypoints  | poses             | required       | list of {position_m: [x, y, z], rpy_rad: [r, p, y] or quaternion_wxyz: [w, x, y, z]}; no orientation = Θ_init's |
 * |            | cycles            | 1              | the list is visited `cycles` times, the path closing at the first pose |
 *
 * A sweep (Table IV) runs other scenario files at several values of a field instead:
 *
 * | field                       | default   | meaning                                                          |
 * |-----------------------------|-----------|------------------------------------------------------------------|
 * | name, description           | as above  |                                                                  |
 * | sweep.scenarios             | required  | scenario files, relative to the sweep file                       |
 * | sweep.position_tolerance_m  | required  | values of tolerances.position_m (each > 0); one run per scenario and value |
 * | solvers                     | unset     | when given, replaces every scenario's solvers                    |
 *
 * Command-line overrides `--set FIELD=VALUE` (VALUE in YAML, e.g. `--set task.cycles=2`) are applied to
 * the document of each run before it is validated.
 */

/** Raised for a scenario file that cannot be read or is invalid. The message names the file, the
 *  field and what was expected: `circle.yaml: task.radius_m: expected a positive number, got -0.1`. */
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** One solver of a run: the label that names its results and how to make it. */
struct SolverEntry {
  std::string label;
  SolverConfig config;
};

/** One validated run: everything `srsplan run` needs to solve and report. */
struct Scenario {
  /** The scenario file, as given or resolved against the sweep file. */
  std::string file;
  std::string name;
  std::string description;
  /** Sub-folder of the results in a sweep ("" for a single run). */
  std::string run_name;
  RobotArgs robot;
  /** The loaded robot; its address is stable (solvers keep references to it). */
  std::unique_ptr<const RobotModel> model;
  std::vector<SolverEntry> solvers;
  planner::CartesianTask task;
  /** Θ_init in the URDF convention. */
  Eigen::VectorXd initial_joints;
  /** Tolerances passed to every solve. */
  IkOptions ik;
  bool plots{true};
  /** The generated targets, checked to be within the arm's reach. */
  planner::CartesianPath path;
};

/** What a scenario file asks for: one run, or a sweep of several. */
struct ScenarioPlan {
  std::string file;
  std::string name;
  bool sweep{false};
  std::vector<Scenario> runs;
};

/** Command-line choices that change what a file says. */
struct LoadOptions {
  /** `FIELD=VALUE` overrides (see above). */
  std::vector<std::string> set;
  /** Solver labels to run, in this order; empty = all of the file's. A name the file does not list
   *  but the registry knows runs with its default options. */
  std::vector<std::string> solvers;
};

/** Loads, validates and resolves `path` (robot loaded, joints mapped, path generated and checked for
 *  reach). Throws ScenarioError. */
ScenarioPlan LoadScenarioPlan(const std::string& path, const LoadOptions& options = {});

}  // namespace srsplan::app
