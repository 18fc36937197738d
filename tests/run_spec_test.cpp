// planner::Validate on RunSpecs filled directly (as a library user fills them), each with one thing a
// whole run cannot do, and RunPipeline refusing them by the field.
#include <gtest/gtest.h>

#include "planner/run_pipeline.h"
#include "planner/simulation_spec.h"
#include "tests/test_support.h"

namespace srsplan::planner {
namespace {

using srsplan::testing::Iiwa;

RunSpec Circle() {
  RunSpec spec;
  spec.name = "circle";
  spec.model = &Iiwa();
  spec.initial_joints = Eigen::VectorXd::Zero(7);
  spec.initial_joints << 0.5, 0.6, 0, -1.4, 0, 1.1, 0;
  SolverRunSpec srs;
  srs.label = "srs";
  srs.config.name = "srs";
  spec.solvers.push_back(srs);
  CircleTask c;
  c.radius_m = 0.05;
  c.points_per_cycle = 20;
  spec.task = c;
  return spec;
}

std::string FieldOf(const RunSpec& spec) {
  const auto p = Validate(spec);
  return p ? p->field : std::string("(valid)");
}

TEST(Validate, ACompleteSpecIsValid) { EXPECT_EQ(FieldOf(Circle()), "(valid)"); }

TEST(Validate, EachWholeRunCheckNamesItsField) {
  {
    RunSpec s = Circle();
    s.solvers.front().q0_auto = true;
    EXPECT_EQ(FieldOf(s), "solvers.srs.q0");
    s.scene = SceneSpec{};
    EXPECT_EQ(FieldOf(s), "(valid)");
  }
  {
    RunSpec s = Circle();
    s.simulate = SimulationSpec{};
    EXPECT_EQ(FieldOf(s), "simulate.enabled") << "a circle is not a screw task";
    s.task = ScrewTask{};
    EXPECT_EQ(FieldOf(s), "(valid)");
  }
  {
    RunSpec s = Circle();
    auto& c = std::get<CircleTask>(s.task);
    c.points_per_cycle = 100000;
    c.cycles = 101;  // 10,100,000 points
    EXPECT_EQ(FieldOf(s), "task");
    c.cycles = 100;  // 10,000,000: the bound itself
    EXPECT_EQ(FieldOf(s), "(valid)");
  }
  {
    RunSpec s = Circle();
    s.solvers.clear();
    EXPECT_EQ(FieldOf(s), "solvers");
  }
  {
    RunSpec s = Circle();
    s.initial_joints = Eigen::VectorXd::Zero(6);
    EXPECT_EQ(FieldOf(s), "initial_joints");
  }
  {
    RunSpec s = Circle();
    s.scene = SceneSpec{};
    Obstacle box;
    box.name = "box";
    box.shape = ObstacleShape::kBox;
    box.size_m = Eigen::Vector3d(0.4, 0.04, 1e308);
    s.scene->obstacles.push_back(box);
    EXPECT_EQ(FieldOf(s), "scene.obstacles[0].box.size_m[2]");
    s.scene->obstacles[0].size_m.z() = 0.6;
    s.scene->obstacles[0].X_BO.translation().x() = -1e308;
    EXPECT_EQ(FieldOf(s), "scene.obstacles[0].position_m[0]");
  }
}

TEST(Validate, APlanHasProjectionsAndNoPhysicsCheck) {
  RunSpec s = Circle();
  s.solvers.clear();
  s.plan = PlanTaskSpec{};
  s.plan->request.constraint.axis_B = Eigen::Vector3d(0, 0, -1);
  EXPECT_EQ(FieldOf(s), "(valid)");
  s.plan->projections.clear();
  EXPECT_EQ(FieldOf(s), "task.projections");
  s.plan->projections = {Projection::kSrs};
  s.simulate = SimulationSpec{};
  EXPECT_EQ(FieldOf(s), "simulate.enabled");
}

TEST(Validate, RunPipelineRefusesAnInvalidSpecByItsFieldBeforeAnyStep) {
  RunSpec s = Circle();
  s.simulate = SimulationSpec{};
  try {
    RunPipeline(s);
    ADD_FAILURE() << "expected RunSpecError";
  } catch (const RunSpecError& e) {
    EXPECT_EQ(e.field(), "simulate.enabled");
    EXPECT_STREQ(e.what(), "the physics world plays screw tasks only (task.kind: screw)");
  }
}

}  // namespace
}  // namespace srsplan::planner
