// srsplan_plan_benchmark: every projection x planner on the case (the tool held pointing down,
// a wall between start and goal), N seeded runs each. Usage:
//   srsplan_plan_benchmark [--runs N] [--rrtconnect-runs N] [--other-runs N] [--time-limit S] [--no-wall]
//                          [--projections a,b] [--planners A,B]
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "bench/plan_benchmark.h"
#include "scene/collision_world.h"
#include "scene/robot_geometry.h"

namespace {
std::vector<std::string> Split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace srsplan;
  bench::PlanBenchmarkOptions options;
  bool wall = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "srsplan_plan_benchmark: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--runs") options.runs = std::stoi(next());
    else if (a == "--rrtconnect-runs") options.rrtconnect_runs = std::stoi(next());
    else if (a == "--other-runs") options.other_runs = std::stoi(next());
    else if (a == "--time-limit") options.time_limit_s = std::stod(next());
    else if (a == "--no-wall") wall = false;
    else if (a == "--planners") options.planners = Split(next());
    else if (a == "--projections") {
      for (const auto& name : Split(next())) {
        auto p = planner::ParseProjection(name);
        if (!p) {
          std::cerr << "srsplan_plan_benchmark: unknown projection '" << name << "'\n";
          return 2;
        }
        options.projections.push_back(*p);
      }
    } else {
      std::cerr << "srsplan_plan_benchmark: unknown option " << a << "\n";
      return 2;
    }
  }
  const RobotModel model = RobotModel::FromUrdfFile(SRSPLAN_SOURCE_DIR "/meshes/iiwa14/urdf/iiwa14.urdf");
  const bench::PlanCase plan_case = bench::WallCase(model, wall);
  const RobotGeometry geometry = RobotGeometry::FromModel(model);
  const CollisionWorld world(model, geometry, plan_case.obstacles);
  std::cout << "case " << plan_case.name << ", runs " << options.runs;
  if (options.rrtconnect_runs) std::cout << " (RRTConnect " << *options.rrtconnect_runs << ")";
  std::cout << ", time limit " << options.time_limit_s << " s, tolerance " << plan_case.constraint.tolerance
            << " (newton at OMPL's " << planner::OmplDefaultProjectionTolerance() << ")\n";
  // One planner at a time, its table printed as soon as it is done (a long run shows what it has).
  const std::vector<std::string> planners =
      options.planners.empty() ? planner::ConstrainedPlannerNames() : options.planners;
  for (const std::string& name : planners) {
    bench::PlanBenchmarkOptions one = options;
    one.planners = {name};
    if (name != "RRTConnect" && options.other_runs) one.runs = *options.other_runs;
    const auto cells = bench::RunPlanBenchmark(model, &world, plan_case, one, isatty(2) ? &std::cerr : nullptr);
    bench::PrintPlanTable(cells, std::cout);
    std::cout << std::flush;
  }
  return 0;
}
