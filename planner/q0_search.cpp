#include "planner/q0_search.h"

#include <cmath>
#include <limits>

#include "ik/srs_solver.h"
#include "planner/path_runner.h"
#include "scene/trajectory_clearance.h"

namespace srsplan::planner {
namespace {

constexpr double kNoPath = -std::numeric_limits<double>::infinity();

// The path's minimum point clearance with the SRS IK started from q0, or -inf when a point fails.
class Evaluator {
 public:
  Evaluator(const SolverConfig& config, const RobotModel& model, const CartesianPath& path,
            const Eigen::VectorXd& theta_init, const IkOptions& ik, const CollisionWorld& world)
      : config_(config), model_(model), path_(path), theta_init_(theta_init), ik_(ik), world_(world),
        workspace_(world.MakeWorkspace()) {
    options_.check_motion = false;
    options_.mesh_at_closest = false;
  }

  double Score(const Eigen::VectorXd& q0) {
    ++evaluations;
    SolverConfig c = config_;
    c.srs.q0 = q0;
    const auto solver = MakeSolver(c, model_);
    PathRunOptions run;
    run.ik = ik_;
    const PathSolution solution = SolvePath(*solver, path_, theta_init_, run);
    qs_.clear();
    for (const auto& p : solution.points) {
      if (!p.solved() || !model_.WithinLimits(p.q, 1e-9)) return kNoPath;
      qs_.push_back(p.q);
    }
    return CheckTrajectory(world_, qs_, options_, *workspace_).min_clearance_m;
  }

  int evaluations{0};

 private:
  const SolverConfig& config_;
  const RobotModel& model_;
  const CartesianPath& path_;
  const Eigen::VectorXd& theta_init_;
  const IkOptions& ik_;
  const CollisionWorld& world_;
  std::unique_ptr<CollisionWorld::Workspace> workspace_;
  TrajectoryCheckOptions options_;
  std::vector<Eigen::VectorXd> qs_;
};

}  // namespace

Q0SearchResult SearchQ0ForClearance(const SolverConfig& config, const RobotModel& model, const CartesianPath& path,
                                    const Eigen::VectorXd& theta_init, const IkOptions& ik,
                                    const CollisionWorld& world, const Q0SearchOptions& options) {
  Evaluator evaluate(config, model, path, theta_init, ik, world);
  Q0SearchResult out;
  out.q0 = config.srs.q0.value_or(Eigen::VectorXd::Zero(model.num_joints()));
  out.swivel_rad = std::numeric_limits<double>::quiet_NaN();
  out.baseline_min_clearance_m = evaluate.Score(out.q0);
  out.min_clearance_m = out.baseline_min_clearance_m;
  if (path.X_BT.empty()) {
    out.evaluations = evaluate.evaluations;
    return out;
  }

  // The candidate of swivel phi: the configuration at the first pose with its elbow there.
  SrsSolverOptions exact = config.srs;
  exact.exact_fixed_point = true;
  exact.fallback_q0.clear();
  const SrsSolver placer(model, exact);
  auto ws = placer.MakeWorkspace();
  const Eigen::Isometry3d& X0 = path.X_BT.front();
  auto candidate = [&](double phi, Eigen::VectorXd* q0) {
    IkResult r;
    placer.SolveFrom(placer.InitialStateFromSwivel(X0, phi), X0, theta_init, ik, *ws, &r);
    if (!r.solved()) return false;
    *q0 = r.q;
    return true;
  };
  double best_phi = 0.0, best = kNoPath;
  Eigen::VectorXd best_q0, q0;
  auto consider = [&](double phi) {
    if (!candidate(phi, &q0)) return kNoPath;
    const double score = evaluate.Score(q0);
    if (score > best) {
      best = score;
      best_phi = phi;
      best_q0 = q0;
    }
    return score;
  };
  const int n = std::max(1, options.coarse_samples);
  const double step = 2 * M_PI / n;
  for (int k = 0; k < n; ++k) consider(-M_PI + k * step);
  if (best > kNoPath) {
    // Golden-section search on [best - step, best + step] (the coarse grid brackets the maximum).
    constexpr double kInvPhi = 0.6180339887498949;
    double a = best_phi - step, b = best_phi + step;
    double c = b - kInvPhi * (b - a), d = a + kInvPhi * (b - a);
    double fc = consider(c), fd = consider(d);
    for (int i = 2; i < options.refine_steps; ++i) {
      if (fc >= fd) {
        b = d;
        d = c;
        fd = fc;
        c = b - kInvPhi * (b - a);
        fc = consider(c);
      } else {
        a = c;
        c = d;
        fc = fd;
        d = a + kInvPhi * (b - a);
        fd = consider(d);
      }
    }
  }
  out.evaluations = evaluate.evaluations;
  if (best > out.baseline_min_clearance_m) {
    out.q0 = best_q0;
    out.swivel_rad = std::remainder(best_phi, 2 * M_PI);
    out.min_clearance_m = best;
    out.improved = true;
  }
  return out;
}

}  // namespace srsplan::planner
