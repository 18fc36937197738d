// TRAC-IK adapter (Beeson & Ames, Humanoids 2015), written from the paper: every KDL and NLopt type
// stays in this file.
#include "ik/trac_ik_solver.h"

#include "ik/kdl_chain_internal.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <nlopt.hpp>

#include "ik/joint_sampling.h"
#include "ik/kinematics.h"
#include "ik/solver_registry.h"

namespace srsplan {

namespace internal {
struct TracIkData {
  KDL::Chain chain;
  const RobotModel* model{nullptr};            // random restarts sample its ranges (ik/joint_sampling.h)
  Eigen::VectorXd lower, upper;                // joint limits, +-inf for continuous joints
  std::vector<double> lower_bounds, upper_bounds;  // the limits as NLopt takes them
};
}  // namespace internal

namespace {

using Clock = std::chrono::steady_clock;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// A Newton attempt ends (and restarts from random joints) when a step moves no joint by more than
// this, TRAC-IK's eps in joint space: a local minimum, or a step that only pushes into joint limits
// (the paper's KDL-RR) ...
constexpr double kNewtonStallStep_rad = 1e-5;
// ... or after this many steps without converging (converging attempts need 10 at the median on the
// iiwa; an attempt still going at 30 is usually crawling along a joint limit).
constexpr int kNewtonAttemptSteps = 30;
// An SLSQP attempt ends when its steps fall below this or after this many evaluations.
constexpr double kSqpStepTolerance_rad = 1e-9;
constexpr int kSqpAttemptEvaluations = 100;
// The calling thread yields this many times waiting for the helper to stop before it sleeps.
constexpr int kHelperSpins = 64;
// Two solutions closer than this on every joint are the same solution.
constexpr double kDuplicateTolerance_rad = 1e-4;

// The target of one solve and the per-axis acceptance of the own criterion.
struct Target {
  Eigen::Vector3d p_BT{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d R_BT{Eigen::Matrix3d::Identity()};
  Vector6d accept{Vector6d::Zero()};  // max(bound_i, eps_i), target frame
  Vector6d bounds{Vector6d::Zero()};
  bool has_bounds{false};
};

struct TwistError {
  Vector6d e_B;         // error twist toward the target in the base frame, bounds' dead zone applied
  double squared_norm;  // the SQP-SS objective: sum of squares of the dead-zoned error
  bool accepted;        // every target-frame component within max(bound_i, eps_i)
};

// Twist error of the current tip pose C against the target T, KDL::diff's convention: (p_T - p_C,
// rotation vector of R_T R_C^T), in the base frame. The own criterion and the bounds read it in the
// target frame; components inside their bound count as zero error.
TwistError ComputeTwistError(const Target& t, const Eigen::Vector3d& p_BC, const Eigen::Matrix3d& R_BC) {
  TwistError out;
  const Eigen::AngleAxisd aa(t.R_BT * R_BC.transpose());
  out.e_B.head<3>() = t.p_BT - p_BC;
  out.e_B.tail<3>() = aa.angle() * aa.axis();
  Vector6d e_T;
  e_T.head<3>() = t.R_BT.transpose() * out.e_B.head<3>();
  e_T.tail<3>() = t.R_BT.transpose() * out.e_B.tail<3>();
  out.accepted = (e_T.cwiseAbs().array() <= t.accept.array()).all();
  if (t.has_bounds) {
    for (int i = 0; i < 6; ++i) e_T[i] -= std::clamp(e_T[i], -t.bounds[i], t.bounds[i]);
    out.e_B.head<3>() = t.R_BT * e_T.head<3>();
    out.e_B.tail<3>() = t.R_BT * e_T.tail<3>();
  }
  out.squared_norm = e_T.squaredNorm();
  return out;
}

// State of one solve shared by both sides: the target, the stop flag, the work count and the found set.
struct Search {
  Target target;
  Eigen::VectorXd theta_init;
  Clock::time_point deadline;
  long max_evaluations{-1};  // < 0: no cap
  bool speed{true};

