// The srs_chart planning space, the OMPL adapter of SrsChart: a state space over the chart's coordinates
// whose states keep their joints (one IK per state), its sampler, validity checker, motion validator,
// KPIECE projection and the joint-space length objective, and the plan in it. OMPL types stay in the
// .cpp files of planner/constrained.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/RandomNumbers.h>

#include "planner/constrained/constrained_planner_internal.h"

namespace srsplan::planner::internal {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr int kMaxSlots = 8;
constexpr int kJoints = 7;

// A chart state: its coordinates and, once solved, its joints and validity (each computed once).
class ChartState : public ob::State {
 public:
  double x[kMaxSlots];
  double q[kJoints];
  signed char ik{0};     // 0 not solved yet, 1 solved, -1 no answer
  signed char valid{0};  // 0 not checked yet, 1 valid, -1 not
  void Touch() {
    ik = 0;
    valid = 0;
  }
  void CopyFrom(const ChartState& o) {
    std::copy(o.x, o.x + kMaxSlots, x);
    std::copy(o.q, o.q + kJoints, q);
    ik = o.ik;
    valid = o.valid;
  }
};

ChartState* As(ob::State* s) { return static_cast<ChartState*>(s); }
const ChartState* As(const ob::State* s) { return static_cast<const ChartState*>(s); }

double JointDistance(const double* a, const double* b) {
  double s = 0.0;
  for (int i = 0; i < kJoints; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

// What the chart's OMPL objects share in one plan: the chart, its IK workspace, the validity, the
// figures. Planning runs in one thread (PRM's second thread only reads solved states).
struct ChartContext final : public ChartMotionStates {
  const SrsChart& chart;
  SrsChart::Workspace ws;
  Validity& validity;
  ProjectionStats* stats;
  int max_timed;
  double step;

  ChartContext(const SrsChart& c, Validity& v, ProjectionStats* s, int max_timed_calls, double step_rad)
      : chart(c), ws(c.MakeWorkspace()), validity(v), stats(s), max_timed(max_timed_calls), step(step_rad) {}

  // The joints of s (solved once); false when the chart has no answer there.
  bool Solve(const ChartState* cs) {
    auto* s = const_cast<ChartState*>(cs);  // the cache of a const state
    if (s->ik == 0) {
      const auto t0 = Clock::now();
      Eigen::Map<Eigen::Matrix<double, kJoints, 1>> q(s->q);
      const bool ok = chart.Solve(s->x, ws, q);
      const double sec = Seconds(t0, Clock::now());
      ++stats->calls;
      stats->total_s += sec;
      if (stats->calls <= max_timed) stats->call_us.push_back(sec * 1e6);
      if (ok) ++stats->successes;
      s->ik = ok ? 1 : -1;
    }
    return s->ik > 0;
  }
  bool IsValid(const ChartState* cs) {
    auto* s = const_cast<ChartState*>(cs);
    if (s->valid == 0) {
      const bool ok = Solve(s) && validity.Check(Eigen::Map<const Eigen::Matrix<double, kJoints, 1>>(s->q));
      s->valid = ok ? 1 : -1;
    }
    return s->valid > 0;
  }

  // The motion a -> b (WalkChartMotion) with the ends' joints and validity from their caches. Adds the
  // joint path's length to *length and appends the joints of every state after a to *out, when given.
  bool Walk(const ChartState* a, const ChartState* b, bool check, double* t_valid, double* length = nullptr,
            std::vector<Eigen::VectorXd>* out = nullptr, double max_length = std::numeric_limits<double>::infinity()) {
    walk_ends_[0] = a;
    walk_ends_[1] = b;
    const ChartWalk w = WalkChartMotion(chart, a->x, b->x, step, check, *this, walk_x_, out, max_length);
    *t_valid = w.t_valid;
    if (length) *length += w.joint_length_rad;
    return w.valid;
  }

  // ChartMotionStates: the ends from their caches, the states between solved and checked afresh.
  bool Solve(const double* x, int index, Eigen::Ref<Eigen::VectorXd> q) override {
    if (index >= 0) {
      const ChartState* s = walk_ends_[index];
      if (!Solve(s)) return false;
      q = Eigen::Map<const Eigen::Matrix<double, kJoints, 1>>(s->q);
      return true;
    }
    std::copy(x, x + chart.size(), scratch.x);
    scratch.Touch();
    if (!Solve(&scratch)) return false;
    q = Eigen::Map<const Eigen::Matrix<double, kJoints, 1>>(scratch.q);
    return true;
  }
  bool Valid(const double*, int index, const Eigen::Ref<const Eigen::VectorXd>& q) override {
    if (index >= 0) return IsValid(walk_ends_[index]);
    return validity.Check(q);
  }

  const ChartState* walk_ends_[2] = {nullptr, nullptr};
  double walk_x_[kMaxSlots] = {};
  ChartState scratch;
};

class ChartStateSpace : public ob::StateSpace {
 public:
  explicit ChartStateSpace(ChartContext* context) : context_(context), chart_(context->chart) {
    setName("SrsChart" + getName());
  }

  unsigned int getDimension() const override { return static_cast<unsigned>(chart_.dimension()); }
  double getMaximumExtent() const override { return chart_.MaximumExtent(); }
  double getMeasure() const override { return chart_.Measure(); }
  void enforceBounds(ob::State* state) const override {
    ChartState* s = As(state);
    double before[kMaxSlots];
    std::copy(s->x, s->x + chart_.size(), before);
    chart_.EnforceBounds(s->x);
    if (!std::equal(s->x, s->x + chart_.size(), before)) s->Touch();
  }
  bool satisfiesBounds(const ob::State* state) const override { return chart_.SatisfiesBounds(As(state)->x); }
  void copyState(ob::State* destination, const ob::State* source) const override {
    As(destination)->CopyFrom(*As(source));
  }
  double distance(const ob::State* a, const ob::State* b) const override { return chart_.Distance(As(a)->x, As(b)->x); }
  bool equalStates(const ob::State* a, const ob::State* b) const override {
    return std::equal(As(a)->x, As(a)->x + chart_.size(), As(b)->x);
  }
  void interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const override {
    ChartState* s = As(state);
    if (t <= 0.0) {
      s->CopyFrom(*As(from));
    } else if (t >= 1.0) {
      s->CopyFrom(*As(to));
    } else {
      chart_.Interpolate(As(from)->x, As(to)->x, t, s->x);
      s->Touch();
    }
  }
  ob::StateSamplerPtr allocDefaultStateSampler() const override;
  ob::State* allocState() const override {
    auto* s = new ChartState;  // freed by freeState (OMPL's ownership protocol)
    std::fill(s->x, s->x + kMaxSlots, 0.0);
    std::fill(s->q, s->q + kJoints, 0.0);
    return s;
  }
  void freeState(ob::State* state) const override { delete As(state); }
  double* getValueAddressAtIndex(ob::State* state, unsigned int index) const override {
    return index < static_cast<unsigned>(chart_.size()) ? As(state)->x + index : nullptr;
  }
  void registerProjections() override;
  void printState(const ob::State* state, std::ostream& out) const override {
    out << "SrsChart state [";
    for (int i = 0; i < chart_.size(); ++i) out << (i ? " " : "") << As(state)->x[i];
    out << "]\n";
  }

  ChartContext& context() const { return *context_; }

 private:
  ChartContext* context_;
  const SrsChart& chart_;
};

// Uniform in the chart's bounds (a whole turn for periodic angles, uniform rotations for a quaternion);
// near and Gaussian samples move each coordinate by the distance over its weight.
class ChartStateSampler : public ob::StateSampler {
 public:
  ChartStateSampler(const ob::StateSpace* space, ChartContext* context)
      : ob::StateSampler(space), context_(context), chart_(context->chart) {}

  // Uniform over the part of the chart's box the IK answers (reachable, inside the limits): draws until
  // a state solves, at most kMaxDraws times (the last draw is kept either way).
  void sampleUniform(ob::State* state) override {
    constexpr int kMaxDraws = 50;
    for (int k = 0; k < kMaxDraws; ++k) {
      Draw(As(state));
      if (context_->Solve(As(state))) return;
    }
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    Perturb(state, near, distance, false);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    Perturb(state, mean, stdDev, true);
  }

 private:
  void Draw(ChartState* s) {
    for (std::size_t i = 0; i < chart_.coordinates().size(); ++i) {
      const ChartCoordinate& c = chart_.coordinates()[i];
      double* v = s->x + chart_.slot(static_cast<int>(i));
      switch (c.kind) {
        case ChartCoordinateKind::kLength:
          *v = c.radial ? std::sqrt(rng_.uniformReal(c.lower * c.lower, c.upper * c.upper)) : rng_.uniformReal(c.lower, c.upper);
          break;
        case ChartCoordinateKind::kBoundedAngle: *v = rng_.uniformReal(c.lower, c.upper); break;
        case ChartCoordinateKind::kAngle: *v = rng_.uniformReal(-M_PI, M_PI); break;
        case ChartCoordinateKind::kQuaternion: Quaternion(v); break;
      }
    }
    // The swivel mostly from the band around the ends' swivels (the elbow near where it starts and ends).
    if (rng_.uniform01() < chart_.options().swivel_band_share) {
      const double h = chart_.swivel_band_half_width();
      s->x[chart_.slot(static_cast<int>(chart_.coordinates().size()) - 1)] =
          std::remainder(chart_.swivel_band_centre() + rng_.uniformReal(-h, h), 2.0 * M_PI);
    }
    s->Touch();
  }
  void Quaternion(double* w) {
    double xyzw[4];
    rng_.quaternion(xyzw);  // OMPL's order (x, y, z, w)
    w[0] = xyzw[3];
    w[1] = xyzw[0];
    w[2] = xyzw[1];
    w[3] = xyzw[2];
  }
  void Perturb(ob::State* state, const ob::State* centre, double size, bool gaussian) {
    ChartState* s = As(state);
    const ChartState* c0 = As(centre);
    for (std::size_t i = 0; i < chart_.coordinates().size(); ++i) {
      const ChartCoordinate& c = chart_.coordinates()[i];
      const int k = chart_.slot(static_cast<int>(i));
      const double r = size / c.weight;
      auto draw = [&] { return gaussian ? rng_.gaussian(0.0, r) : rng_.uniformReal(-r, r); };
      if (c.kind == ChartCoordinateKind::kQuaternion) {
        // A rotation by an angle drawn like the other coordinates about a uniform axis, after the centre.
        double axis[3] = {rng_.gaussian01(), rng_.gaussian01(), rng_.gaussian01()};
        const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
        const double angle = draw();
        const Eigen::Quaterniond dq(Eigen::AngleAxisd(angle, n > 1e-12 ? Eigen::Vector3d(axis[0] / n, axis[1] / n, axis[2] / n)
                                                                          : Eigen::Vector3d::UnitZ()));
        const Eigen::Quaterniond w = Eigen::Quaterniond(c0->x[k], c0->x[k + 1], c0->x[k + 2], c0->x[k + 3]) * dq;
        s->x[k] = w.w();
        s->x[k + 1] = w.x();
        s->x[k + 2] = w.y();
        s->x[k + 3] = w.z();
      } else {
        s->x[k] = c0->x[k] + draw();
      }
    }
    chart_.EnforceBounds(s->x);
    s->Touch();
  }

  ChartContext* context_;
  const SrsChart& chart_;
};

ob::StateSamplerPtr ChartStateSpace::allocDefaultStateSampler() const {
  return std::make_shared<ChartStateSampler>(this, context_);
}

// KPIECE1's grid: up to three of the chart's coordinates (position first, then roll, then swivel).
class ChartProjection : public ob::ProjectionEvaluator {
 public:
  ChartProjection(const ob::StateSpace* space, const SrsChart& chart) : ob::ProjectionEvaluator(space), chart_(chart) {
    for (std::size_t i = 0; i < chart.coordinates().size() && slots_.size() < 3; ++i) {
      if (chart.coordinates()[i].kind != ChartCoordinateKind::kQuaternion) slots_.push_back(static_cast<int>(i));
    }
  }
  unsigned int getDimension() const override { return static_cast<unsigned>(slots_.size()); }
  void defaultCellSizes() override {
    cellSizes_.clear();
    for (int i : slots_) {
      const ChartCoordinate& c = chart_.coordinates()[static_cast<std::size_t>(i)];
      const double extent = c.kind == ChartCoordinateKind::kAngle ? 2.0 * M_PI : std::max(1e-3, c.upper - c.lower);
      cellSizes_.push_back(extent / 20.0);
    }
  }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    for (std::size_t j = 0; j < slots_.size(); ++j) projection[static_cast<Eigen::Index>(j)] = As(state)->x[chart_.slot(slots_[j])];
  }

 private:
  const SrsChart& chart_;
  std::vector<int> slots_;
};

void ChartStateSpace::registerProjections() {
  registerDefaultProjection(std::make_shared<ChartProjection>(this, chart_));
}

class ChartValidityChecker : public ob::StateValidityChecker {
 public:
  ChartValidityChecker(const ob::SpaceInformationPtr& si, ChartContext* context)
      : ob::StateValidityChecker(si), context_(context) {}
  bool isValid(const ob::State* state) const override { return context_->IsValid(As(state)); }

 private:
  ChartContext* context_;
};

// Motion a -> b: linear in the chart's coordinates, walked with a step controller so that no joint moves
// more than the motion step between two checked states; every checked state is solved and valid. A
// joint motion that keeps jumping however short the step (a branch boundary or a singular configuration
// of the swivel parametrisation on the way) is not continuous: invalid.
class ChartMotionValidator : public ob::MotionValidator {
 public:
  ChartMotionValidator(const ob::SpaceInformationPtr& si, ChartContext* context)
      : ob::MotionValidator(si), context_(context) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    // Without a last valid state to report, a motion to an invalid state fails before it is walked.
    double t = 0.0;
    const bool ok = context_->IsValid(As(s2)) && context_->Walk(As(s1), As(s2), true, &t);
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    double t = 0.0;
    const bool ok = context_->Walk(As(s1), As(s2), true, &t);
    if (!ok) {
      if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, t, last_valid.first);
      last_valid.second = t;
    }
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

 private:
  ChartContext* context_;
};

// Joint-space path length: a motion costs the joint path through its midpoint (the chart's motion is
// curved in joint space), the heuristic is the straight joint distance between its ends (a lower bound).
// With solve_in_heuristic, the heuristic solves the states it is given (AIT*'s samples), else it reads
// only solved states (PRM's second thread searches the roadmap while the first grows it).
class JointLengthObjective : public ob::OptimizationObjective {
 public:
  JointLengthObjective(const ob::SpaceInformationPtr& si, ChartContext* context, bool solve_in_heuristic)
      : ob::OptimizationObjective(si), context_(context), solve_(solve_in_heuristic) {
    description_ = "Joint-space path length";
  }

  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    const ChartState* a = As(s1);
    const ChartState* b = As(s2);
    if (!context_->Solve(a) || !context_->Solve(b)) return ob::Cost(si_->distance(s1, s2));
    context_->chart.Interpolate(a->x, b->x, 0.5, mid_.x);
    mid_.Touch();
    if (!context_->Solve(&mid_)) return ob::Cost(JointDistance(a->q, b->q));
    return ob::Cost(JointDistance(a->q, mid_.q) + JointDistance(mid_.q, b->q));
  }
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override {
    const ChartState* a = As(s1);
    const ChartState* b = As(s2);
    const bool known = solve_ ? context_->Solve(a) && context_->Solve(b) : a->ik > 0 && b->ik > 0;
    return known ? ob::Cost(JointDistance(a->q, b->q)) : identityCost();
  }

