#include "planner/scenario/run_inputs.h"

#include "ik/package_path.h"
#include "planner/simulation_spec.h"

namespace srsplan::scenario {


std::vector<std::string> RunInputs(const Scenario& s) {
  std::vector<std::string> inputs{s.file, s.robot.urdf};
  for (const auto& dir : SplitSearchPath(s.robot.package_path)) inputs.push_back(dir);
  if (s.model) {
    for (const Shape& shape : s.model->shapes()) {
      if (!shape.mesh_path.empty()) inputs.push_back(shape.mesh_path);
    }
  }
  if (!s.scene_file.empty()) inputs.push_back(s.scene_file);
  if (s.spec.scene) {
    for (const Obstacle& o : s.spec.scene->obstacles) {
      if (!o.mesh_file.empty()) inputs.push_back(o.mesh_file);
    }
  }
  if (s.spec.simulate) {
    inputs.push_back(s.spec.simulate->gripper_urdf);
    inputs.push_back(s.spec.simulate->bolt_urdf);
  }
  return inputs;
}

std::vector<std::string> RunInputs(const ScenarioPlan& plan) {
  std::vector<std::string> inputs{plan.file};
  for (const Scenario& s : plan.runs) {
    for (auto& i : RunInputs(s)) inputs.push_back(std::move(i));
  }
  return inputs;
}

}  // namespace srsplan::scenario
