#pragma once
// Shared by the OMPL adapter files of planner/constrained (constrained_planner.cpp, srs_chart_space.cpp):
// OMPL's types appear here and in those .cpp files only. Internal.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>

#include "planner/constrained/constrained_planner.h"

namespace srsplan::planner::internal {

using Clock = std::chrono::steady_clock;
inline double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

/**
 * The validity of a plan's states: joint limits, the world's obstacle and self-collision, the margin.
 * A state is certified collision-free without a query when no point of any link can have moved far
 * enough from the last queried valid configuration q_c to close that link's clearance there: link k's
 * points move at most delta_k = sum_j |q_j - q_c,j| r_jk (r_jk bounds their distance from joint j's
 * origin: the chain's joint offsets in between plus the farthest point of the link's capsule, which
 * contains its mesh), so delta_k below link k's clearance minus the margin, and twice the largest
 * delta below the self-collision distance minus the world's margin, keep q as valid as q_c. Counts the
 * states it checks and the collision queries it makes.
 */
struct Validity {
  const RobotModel& model;
  const CollisionWorld* world;
  double margin;
  std::unique_ptr<CollisionWorld::Workspace> ws;
  ClearanceResult result;
  long checks{0};
  long queries{0};

  Validity(const RobotModel& m, const CollisionWorld* w, double margin_m)
      : model(m), world(w), margin(margin_m), ws(w ? w->MakeWorkspace() : nullptr) {
    if (!world) return;
    const RobotGeometry& g = world->geometry();
    reach_.resize(g.links().size());
    for (std::size_t k = 0; k < g.links().size(); ++k) {
      const LinkGeometry& link = g.links()[k];
      const double extent = std::max(link.capsule.a_m.norm(), link.capsule.b_m.norm()) + link.capsule.radius_m;
      for (int j = 0; j < link.body && j < model.num_joints(); ++j) {
        double r = extent;
        for (int i = j + 1; i < link.body; ++i) r += model.joint(i).X_PJ.translation().norm();
        reach_[k].push_back(r);
      }
    }
    anchor_clearance_.assign(g.links().size(), 0.0);
    anchor_q_ = Eigen::VectorXd::Zero(model.num_joints());
  }

  // Says whether q is valid; fills result when it queries the world.
  bool Check(const Eigen::Ref<const Eigen::VectorXd>& q) {
    ++checks;
    if (!q.allFinite() || !model.WithinLimits(q)) return false;
    if (!world) return true;
    if (anchored_ && Certified(q)) return true;
    ++queries;
    world->Evaluate(q, *ws, &result);
    if (result.status != ClearanceStatus::kOk || result.collision) return false;
    if (margin > 0.0 && !(result.min_clearance_m > margin)) return false;
    const double m = std::max(margin, world->options().clearance_margin_m);
    for (std::size_t k = 0; k < anchor_clearance_.size(); ++k) anchor_clearance_[k] = result.links[k].distance_m - m;
    anchor_self_ = result.self_checked ? result.self.distance_m - world->options().clearance_margin_m
                                       : std::numeric_limits<double>::infinity();
    anchor_q_ = q;
    anchored_ = true;
    return true;
  }

 private:
  bool Certified(const Eigen::Ref<const Eigen::VectorXd>& q) const {
    double largest = 0.0;
    for (std::size_t k = 0; k < reach_.size(); ++k) {
      double delta = 0.0;
      for (std::size_t j = 0; j < reach_[k].size(); ++j) {
        delta += std::abs(q[static_cast<Eigen::Index>(j)] - anchor_q_[static_cast<Eigen::Index>(j)]) * reach_[k][j];
      }
      if (!(delta < anchor_clearance_[k])) return false;
      largest = std::max(largest, delta);
    }
    return 2.0 * largest < anchor_self_;
  }

  std::vector<std::vector<double>> reach_;  // reach_[link][joint]: r_jk
  std::vector<double> anchor_clearance_;     // per link: its clearance at anchor_q_ minus the margin
  double anchor_self_{0.0};
  Eigen::VectorXd anchor_q_;
  bool anchored_{false};
};

/** OMPL's console quiet for the duration of a plan (setSeed reports an error on every reseed). */
class QuietOmpl {
 public:
  QuietOmpl() : level_(ompl::msg::getLogLevel()) { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }
  ~QuietOmpl() { ompl::msg::setLogLevel(level_); }
  QuietOmpl(const QuietOmpl&) = delete;
  QuietOmpl& operator=(const QuietOmpl&) = delete;

 private:
  ompl::msg::LogLevel level_;
};

/** The planner named `name` (ConstrainedPlannerNames) on si, or null. */
ompl::base::PlannerPtr MakePlanner(const std::string& name, const ompl::base::SpaceInformationPtr& si);

/** The request's termination: its wall time, or its iteration cap when set, whichever comes first. */
ompl::base::PlannerTerminationCondition MakeTermination(const PlanRequest& request);

/** Plans request (projection kSrsChart) in the SRS chart. Fills out: status and message when it ends
 *  without a path (invalid start or goal, not solved); otherwise the joint path (every consecutive pair
 *  at most request.motion_step_rad apart), raw and simplified state counts, the planning and
 *  simplification times, the IK figures in out->projection. Returns true when there is a path to check. */
bool PlanInChart(const RobotModel& model, const ToolConstraintFunction& f, Validity& validity,
                 const PlanRequest& request, PlanResult* out);

}  // namespace srsplan::planner::internal
