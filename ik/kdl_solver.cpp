// KDL adapter: every KDL and kdl_parser type stays in this file.
#include "ik/kdl_solver.h"

#include "ik/kdl_chain_internal.h"
#include "ik/solver_registry.h"

#include <chrono>
#include <optional>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

namespace srsplan {

struct KdlSolver::Chain {
  KDL::Chain chain;
  KDL::JntArray q_min, q_max;
};

namespace {

// Counts forward-kinematics calls: ChainIkSolverPos_NR_JL makes one per Newton iteration.
class CountingFkSolver : public KDL::ChainFkSolverPos_recursive {
 public:
  explicit CountingFkSolver(const KDL::Chain& chain) : KDL::ChainFkSolverPos_recursive(chain) {}
  int JntToCart(const KDL::JntArray& q_in, KDL::Frame& p_out, int segment = -1) override {
    ++calls;
    return KDL::ChainFkSolverPos_recursive::JntToCart(q_in, p_out, segment);
  }
  using KDL::ChainFkSolverPos_recursive::JntToCart;
  int calls{0};
};

// Per-thread KDL objects: KDL's solvers keep state and references, so each thread needs its own.
struct KdlWorkspace final : IkWorkspace {
  KdlWorkspace(const KDL::Chain& c, const KDL::JntArray& lower, const KDL::JntArray& upper, int max_iterations,
               double eps)
      : chain(c), fk(chain), vel(chain), q_min(lower), q_max(upper), q_init(c.getNrOfJoints()),
        q_out(c.getNrOfJoints()) {
    Configure(max_iterations, eps);
  }

  // KDL fixes maxiter and eps at construction: rebuild the solver only when they change.
  void Configure(int max_iterations, double new_eps) {
    if (!pos || max_iterations != maxiter || new_eps != eps) {
      pos.emplace(chain, q_min, q_max, fk, vel, static_cast<unsigned>(max_iterations), new_eps);
      maxiter = max_iterations;
      eps = new_eps;
    }
  }

  KDL::Chain chain;
  CountingFkSolver fk;
  KDL::ChainIkSolverVel_pinv vel;
  KDL::JntArray q_min, q_max, q_init, q_out;
  std::optional<KDL::ChainIkSolverPos_NR_JL> pos;
  int maxiter{0};
  double eps{0.0};
};

KDL::Frame ToKdl(const Eigen::Isometry3d& X) {
  KDL::Frame f;
  for (int r = 0; r < 3; ++r) {
    f.p(r) = X.translation()[r];
    for (int c = 0; c < 3; ++c) f.M(r, c) = X.linear()(r, c);
  }
  return f;
}

}  // namespace

KdlSolver::KdlSolver(const RobotModel& model, KdlSolverOptions options) : model_(model), options_(options) {
  auto chain = std::make_unique<Chain>();
  chain->chain = internal::BuildKdlChain(model, "KDL");
  const unsigned n = chain->chain.getNrOfJoints();
  chain->q_min.resize(n);
  chain->q_max.resize(n);
  for (unsigned i = 0; i < n; ++i) {
    chain->q_min(i) = model.lower_limits()[i];
    chain->q_max(i) = model.upper_limits()[i];
  }
  chain_ = std::move(chain);
}

KdlSolver::~KdlSolver() = default;

std::string KdlSolver::name() const { return KdlSolverName(); }

std::unique_ptr<IkWorkspace> KdlSolver::MakeWorkspace() const {
  return std::make_unique<KdlWorkspace>(chain_->chain, chain_->q_min, chain_->q_max, options_.max_iterations,
                                        options_.eps.value_or(1e-5));
}

void KdlSolver::Solve(const Eigen::Isometry3d& X_BT, const Eigen::Ref<const Eigen::VectorXd>& theta_init,
                      const IkOptions& options, IkWorkspace& workspace, IkResult* result) const {
  const auto start = std::chrono::steady_clock::now();
  if (!ValidateIkInput(model_, X_BT, theta_init, options, result)) {
    result->solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return;
  }
  auto& ws = static_cast<KdlWorkspace&>(workspace);
  const int max_iterations = options.max_iterations.value_or(options_.max_iterations);
  const double eps = options_.eps.value_or(std::min(options.position_tolerance_m, options.rotation_tolerance_rad));
  ws.Configure(max_iterations, eps);
  const int n = model_.num_joints();
  for (int i = 0; i < n; ++i) ws.q_init(static_cast<unsigned>(i)) = theta_init[i];
  ws.fk.calls = 0;
  const int rc = ws.pos->CartToJnt(ws.q_init, ToKdl(X_BT), ws.q_out);
  result->q.resize(n);
  for (int i = 0; i < n; ++i) result->q[i] = ws.q_out(static_cast<unsigned>(i));
  result->iterations = ws.fk.calls;
  if (rc >= 0 && result->q.allFinite() && !model_.WithinLimits(result->q)) {
    // KDL's joint-limited solver clamps its steps, but returns a seed outside the limits that already
    // meets eps as it is: not an answer inside the limits.
    result->status = IkStatus::kNoCandidateInLimits;
    result->reason = "KDL stopped outside the joint limits (the seed lies outside them and already meets eps)";
  } else if (rc >= 0 && result->q.allFinite()) {
    result->status = IkStatus::kSolved;
    result->reason = "";
  } else {
    result->status = IkStatus::kNoConvergence;
    result->reason = rc == KDL::SolverI::E_MAX_ITERATIONS_EXCEEDED
                         ? "KDL reached its iteration limit without meeting eps"
                         : "KDL's solver reported an error";
    if (!result->q.allFinite()) result->q = theta_init;
  }
  FillPoseError(model_, X_BT, result);
  result->solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace srsplan