 private:
  ChartContext* context_;
  bool solve_;
  mutable ChartState mid_;
};

std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// b with the coordinates in `group` (a bit per coordinate) moved by `fraction` towards the midpoint of a
// and d, each angle measured from b the short way (so a waypoint between two motions that each turn an
// angle by less than half a turn stays between them).
void RelaxTarget(const SrsChart& chart, const ChartState* a, const ChartState* b, const ChartState* d, double fraction,
                 unsigned group, ChartState* out) {
  std::copy(b->x, b->x + kMaxSlots, out->x);
  for (std::size_t i = 0; i < chart.coordinates().size(); ++i) {
    if (!(group & (1u << i))) continue;
    const int k = chart.slot(static_cast<int>(i));
    switch (chart.coordinates()[i].kind) {
      case ChartCoordinateKind::kLength:
      case ChartCoordinateKind::kBoundedAngle:
        out->x[k] = b->x[k] + fraction * (0.5 * (a->x[k] + d->x[k]) - b->x[k]);
        break;
      case ChartCoordinateKind::kAngle: {
        const double da = std::remainder(a->x[k] - b->x[k], 2.0 * M_PI);
        const double dd = std::remainder(d->x[k] - b->x[k], 2.0 * M_PI);
        out->x[k] = b->x[k] + fraction * 0.5 * (da + dd);
        break;
      }
      case ChartCoordinateKind::kQuaternion: {
        const Eigen::Quaterniond qa(a->x[k], a->x[k + 1], a->x[k + 2], a->x[k + 3]);
        const Eigen::Quaterniond qb(b->x[k], b->x[k + 1], b->x[k + 2], b->x[k + 3]);
        const Eigen::Quaterniond qd(d->x[k], d->x[k + 1], d->x[k + 2], d->x[k + 3]);
        const Eigen::Quaterniond w = qb.slerp(fraction, qa.slerp(0.5, qd));
        out->x[k] = w.w();
        out->x[k + 1] = w.x();
        out->x[k + 2] = w.y();
        out->x[k + 3] = w.z();
        break;
      }
    }
  }
  chart.EnforceBounds(out->x);
  out->Touch();
}