  std::atomic<bool> stop{false};
  std::atomic<bool> cap_reached{false};
  std::atomic<long> evaluations{0};

  std::mutex found_mutex;
  std::vector<Eigen::VectorXd> found;  // a pool: the first num_found entries are this solve's
  std::size_t num_found{0};

  bool ShouldStop() {
    if (stop.load(std::memory_order_acquire)) return true;
    if (Clock::now() >= deadline) {
      stop.store(true, std::memory_order_release);
      return true;
    }
    return false;
  }

  // Counts one FK evaluation (a Newton step or an SQP objective call); false once the cap is spent.
  bool Count() {
    const long k = evaluations.fetch_add(1, std::memory_order_relaxed) + 1;
    if (max_evaluations >= 0 && k > max_evaluations) {
      cap_reached.store(true, std::memory_order_relaxed);
      stop.store(true, std::memory_order_release);
      return false;
    }
    return true;
  }

  void Record(const Eigen::VectorXd& q) {
    std::lock_guard<std::mutex> lock(found_mutex);
    for (std::size_t i = 0; i < num_found; ++i) {
      if ((found[i] - q).cwiseAbs().maxCoeff() < kDuplicateTolerance_rad) return;
    }
    if (num_found < found.size()) {
      found[num_found] = q;
    } else {
      found.push_back(q);
    }
    ++num_found;
    if (speed) stop.store(true, std::memory_order_release);
  }
};

// The lowest-error iterate one side has seen, the answer when nothing is found.
struct BestIterate {
  Eigen::VectorXd q;
  double squared_error{std::numeric_limits<double>::infinity()};
  void Offer(const Eigen::VectorXd& candidate, double squared) {
    if (squared < squared_error) {
      squared_error = squared;
      q = candidate;
    }
  }
};

void RandomJoints(const internal::TracIkData& d, std::mt19937_64& rng, Eigen::VectorXd* q) {
  SampleJointsUniform(*d.model, rng, q);
}

// KDL-RR: KDL's joint-limited pseudoinverse Newton iteration with random restarts.
class NewtonSide {
 public:
  explicit NewtonSide(const internal::TracIkData& d)
      : data_(d), chain_(d.chain), fk_(chain_), vel_(chain_), q_(chain_.getNrOfJoints()),
        dq_(chain_.getNrOfJoints()), q_next_(static_cast<Eigen::Index>(chain_.getNrOfJoints())) {
    best.q.resize(q_next_.size());
  }

  void Reset(std::uint64_t seed) {
    rng_.seed(seed);
    best.squared_error = std::numeric_limits<double>::infinity();
  }
  void StartAt(const Eigen::VectorXd& q0) { q_.data = q0.cwiseMax(data_.lower).cwiseMin(data_.upper); }
  void StartRandom() { RandomJoints(data_, rng_, &q_.data); }

  // One attempt from the current start; false once the search has stopped.
  bool Attempt(Search& s) {
    for (int step = 0; step < kNewtonAttemptSteps; ++step) {
      if (s.ShouldStop() || !s.Count()) return false;
      fk_.JntToCart(q_, frame_);
      const Eigen::Vector3d p(frame_.p.x(), frame_.p.y(), frame_.p.z());
      Eigen::Matrix3d R;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) R(r, c) = frame_.M(r, c);
      }
      const TwistError e = ComputeTwistError(s.target, p, R);
      best.Offer(q_.data, e.squared_norm);
      if (e.accepted) {
        s.Record(q_.data);
        return !s.ShouldStop();
      }
      const KDL::Twist twist(KDL::Vector(e.e_B[0], e.e_B[1], e.e_B[2]), KDL::Vector(e.e_B[3], e.e_B[4], e.e_B[5]));
      if (vel_.CartToJnt(q_, twist, dq_) < 0) return true;  // SVD failed: restart
      q_next_ = (q_.data + dq_.data).cwiseMax(data_.lower).cwiseMin(data_.upper);
      const double moved = (q_next_ - q_.data).cwiseAbs().maxCoeff();
      q_.data = q_next_;
      if (!(moved >= kNewtonStallStep_rad)) return true;  // stalled (or NaN): restart
    }
    return true;
  }

