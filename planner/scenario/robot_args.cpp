#include "planner/scenario/robot_args.h"

#include "ik/package_path.h"

namespace srsplan::scenario {

std::string RobotAdvice(ModelErrorKind kind, RobotArgsContext context) {
  // The option's name in the user's terms: command line, scenario file, Python keyword.
  auto name = [context](const char* cli, const char* file, const char* python) {
    return context == RobotArgsContext::kCommandLine ? cli : context == RobotArgsContext::kScenarioFile ? file : python;
  };
  switch (kind) {
    case ModelErrorKind::kPackageNotFound:
      return std::string("; add the folder that holds the package to ") +
             name("--package-path (colon-separated)", "robot.package_path (a list of folders)",
                  "package_path= (a list of folders)") +
             " or to the ROS_PACKAGE_PATH environment variable";
    case ModelErrorKind::kAmbiguousTip:
      return std::string("; choose one with ") + name("--tip", "robot.tip_link", "tip=");
    case ModelErrorKind::kSrsOffset:
      return std::string("; a description whose axes miss by a fraction of a millimetre can be accepted with ") +
             name("--srs-tolerance-mm", "robot.srs_tolerance_mm", "srs_tolerance_mm=") +
             " (the SRS IK then works on the idealised arm; every answer is still checked by the URDF's FK)";
    case ModelErrorKind::kMeshNotFound:
    case ModelErrorKind::kXacro:
    case ModelErrorKind::kOther:
      break;
  }
  return "";
}

RobotModel LoadRobot(const RobotArgs& args, RobotArgsContext context) {
  RobotModelOptions options;
  options.base_link = args.base_link;
  options.tip_link = args.tip_link;
  options.package_path = SplitSearchPath(args.package_path);
  for (const auto& dir : PackagePathFromEnvironment()) options.package_path.push_back(dir);
  try {
    return RobotModel::FromUrdfFile(args.urdf, options);
  } catch (const ModelError& e) {
    const std::string advice = RobotAdvice(e.kind(), context);
    if (advice.empty()) throw;
    throw ModelError(e.what() + advice, e.kind());
  }
}

}  // namespace srsplan::scenario
