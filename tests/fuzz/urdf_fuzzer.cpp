// libFuzzer target: any bytes as a URDF -> a RobotModel or a ModelError naming the source, never a crash,
// a hang or another exception. A model that loads must be usable: a chain of at least one movable joint,
// unit axes, ordered limits, finite transforms, and finite forward kinematics at q = 0; the SRS check
// either succeeds or throws ModelError. Relative meshes resolve against the bundled iiwa's urdf/ folder and
// package:// against meshes/, so the seed corpus (the bundled URDFs) loads whole.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "ik/kinematics.h"
#include "ik/robot_model.h"
#include "ik/srs_structure.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

bool Finite(const Eigen::Isometry3d& X) { return X.matrix().allFinite(); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using srsplan::fuzz::Check;
  const srsplan::fuzz::CpuTimeBound bound;
  const std::string xml(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.urdf";
  srsplan::RobotModelOptions options;
  options.package_path = {SRSPLAN_SOURCE_DIR "/meshes"};
  try {
    const srsplan::RobotModel model = srsplan::RobotModel::FromUrdfString(
        xml, source, SRSPLAN_SOURCE_DIR "/meshes/iiwa14/urdf", options);
    Check(model.num_joints() >= 1, "a loaded model has a movable joint");
    for (const srsplan::Joint& j : model.joints()) {
      Check(std::abs(j.axis.norm() - 1.0) < 1e-9, "joint '" + j.name + "': unit axis");
      Check(Finite(j.X_PJ), "joint '" + j.name + "': finite origin");
      Check(!(j.lower_rad > j.upper_rad), "joint '" + j.name + "': lower <= upper");
      Check(!std::isnan(j.lower_rad) && !std::isnan(j.upper_rad), "joint '" + j.name + "': limits are numbers");
    }
    Check(Finite(model.X_NT()), "finite tip transform");
    Check(Finite(srsplan::ForwardKinematics(model, Eigen::VectorXd::Zero(model.num_joints()))), "finite FK at q = 0");
    try {
      const srsplan::SrsStructure srs = srsplan::ExtractSrsStructure(model, 1e-4);
      Check(std::isfinite(srs.l1) && std::isfinite(srs.l2) && std::isfinite(srs.l3) && std::isfinite(srs.l4),
            "finite SRS lengths");
    } catch (const srsplan::ModelError&) {
      // Not an SRS arm: an answer, not a failure.
    }
  } catch (const srsplan::ModelError& e) {
    Check(std::string(e.what()).rfind(source + ": ", 0) == 0, std::string("a ModelError names the file: ") + e.what());
  }
  return 0;
}