// Moves each interior waypoint towards its neighbours when that shortens the joint path (the walked
// length of its two motions) and both motions stay valid. The moves tried, first that works: towards the
// joint-space midpoint of the neighbours (read in chart coordinates), then, in chart coordinates, all
// coordinates, the rotation alone, the swivel alone, the position alone; each the whole way or half.
void Relax(og::PathGeometric& path, const ob::SpaceInformationPtr& si, ChartContext& c, int passes) {
  const std::size_t n = path.getStateCount();
  if (n < 3) return;
  const SrsChart& chart = c.chart;
  const ob::StateSpacePtr& space = si->getStateSpace();
  const unsigned count = static_cast<unsigned>(chart.coordinates().size());
  const unsigned all = (1u << count) - 1u, swivel = 1u << (count - 1);
  unsigned rotation = 0, position = 0;
  for (unsigned i = 0; i + 1 < count; ++i) {
    const std::string& name = chart.coordinates()[i].name;
    (name == "roll_rad" || name == "rotation" ? rotation : position) |= 1u << i;
  }
  std::vector<unsigned> groups = {all};
  for (unsigned g : {rotation, swivel, position}) {
    if (g != 0) groups.push_back(g);
  }
  std::vector<double> length(n - 1, 0.0);
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) c.Walk(As(path.getState(i)), As(path.getState(i + 1)), false, &t, &length[i]);
  ob::State* candidate = si->allocState();
  constexpr double kMinGain = 1e-3;       // rad: a move must shorten the joint path by this much
  constexpr double kMinPassGain = 2e-3;   // a pass that gains less than this share of the length is the last
  for (int pass = 0; pass < passes; ++pass) {
    double gain = 0.0;
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const ob::State* a = path.getState(i - 1);
      ob::State* b = path.getState(i);
      const ob::State* d = path.getState(i + 1);
      const double before = length[i - 1] + length[i];
      const int attempts = 2 * static_cast<int>(groups.size() + 1);
      for (int attempt = 0; attempt < attempts; ++attempt) {
        const double fraction = attempt % 2 == 0 ? 1.0 : 0.5;
        const int kind = attempt / 2;
        if (kind == 0) {
          Eigen::Map<const Eigen::Matrix<double, kJoints, 1>> qa(As(a)->q), qb(As(b)->q), qd(As(d)->q);
          const Eigen::Matrix<double, kJoints, 1> target = qb + fraction * (0.5 * (qa + qd) - qb);
          chart.CoordinatesOf(target, As(candidate)->x);
          chart.EnforceBounds(As(candidate)->x);
          As(candidate)->Touch();
        } else {
          RelaxTarget(chart, As(a), As(b), As(d), fraction, groups[static_cast<std::size_t>(kind - 1)], As(candidate));
        }
        if (!c.IsValid(As(candidate))) continue;
        const double floor = JointDistance(As(a)->q, As(candidate)->q) + JointDistance(As(candidate)->q, As(d)->q);
        if (!(floor < before - kMinGain)) continue;
        // Walked with a length budget: a candidate stops as soon as it cannot be shorter.
        // First by the IK alone (no collision queries for a candidate that is not shorter), then checked.
        double la = 0.0, ld = 0.0;
        const double budget = before - kMinGain;
        if (!c.Walk(As(a), As(candidate), false, &t, &la, nullptr, budget - JointDistance(As(candidate)->q, As(d)->q))) continue;
        if (!c.Walk(As(candidate), As(d), false, &t, &ld, nullptr, budget - la)) continue;
        la = ld = 0.0;
        if (!c.Walk(As(a), As(candidate), true, &t, &la) || !c.Walk(As(candidate), As(d), true, &t, &ld)) continue;
        if (!(la + ld < before - kMinGain)) continue;
        space->copyState(b, candidate);
        length[i - 1] = la;
        length[i] = ld;
        gain += before - la - ld;
        break;
      }
    }
    double total = 0.0;
    for (double l : length) total += l;
    if (!(gain > kMinPassGain * total)) break;
  }
  si->freeState(candidate);
}

}  // namespace