  BestIterate best;

 private:
  const internal::TracIkData& data_;
  KDL::Chain chain_;  // KDL's solvers keep references to their chain: each workspace holds its own
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainIkSolverVel_pinv vel_;
  KDL::JntArray q_, dq_;
  Eigen::VectorXd q_next_;
  KDL::Frame frame_;
  std::mt19937_64 rng_;
};

// SQP-SS: NLopt's SLSQP on the sum of squared twist errors within the joint bounds, random restarts.
class SqpSide {
 public:
  SqpSide(const RobotModel& model, const internal::TracIkData& d)
      : model_(model), data_(d), opt_(nlopt::LD_SLSQP, static_cast<unsigned>(model.num_joints())),
        x_(static_cast<std::size_t>(model.num_joints())), q_(model.num_joints()), J_(6, model.num_joints()) {
    opt_.set_lower_bounds(d.lower_bounds);
    opt_.set_upper_bounds(d.upper_bounds);
    opt_.set_min_objective(&SqpSide::Objective, this);
    opt_.set_xtol_abs(kSqpStepTolerance_rad);
    opt_.set_maxeval(kSqpAttemptEvaluations);
    best.q.resize(model.num_joints());
  }
  SqpSide(const SqpSide&) = delete;
  SqpSide& operator=(const SqpSide&) = delete;

  void Reset(std::uint64_t seed) {
    rng_.seed(seed);
    best.squared_error = std::numeric_limits<double>::infinity();
  }
  void StartAt(const Eigen::VectorXd& q0) {
    q_ = q0.cwiseMax(data_.lower).cwiseMin(data_.upper);
    Eigen::Map<Eigen::VectorXd>(x_.data(), q_.size()) = q_;
  }
  void StartRandom() {
    RandomJoints(data_, rng_, &q_);
    Eigen::Map<Eigen::VectorXd>(x_.data(), q_.size()) = q_;
  }

  // One local optimisation from the current start; false once the search has stopped.
  bool Attempt(Search& s) {
    search_ = &s;
    double f = 0.0;
    // The objective ends a run with force_stop (a solution, the deadline, the cap), which the C++ API
    // reports as nlopt::forced_stop. SLSQP's other failures end the attempt like a local minimum does.
    try {
      opt_.optimize(x_, f);
    } catch (const nlopt::forced_stop&) {
    } catch (const nlopt::roundoff_limited&) {
    } catch (const std::runtime_error&) {  // NLOPT_FAILURE, e.g. SLSQP's least-squares subproblem
    }
    search_ = nullptr;
    return !s.ShouldStop();
  }

  BestIterate best;

 private:
  static double Objective(unsigned n, const double* x, double* grad, void* data) {
    auto& self = *static_cast<SqpSide*>(data);
    Search& s = *self.search_;
    if (s.ShouldStop() || !s.Count()) {
      self.opt_.force_stop();
      if (grad) std::fill(grad, grad + n, 0.0);
      return std::numeric_limits<double>::max();
    }
    self.q_ = Eigen::Map<const Eigen::VectorXd>(x, n).cwiseMax(self.data_.lower).cwiseMin(self.data_.upper);
    const Eigen::Isometry3d X_BC = ForwardKinematics(self.model_, self.q_);
    const TwistError e = ComputeTwistError(s.target, X_BC.translation(), X_BC.linear());
    self.best.Offer(self.q_, e.squared_norm);
    if (e.accepted) {
      s.Record(self.q_);
      self.opt_.force_stop();
    }
    if (grad) {
      // d(|dp|^2 + theta^2)/dq = -2 J^T e exactly (theta = |rotation vector|); with bounds, approximate.
      GeometricJacobian(self.model_, self.q_, &self.J_);
      Eigen::Map<Eigen::VectorXd>(grad, n).noalias() = -2.0 * self.J_.transpose() * e.e_B;
    }
    return e.squared_norm;
  }

