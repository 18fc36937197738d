#include "bench/chart_ik_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "ik/srs_solver.h"
#include "ik/statistics.h"
#include "planner/constrained/srs_chart.h"

namespace srsplan::bench {

ChartIkTiming MeasureChartIk(const RobotModel& model, const planner::ToolConstraintSpec& constraint,
                             const Eigen::VectorXd& start, const std::optional<planner::ToolRegion>& region,
                             int samples, std::uint64_t seed) {
  if (auto bad = planner::ValidateToolConstraint(constraint)) throw std::invalid_argument(*bad);
  const SrsSolver solver(model);
  const auto branch = solver.BranchOf(start);
  if (!branch) throw std::invalid_argument("start: on a branch boundary (a bend is zero)");
  const planner::ToolConstraintFunction f(model, constraint);
  const planner::SrsChart chart(solver, f, *branch, start, region, {start});
  auto ws = chart.MakeWorkspace();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int size = chart.size();
  std::vector<double> states(static_cast<std::size_t>(samples) * static_cast<std::size_t>(size));
  for (int n = 0; n < samples; ++n) {
    double* x = states.data() + static_cast<std::size_t>(n) * static_cast<std::size_t>(size);
    for (std::size_t i = 0; i < chart.coordinates().size(); ++i) {
      const planner::ChartCoordinate& c = chart.coordinates()[i];
      double* v = x + chart.slot(static_cast<int>(i));
      switch (c.kind) {
        case planner::ChartCoordinateKind::kLength:
          *v = c.radial ? std::sqrt(c.lower * c.lower + (c.upper * c.upper - c.lower * c.lower) * unit(rng))
                        : c.lower + (c.upper - c.lower) * unit(rng);
          break;
        case planner::ChartCoordinateKind::kBoundedAngle: *v = c.lower + (c.upper - c.lower) * unit(rng); break;
        case planner::ChartCoordinateKind::kAngle: *v = -M_PI + 2.0 * M_PI * unit(rng); break;
        case planner::ChartCoordinateKind::kQuaternion: {
          Eigen::Quaterniond w(normal(rng), normal(rng), normal(rng), normal(rng));
          w.normalize();
          v[0] = w.w();
          v[1] = w.x();
          v[2] = w.y();
          v[3] = w.z();
          break;
        }
      }
    }
  }
  Eigen::VectorXd q(model.num_joints());
  using Clock = std::chrono::steady_clock;
  auto time_one = [&](int n, bool* ok) {
    const double* x = states.data() + static_cast<std::size_t>(n) * static_cast<std::size_t>(size);
    const auto t0 = Clock::now();
    *ok = chart.Solve(x, ws, q);
    return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  };
  ChartIkTiming out;
  out.samples = samples;
  std::vector<double> us(static_cast<std::size_t>(samples));
  for (int n = 0; n < samples; ++n) {
    bool ok = false;
    us[static_cast<std::size_t>(n)] = time_one(n, &ok);
    if (ok) ++out.solved;
  }
  std::vector<int> order(static_cast<std::size_t>(samples));
  for (int n = 0; n < samples; ++n) order[static_cast<std::size_t>(n)] = n;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return us[static_cast<std::size_t>(a)] > us[static_cast<std::size_t>(b)]; });
  for (std::size_t k = 0; k < std::min<std::size_t>(1000, order.size()); ++k) {
    double best = std::numeric_limits<double>::infinity();
    for (int rep = 0; rep < 3; ++rep) {
      bool ok = false;
      best = std::min(best, time_one(order[k], &ok));
    }
    out.retimed_max_us = std::max(out.retimed_max_us, best);
  }
  std::vector<double> sorted = us;
  std::sort(sorted.begin(), sorted.end());
  if (!sorted.empty()) {
    out.median_us = Percentile(sorted, 0.5);
    out.p99_us = Percentile(sorted, 0.99);
    out.p999_us = Percentile(sorted, 0.999);
    out.max_us = sorted.back();
  }
  return out;
}

}  // namespace srsplan::bench
