#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace srsplan::scenario {

/** What the figures of one run show. */
struct PlotSpec {
  std::string title;
  std::vector<std::string> labels;  ///< solvers; their data is trajectory_<label>.csv
  int num_joints{7};
  bool closed{false};               ///< draw drift.csv (drift per cycle)
  /** A plan: trajectory_<label>.csv holds interpolated states (PlanTrajectoryCsv); draws the joints, the
   *  tool point from above and from the side (with scene_topview.csv and scene_sideview.csv) and |F|
   *  along the path, instead of the path figures (drift, elbow). */
  bool plan{false};
  bool tip_height{false};           ///< add the target's height to the joint plots (screwing, paper Fig. 5)
  /** With a scene: clearance_<label>.csv per solver and scene_topview.csv; draws `clearance` (along the
   *  path, zero and margin lines) and `topview` (the obstacles and each solver's elbow trail). */
  bool scene{false};
  double clearance_margin_m{0.0};
  /** With a physics run: simulation_<label>.csv per solver; draws `simulation` (bolt depth against the
   *  commanded depth, and slip, against time). */
  bool simulation{false};
};

/** The text of plots.gp: run in the results folder, gnuplot draws joints_<label>, drift (closed paths)
 *  and elbow (a plan: joints_<label>, tool_top, tool_side and violation), clearance and topview with a
 *  scene, simulation when simulated, each as PNG (pngcairo when gnuplot has it, else png) and SVG. */
std::string PlotScript(const PlotSpec& spec);

/** Outcome of running gnuplot. */
struct PlotRun {
  bool ran{false};       ///< false: gnuplot was not found on PATH
  bool ok{false};        ///< gnuplot exited with 0
  std::string message;   ///< one line for a warning when !ok
};

/** Runs `gnuplot plots.gp` in `dir` (stdout and stderr to plots.log there, removed when empty). */
PlotRun RunGnuplot(const std::filesystem::path& dir);

}  // namespace srsplan::scenario