  const RobotModel& model_;
  const internal::TracIkData& data_;
  nlopt::opt opt_;
  std::vector<double> x_;
  Eigen::VectorXd q_;
  Jacobian J_;
  std::mt19937_64 rng_;
  Search* search_{nullptr};
};

double Manip2(const Jacobian& J) {
  // sigma_min / sigma_max from the eigenvalues of J J^T (the squared singular values).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(J * J.transpose(), Eigen::EigenvaluesOnly);
  const double lo = std::max(0.0, eig.eigenvalues()[0]);
  const double hi = eig.eigenvalues()[5];
  return hi > 0.0 ? std::sqrt(lo / hi) : 0.0;
}

void CheckOptions(const TracIkOptions& o) {
  auto fail = [](const std::string& field, const std::string& expected, double got) {
    std::ostringstream os;
    os << "TracIkOptions." << field << ": expected " << expected << ", got " << got;
    throw std::invalid_argument(os.str());
  };
  if (!(o.timeout_s > 0.0) || !std::isfinite(o.timeout_s)) fail("timeout_s", "a positive number of seconds", o.timeout_s);
  if (!(o.eps > 0.0) || !std::isfinite(o.eps)) fail("eps", "a positive number", o.eps);
  for (std::size_t i = 0; i < o.bounds.size(); ++i) {
    if (!(o.bounds[i] >= 0.0)) fail("bounds[" + std::to_string(i) + "]", "a number >= 0", o.bounds[i]);
  }
  if (o.workers != 1 && o.workers != 2) fail("workers", "1 or 2", o.workers);
  if (o.max_work && *o.max_work <= 0) fail("max_work", "a positive number", *o.max_work);
}

}  // namespace

const char* to_string(TracIkSolveType type) {
  switch (type) {
    case TracIkSolveType::kSpeed: return "speed";
    case TracIkSolveType::kDistance: return "distance";
    case TracIkSolveType::kManip1: return "manip1";
    case TracIkSolveType::kManip2: return "manip2";
  }
  return "unknown";
}

struct TracIkWorkspace::Impl {
  Impl(const TracIkSolver& solver, const internal::TracIkData& d)
      : owner(&solver), workers(solver.options().workers), newton(d), sqp(solver.model(), d) {
    search.theta_init.resize(solver.model().num_joints());
    J.resize(6, solver.model().num_joints());
    if (workers == 2) helper = std::thread([this] { HelperLoop(); });
  }

  ~Impl() {
    if (!helper.joinable()) return;
    {
      std::lock_guard<std::mutex> lock(mutex);
      quit = true;
    }
    wake.notify_one();
    helper.join();
  }