bool PlanInChart(const RobotModel& model, const ToolConstraintFunction& f, Validity& validity,
                 const PlanRequest& request, PlanResult* out) {
  const auto t_begin = Clock::now();
  const SrsSolver solver(model);
  const std::optional<SrsBranch> branch = solver.BranchOf(request.start);
  if (!branch) {
    out->status = PlanStatus::kInvalidStart;
    out->message = "start: a bend (theta_2, theta_4 or theta_6) is zero, on the boundary between two branches; "
                   "srs_chart plans on one branch";
    return false;
  }
  const std::optional<SrsBranch> goal_branch = solver.BranchOf(request.goal);
  const SrsChart chart(solver, f, *branch, request.start, request.sample_region, {request.start, request.goal},
                       request.chart);
  ChartContext context(chart, validity, &out->projection, request.max_timed_calls, request.motion_step_rad);

  auto space = std::make_shared<ChartStateSpace>(&context);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ChartValidityChecker>(si, &context));
  auto validator = std::make_shared<ChartMotionValidator>(si, &context);
  si->setMotionValidator(validator);
  og::SimpleSetup ss(si);

  ob::ScopedState<> start(space), goal(space);
  ChartState* s0 = As(start.get());
  ChartState* g0 = As(goal.get());
  chart.CoordinatesOf(request.start, s0->x);
  chart.CoordinatesOf(request.goal, g0->x);
  s0->Touch();
  g0->Touch();
  if (!context.Solve(s0) ||
      (Eigen::Map<const Eigen::Matrix<double, kJoints, 1>>(s0->q) - request.start).cwiseAbs().maxCoeff() > 1e-6) {
    out->status = PlanStatus::kInvalidStart;
    out->message = "start: the chart's IK does not give the start back on its branch " + to_string(*branch);
    return false;
  }
  const std::string branches = goal_branch ? "the goal is on branch " + to_string(*goal_branch) + ", the start on " +
                                                 to_string(*branch)
                                           : "the goal is on a branch boundary, the start on " + to_string(*branch);
  const bool goal_same = goal_branch && *goal_branch == *branch;
  if (!context.Solve(g0)) {
    out->status = PlanStatus::kInvalidGoal;
    out->message = "goal: " + branches + (goal_same ? "" : " (signs of theta_2, theta_4, theta_6)") +
                   "; the start's branch has no answer inside the joint limits at the goal's tool pose and swivel";
    return false;
  }
  const Eigen::Map<const Eigen::Matrix<double, kJoints, 1>> q_goal(g0->q);
  const bool goal_reproduced = (q_goal - request.goal).cwiseAbs().maxCoeff() <= 1e-6;
  if (!goal_reproduced) {
    if (!context.IsValid(g0)) {
      out->status = PlanStatus::kInvalidGoal;
      out->message = "goal: " + branches + "; solved on the start's branch at the goal's tool pose and swivel, it is "
                     "in collision, inside the clearance margin or outside the limits";
      return false;
    }
    out->message = "the goal solved again on the start's branch " + to_string(*branch) + " at its tool pose and swivel (" +
                   branches + ")";
  }
  const QuietOmpl quiet;
  ompl::RNG::setSeed(request.seed == 0 ? 1u : request.seed);
  ss.setStartAndGoalStates(start, goal);
  ob::PlannerPtr planner = MakePlanner(request.planner, si);
  auto objective = std::make_shared<JointLengthObjective>(si, &context, request.planner != "PRM");
  if (request.planner == "PRM") objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  ss.setOptimizationObjective(objective);
  if (request.chart.range > 0.0 && planner->params().hasParam("range")) {
    planner->params().setParam("range", std::to_string(request.chart.range));
  }
  ss.setPlanner(planner);
  ss.setup();
  const auto t_setup = Clock::now();
  out->timings.setup_s = Seconds(t_begin, t_setup);

  // A feasibility planner's problem is solved by the direct motion start -> goal when that motion is
  // valid (checked like any other, every state): tried first, it costs one motion check.
  double t_direct = 0.0;
  const bool direct = !IsOptimalPlanner(request.planner) && context.Walk(s0, g0, true, &t_direct);
  const ob::PlannerStatus status =
      direct ? ob::PlannerStatus(ob::PlannerStatus::EXACT_SOLUTION) : ss.solve(MakeTermination(request));
  const auto t_plan = Clock::now();
  out->timings.planning_s = Seconds(t_setup, t_plan);
  out->ompl_status = static_cast<int>(ob::PlannerStatus::StatusType(status));
  if (request.cancel != nullptr && request.cancel->load(std::memory_order_relaxed)) {
    out->status = PlanStatus::kCancelled;
    out->message = "cancelled";
    return false;
  }
  if (!direct && (status != ob::PlannerStatus::EXACT_SOLUTION || !ss.haveExactSolutionPath())) {
    out->status = PlanStatus::kNotSolved;
    out->message = std::string("the planner ended with ") + status.asString();
    out->projection.checked_states = validity.checks;
  out->projection.collision_queries = validity.queries;
    return false;
  }
  og::PathGeometric path = direct ? og::PathGeometric(si, start.get(), goal.get()) : ss.getSolutionPath();
  out->raw_states = static_cast<int>(path.getStateCount());
  if (direct) {
    out->message += std::string(out->message.empty() ? "" : "; ") + "the direct motion start -> goal is valid";
  } else if (request.simplify) {
    og::PathSimplifier simplifier(si, ss.getGoal(), objective);
    simplifier.simplifyMax(path);
    Relax(path, si, context, request.chart.relax_passes);
  }
  out->simplified_states = static_cast<int>(path.getStateCount());

  const auto t_simplify = Clock::now();
  out->timings.simplify_s = Seconds(t_plan, t_simplify);
  out->projection.checked_states = validity.checks;
  out->projection.collision_queries = validity.queries;

  // The reported path: the checked states of every motion, the start and goal joints exactly.
  out->path.clear();
  out->path.push_back(request.start);
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
    double t = 0.0;
    if (!context.Walk(As(path.getState(i)), As(path.getState(i + 1)), true, &t, nullptr, &out->path)) {
      out->status = PlanStatus::kInvalidPath;
      out->message = "the simplified path's motion " + std::to_string(i) + " fails its check at t = " + Fmt(t);
      out->path.clear();
      return false;
    }
  }
  if (goal_reproduced) out->path.back() = request.goal;
  return true;
}

}  // namespace srsplan::planner::internal
