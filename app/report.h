#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace srsplan::planner {
struct RunResults;
}  // namespace srsplan::planner

namespace srsplan::app {

/** Raised when a results folder cannot be turned into a report: the message names the folder or
 *  file, the field and what was expected. */
class ReportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** What a written report holds (the browser test checks the page counts the same). */
struct ReportSummary {
  std::filesystem::path file;  ///< RESULTS_DIR/report.html
  int solvers{0};
  int frames{0};               ///< path points, one replay frame each
  int link_visuals{0};         ///< visual shapes of the robot, one robot per solver
  int robot_meshes{0};         ///< solvers * link_visuals: the robot meshes the page builds
  int obstacles{0};            ///< from metrics.json "scene" (0 without a scene)
  bool clearance{false};       ///< clearance_<label>.csv read for every solver
  int plots{0};                ///< SVG figures inlined
  int sim_parts{0};            ///< meshes of the simulated bolt's URDF (plate, bolt); 0 when not simulated
  int simulated_solvers{0};    ///< solvers with simulation_<label>.csv (the bolt follows them)
  std::size_t bytes{0};
};

/**
 * Writes RESULTS_DIR/report.html (atomically) from the files `srsplan run` writes there: metrics.json
 * (summary table, the robot, the scene's obstacles), trajectory_<label>.csv (joint frames, tool path,
 * elbow trail), clearance_<label>.csv when present (clearance colouring) and the *.svg plots. The page
 * is one self-contained file: three.js, the robot's visual meshes (float32 vertex buffers, base64)
 * and the joint trajectories (float32, base64) are inlined; the page poses the meshes by forward
 * kinematics of the exported joint frames. Scene files that are absent are left out of the page.
 * Throws ReportError (or ModelError for the robot) naming the file and field; no report is left then.
 */
ReportSummary WriteReport(const std::filesystem::path& results_dir);

/** The run folders of a results folder: itself when it holds metrics.json, else the runs of its
 *  sweep.json. Throws ReportError when it is neither. */
std::vector<std::filesystem::path> ReportRunFolders(const std::filesystem::path& results_dir);

/** The report step of a run (scenario::RunRequest::finish_folder): writes report.html in run folder `dir`
 *  unless the run has nothing to replay (a plan that found no path). Throws std::runtime_error
 *  ("no report.html: ...") when the report cannot be made. */
void WriteRunReport(const std::filesystem::path& dir, const planner::RunResults& results);

/** `srsplan report RESULTS_DIR`: writes report.html in every run folder and prints where. Returns
 *  the exit code; throws ReportError / ModelError on bad input. */
int RunReport(const std::string& results_dir);

}  // namespace srsplan::app