  // Runs both sides until the search stops (a solution in Speed mode, the deadline or the cap).
  void Run(std::uint64_t seed) {
    newton.Reset(seed);
    sqp.Reset(seed ^ 0x9E3779B97F4A7C15ULL);
    newton.StartAt(search.theta_init);
    sqp.StartAt(search.theta_init);
    if (workers == 1) {
      // Cooperative: whole attempts in turn, so the sequence depends only on the inputs.
      bool go = true;
      while (go) {
        go = newton.Attempt(search);
        newton.StartRandom();
        if (go) go = sqp.Attempt(search);
        sqp.StartRandom();
      }
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mutex);
      posted = true;
    }
    wake.notify_one();
    {
      // However the Newton side ends (normally or by an exception), stop the helper and wait for it
      // before leaving: it works on `search`, which the next Solve reuses.
      struct StopHelperOnExit {
        Impl* self;
        ~StopHelperOnExit() { self->StopAndWaitForHelper(); }
      } stop_helper{this};
      while (newton.Attempt(search)) newton.StartRandom();
    }
    if (helper_error) std::rethrow_exception(std::exchange(helper_error, nullptr));
  }

  void StopAndWaitForHelper() {
    search.stop.store(true, std::memory_order_release);
    {
      // A job the helper has not picked up yet is withdrawn; one it is running stops at its next
      // objective evaluation, microseconds away: spin briefly, then sleep (a helper preempted on a
      // busy machine gets the core back sooner than by spinning against it).
      std::lock_guard<std::mutex> lock(mutex);
      posted = false;
    }
    for (int spin = 0; spin < kHelperSpins && helper_busy.load(std::memory_order_acquire); ++spin) {
      std::this_thread::yield();
    }
    if (helper_busy.load(std::memory_order_acquire)) {
      std::unique_lock<std::mutex> lock(mutex);
      done.wait(lock, [this] { return !helper_busy.load(std::memory_order_acquire); });
    }
  }

  void HelperLoop() {
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex);
        wake.wait(lock, [this] { return posted || quit; });
        if (quit) return;
        posted = false;
        helper_busy.store(true, std::memory_order_relaxed);
      }
      // Anything thrown (bad_alloc, a bug) is handed to the calling thread, which rethrows it.
      try {
        while (sqp.Attempt(search)) sqp.StartRandom();
      } catch (...) {
        helper_error = std::current_exception();
        search.stop.store(true, std::memory_order_release);
      }
      {
        std::lock_guard<std::mutex> lock(mutex);
        helper_busy.store(false, std::memory_order_release);
      }
      done.notify_one();
    }
  }

  const TracIkSolver* owner;
  const int workers;
  Search search;
  NewtonSide newton;
  SqpSide sqp;

  std::mutex mutex;
  std::condition_variable wake;  // the helper waits here for a job
  std::condition_variable done;  // the caller waits here for the helper to finish one
  bool posted{false};  // guarded by mutex
  bool quit{false};    // guarded by mutex
  std::atomic<bool> helper_busy{false};
  std::exception_ptr helper_error;
  Jacobian J;  // scratch of the Manip scores
  std::thread helper;  // last: started once everything it uses exists
};

