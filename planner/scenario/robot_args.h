#pragma once

#include <string>

#include "ik/robot_model.h"

namespace srsplan::scenario {

/** The robot options every command takes. */
struct RobotArgs {
  std::string urdf{SRSPLAN_SOURCE_DIR "/meshes/iiwa14/urdf/iiwa14.urdf"};
  std::string base_link;
  std::string tip_link;
  /** Colon-separated package search path, searched before ROS_PACKAGE_PATH. */
  std::string package_path;
  /** How far axes that must meet may miss each other for the arm to count as SRS (mm). */
  double srs_tolerance_mm{0.1};
};

/** Where robot options come from, so that advice names the user's own words. */
enum class RobotArgsContext { kCommandLine, kScenarioFile, kPython };

/** Loads the robot named by the arguments. Throws ModelError naming the file; where the user can fix
 *  the problem with an option (a package path, a tip link) the message says which, in `context`'s
 *  terms (--package-path or robot.package_path, ...). */
RobotModel LoadRobot(const RobotArgs& args, RobotArgsContext context = RobotArgsContext::kCommandLine);

/** The advice LoadRobot adds to an error of `kind` in `context` ("" when there is none). */
std::string RobotAdvice(ModelErrorKind kind, RobotArgsContext context);

}  // namespace srsplan::scenario
