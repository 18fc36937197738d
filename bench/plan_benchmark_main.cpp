// srsplan_plan_benchmark: every projection x planner on the case (the tool held pointing down,
// a wall between start and goal), N seeded runs each; or, with --chart-ik N, the cost of the srs_chart
// space's IK over N chart samples of that case. Usage:
//   srsplan_plan_benchmark [--runs N] [--rrtconnect-runs N] [--other-runs N] [--time-limit S] [--no-wall]
//                          [--projections a,b] [--planners A,B] [--chart-ik N]
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "bench/chart_ik_benchmark.h"
#include "bench/plan_benchmark.h"
#include "bench/plan_benchmark_report.h"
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
  int chart_ik = 0;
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
    else if (a == "--chart-ik") chart_ik = std::stoi(next());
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
  if (chart_ik > 0) {
    const bench::ChartIkTiming t =
        bench::MeasureChartIk(model, plan_case.constraint, plan_case.start, plan_case.region, chart_ik, 1);
    std::printf("chart IK (%s, srs_chart on the start's branch): %d samples, %d solved, median %.2f us, p99 %.2f us, "
                "p99.9 %.2f us, max %.2f us; slowest 1000 re-timed (best of 3): max %.2f us\n",
                plan_case.name.c_str(), t.samples, t.solved, t.median_us, t.p99_us, t.p999_us, t.max_us, t.retimed_max_us);
    return 0;
  }
  const RobotGeometry geometry = RobotGeometry::FromModel(model);
  const CollisionWorld world(model, geometry, plan_case.obstacles);
  std::cout << "case " << plan_case.name << ", runs " << options.runs;
  if (options.rrtconnect_runs) std::cout << " (RRTConnect " << *options.rrtconnect_runs << ")";
  std::cout << ", time limit " << options.time_limit_s << " s, tolerance " << plan_case.constraint.tolerance
            << " (newton at OMPL's " << planner::OmplDefaultProjectionTolerance() << ")\n";
  // One planner at a time, its table printed as soon as it is done (a long run shows what it has).
  const std::vector<std::string> planners =
      options.planners.empty() ? planner::FeasibilityPlannerNames() : options.planners;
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