TracIkWorkspace::TracIkWorkspace(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TracIkWorkspace::~TracIkWorkspace() = default;

std::vector<Eigen::VectorXd> TracIkWorkspace::found_solutions() const {
  const Search& s = impl_->search;
  return {s.found.begin(), s.found.begin() + static_cast<std::ptrdiff_t>(s.num_found)};
}

TracIkSolver::TracIkSolver(const RobotModel& model, TracIkOptions options) : model_(model), options_(options) {
  CheckOptions(options_);
  auto data = std::make_unique<internal::TracIkData>();
  data->chain = internal::BuildKdlChain(model, "TRAC-IK");
  const int n = model.num_joints();
  data->lower = model.lower_limits();
  data->upper = model.upper_limits();
  data->model = &model;
  data->lower_bounds.assign(data->lower.data(), data->lower.data() + n);
  data->upper_bounds.assign(data->upper.data(), data->upper.data() + n);
  data_ = std::move(data);
}

TracIkSolver::~TracIkSolver() = default;

std::string TracIkSolver::name() const { return TracIkSolverName(options_.solve_type); }

std::unique_ptr<TracIkWorkspace> TracIkSolver::MakeTracIkWorkspace() const {
  return std::unique_ptr<TracIkWorkspace>(new TracIkWorkspace(std::make_unique<TracIkWorkspace::Impl>(*this, *data_)));
}

std::unique_ptr<IkWorkspace> TracIkSolver::MakeWorkspace() const { return MakeTracIkWorkspace(); }

void TracIkSolver::Solve(const Eigen::Isometry3d& X_BT, const Eigen::Ref<const Eigen::VectorXd>& theta_init,
                         const IkOptions& options, IkWorkspace& workspace, IkResult* result) const {
  const auto start = Clock::now();
  auto finish = [&] { result->solve_time_s = std::chrono::duration<double>(Clock::now() - start).count(); };
  if (!ValidateIkInput(model_, X_BT, theta_init, options, result)) return finish();
  auto* ws = dynamic_cast<TracIkWorkspace*>(&workspace);
  const double timeout_s = options.timeout_s.value_or(options_.timeout_s);
  const char* invalid = nullptr;
  if (!ws || ws->impl_->owner != this) {
    invalid = "the workspace was made by another solver";
  } else if (!(timeout_s > 0.0) || !std::isfinite(timeout_s)) {
    invalid = "IkOptions.timeout_s must be a positive number of seconds";
  } else if (options.max_iterations && *options.max_iterations <= 0) {
    invalid = "IkOptions.max_iterations must be positive";
  } else if (!(options.position_tolerance_m > 0.0) || !(options.rotation_tolerance_rad > 0.0)) {
    invalid = "IkOptions tolerances must be positive";
  }
  if (invalid) {
    result->status = IkStatus::kInvalidInput;
    result->reason = invalid;
    result->q = theta_init;
    result->iterations = 0;
    FillPoseError(model_, X_BT, result);
    return finish();
  }

  TracIkWorkspace::Impl& w = *ws->impl_;
  Search& s = w.search;
  s.target.p_BT = X_BT.translation();
  s.target.R_BT = X_BT.linear();
  const double norm_to_axis = options_.fit_eps_to_norms ? 1.0 / std::sqrt(3.0) : 1.0;
  const double eps_lin = std::min(options_.eps, options.position_tolerance_m * norm_to_axis);
  const double eps_ang = std::min(options_.eps, options.rotation_tolerance_rad * norm_to_axis);
  s.target.has_bounds = false;
  for (int i = 0; i < 6; ++i) {
    s.target.bounds[i] = options_.bounds[static_cast<std::size_t>(i)];
    s.target.accept[i] = std::max(s.target.bounds[i], i < 3 ? eps_lin : eps_ang);
    s.target.has_bounds = s.target.has_bounds || s.target.bounds[i] > 0.0;
  }
  s.theta_init = theta_init;
  s.deadline = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  const std::optional<int> cap = options.max_iterations ? options.max_iterations : options_.max_work;
  s.max_evaluations = cap ? *cap : -1;
  s.speed = options_.solve_type == TracIkSolveType::kSpeed;
  s.stop.store(false);
  s.cap_reached.store(false);
  s.evaluations.store(0);
  s.num_found = 0;

  w.Run(options_.seed);

  long work = s.evaluations.load();  // Count() also counts the calls it refused once the cap was spent
  if (s.max_evaluations >= 0) work = std::min(work, s.max_evaluations);
  result->iterations = static_cast<int>(std::min<long>(work, std::numeric_limits<int>::max()));
  if (s.num_found == 0) {
    const bool cap = s.cap_reached.load();
    result->status = cap ? IkStatus::kNoConvergence : IkStatus::kTimeout;
    result->reason = cap ? "the iteration cap ran out before either side found a solution"
                         : "the timeout ran out before either side found a solution";
    const BestIterate& best =
        w.newton.best.squared_error <= w.sqp.best.squared_error ? w.newton.best : w.sqp.best;
    if (std::isfinite(best.squared_error)) {
      result->q = best.q;
    } else {
      result->q = theta_init.cwiseMax(data_->lower).cwiseMin(data_->upper);
    }
  } else {
    std::size_t pick = 0;
    if (options_.solve_type != TracIkSolveType::kSpeed) {
      Jacobian& J = w.J;
      double best_score = -std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < s.num_found; ++i) {
        double score = 0.0;  // larger is better
        switch (options_.solve_type) {
          case TracIkSolveType::kSpeed: break;
          case TracIkSolveType::kDistance: score = -(s.found[i] - theta_init).squaredNorm(); break;
          case TracIkSolveType::kManip1:
            GeometricJacobian(model_, s.found[i], &J);
            score = Manipulability(J);
            break;
          case TracIkSolveType::kManip2:
            GeometricJacobian(model_, s.found[i], &J);
            score = Manip2(J);
            break;
        }
        if (score > best_score) {
          best_score = score;
          pick = i;
        }
      }
    }
    result->status = IkStatus::kSolved;
    result->reason = "";
    result->q = s.found[pick];
  }
  FillPoseError(model_, X_BT, result);
  finish();
}

}  // namespace srsplan
