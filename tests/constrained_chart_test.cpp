// The SRS chart (planner/constrained/srs_chart.h): every chart state the IK answers satisfies its
// constraint exactly by the test's own DH model, at the chart's swivel and on the chart's branch, at the
// position its coordinates describe; turning the azimuth turns joint 1 alone (joint-aligned
// coordinates); a configuration's coordinates solve back to it; a motion across joint 1's axis (where
// the swivel is undefined) is not continuous, one beside it is.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ik/srs_solver.h"
#include "planner/constrained/srs_chart.h"
#include "test_support.h"

namespace srsplan::planner {
namespace {

using srsplan::testing::Iiwa;
using srsplan::testing::IiwaDhForwardKinematics;
using srsplan::testing::IiwaDhSwivel;

Eigen::Isometry3d Offset(double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.0, 0.0, z);
  return X;
}

// A configuration of the wall case's branch (shoulder, elbow and wrist bent the same way).
Eigen::VectorXd Reference() {
  Eigen::VectorXd q(7);
  q << 0.1, 0.7, 0.1, -1.3, 0.1, 1.0, 0.2;
  return q;
}

struct Case {
  std::string name;
  ToolConstraintSpec spec;
  std::optional<ToolRegion> region;
};

std::vector<Case> Cases() {
  std::vector<Case> out;
  ToolConstraintSpec s;
  s.X_TE = Offset(0.1);
  s.axis_B = Eigen::Vector3d(0, 0, -1);
  out.push_back({"axis down", s, std::nullopt});
  s.plane = ToolConstraintSpec::Plane{Eigen::Vector3d(0, 0, 0.3), Eigen::Vector3d(0, 0, 1)};
  out.push_back({"axis down on a table plane", s, ToolRegion{Eigen::Vector3d(0.2, -0.6, 0.25), Eigen::Vector3d(0.8, 0.6, 0.35)}});
  s.plane = ToolConstraintSpec::Plane{Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d(1, 0, 0)};
  s.axis_B = Eigen::Vector3d(1, 0, 0);
  out.push_back({"axis forward on a wall plane", s, std::nullopt});
  ToolConstraintSpec o;
  o.X_TE = Offset(0.05);
  o.orientation_B = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  out.push_back({"orientation", o, std::nullopt});
  o.line = ToolConstraintSpec::Line{Eigen::Vector3d(0.55, 0.1, 0.0), Eigen::Vector3d(0, 0, 1)};
  out.push_back({"orientation on a line", o, std::nullopt});
  ToolConstraintSpec p;
  p.plane = ToolConstraintSpec::Plane{Eigen::Vector3d(0, 0, 0.4), Eigen::Vector3d(0, 0, 1)};
  out.push_back({"plane alone", p, std::nullopt});
  ToolConstraintSpec l;
  l.line = ToolConstraintSpec::Line{Eigen::Vector3d(0.5, -0.2, 0.5), Eigen::Vector3d(0, 1, 0)};
  out.push_back({"line alone", l, std::nullopt});
  return out;
}

// Uniform chart states inside the bounds, drawn here.
std::vector<double> Draw(const SrsChart& chart, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> x(static_cast<std::size_t>(chart.size()));
  for (std::size_t i = 0; i < chart.coordinates().size(); ++i) {
    const ChartCoordinate& c = chart.coordinates()[i];
    double* v = x.data() + chart.slot(static_cast<int>(i));
    if (c.kind == ChartCoordinateKind::kAngle) {
      *v = -M_PI + 2 * M_PI * unit(rng);
    } else if (c.kind == ChartCoordinateKind::kQuaternion) {
      const Eigen::Quaterniond w = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
      v[0] = w.w();
      v[1] = w.x();
      v[2] = w.y();
      v[3] = w.z();
    } else {
      *v = c.lower + (c.upper - c.lower) * unit(rng);
    }
  }
  return x;
}

double Coordinate(const SrsChart& chart, const std::vector<double>& x, const std::string& name) {
  for (std::size_t i = 0; i < chart.coordinates().size(); ++i) {
    if (chart.coordinates()[i].name == name) return x[static_cast<std::size_t>(chart.slot(static_cast<int>(i)))];
  }
  ADD_FAILURE() << "no coordinate " << name;
  return 0.0;
}

TEST(SrsChart, EveryAnsweredStateHoldsItsConstraintAtItsSwivelAndCoordinatesByTheDhModel) {
  const SrsSolver solver(Iiwa());
  const SrsBranch branch = *solver.BranchOf(Reference());
  std::mt19937_64 rng(3);
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    const ToolConstraintFunction f(Iiwa(), c.spec);
    const SrsChart chart(solver, f, branch, Reference(), c.region, {});
    auto ws = chart.MakeWorkspace();
    Eigen::VectorXd q(7);
    int solved = 0;
    for (int k = 0; k < 4000; ++k) {
      const std::vector<double> x = Draw(chart, rng);
      if (!chart.Solve(x.data(), ws, q)) continue;
      ++solved;
      const Eigen::Isometry3d X = IiwaDhForwardKinematics(q) * c.spec.X_TE;
      const Eigen::Vector3d p = X.translation(), z = X.linear().col(2);
      if (c.spec.axis_B) {
        EXPECT_LT((z - c.spec.axis_B->normalized()).norm(), 1e-9);
      }
      if (c.spec.orientation_B) {
        EXPECT_LT((X.linear() - *c.spec.orientation_B).norm(), 1e-9);
      }
      if (c.spec.plane) {
        EXPECT_NEAR((p - c.spec.plane->point_B).dot(c.spec.plane->normal_B.normalized()), 0.0, 1e-9);
      }
      if (c.spec.line) {
        const Eigen::Vector3d d = c.spec.line->direction_B.normalized();
        EXPECT_LT((p - c.spec.line->point_B).cross(d).norm(), 1e-9);
        EXPECT_NEAR((p - c.spec.line->point_B).dot(d), Coordinate(chart, x, "t_m"), 1e-9);
      }
      // Cylindrical and polar coordinates about the base's z axis (joint 1's): the tool point they describe.
      if (std::string(chart.position_chart()) == "cylindrical") {
        const double r = Coordinate(chart, x, "radius_m"), a = Coordinate(chart, x, "azimuth_rad");
        EXPECT_LT((p - Eigen::Vector3d(r * std::cos(a), r * std::sin(a), Coordinate(chart, x, "height_m"))).norm(), 1e-9);
      }
      if (std::string(chart.position_chart()) == "polar in plane") {
        const double r = Coordinate(chart, x, "radius_m"), a = Coordinate(chart, x, "azimuth_rad");
        EXPECT_NEAR(p.x(), r * std::cos(a), 1e-9);
        EXPECT_NEAR(p.y(), r * std::sin(a), 1e-9);
      }
      EXPECT_NEAR(std::remainder(IiwaDhSwivel(q) - Coordinate(chart, x, "swivel_rad"), 2 * M_PI), 0.0, 1e-7);
      EXPECT_EQ(*solver.BranchOf(q), branch);
      EXPECT_TRUE(Iiwa().WithinLimits(q));
    }
    EXPECT_GT(solved, 100);  // the check is not vacuous
  }
}

TEST(SrsChart, TurningTheAzimuthTurnsJointOneAlone) {
  // The roll is measured from the azimuth: turning the whole task about joint 1's axis is joint 1 alone.
  const SrsSolver solver(Iiwa());
  const SrsBranch branch = *solver.BranchOf(Reference());
  for (const Case& c : Cases()) {
    if (c.name != "axis down" && c.name != "axis down on a table plane") continue;
    SCOPED_TRACE(c.name);
    const ToolConstraintFunction f(Iiwa(), c.spec);
    const SrsChart chart(solver, f, branch, Reference(), c.region, {});
    auto ws = chart.MakeWorkspace();
    std::mt19937_64 rng(4);
    Eigen::VectorXd q(7), q_turned(7);
    int pairs = 0;
    for (int k = 0; k < 4000 && pairs < 200; ++k) {
      std::vector<double> x = Draw(chart, rng);
      if (!chart.Solve(x.data(), ws, q)) continue;
      for (std::size_t i = 0; i < chart.coordinates().size(); ++i) {
        if (chart.coordinates()[i].name == "azimuth_rad") x[static_cast<std::size_t>(chart.slot(static_cast<int>(i)))] += 0.3;
      }
      if (!chart.Solve(x.data(), ws, q_turned)) continue;
      ++pairs;
      Eigen::VectorXd expected = q;
      expected[0] += 0.3;
      EXPECT_LT((q_turned - expected).cwiseAbs().maxCoeff(), 1e-9);
    }
    EXPECT_GT(pairs, 50);
  }
}

TEST(SrsChart, AConfigurationsCoordinatesSolveBackToIt) {
  const SrsSolver solver(Iiwa());
  const SrsBranch branch = *solver.BranchOf(Reference());
  std::mt19937_64 rng(5);
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    const ToolConstraintFunction f(Iiwa(), c.spec);
    const SrsChart chart(solver, f, branch, Reference(), c.region, {});
    auto ws = chart.MakeWorkspace();
    Eigen::VectorXd q(7), back(7);
    std::vector<double> y(static_cast<std::size_t>(chart.size()));
    int checked = 0;
    for (int k = 0; k < 2000 && checked < 100; ++k) {
      const std::vector<double> x = Draw(chart, rng);
      if (!chart.Solve(x.data(), ws, q)) continue;
      chart.CoordinatesOf(q, y.data());
      ASSERT_TRUE(chart.Solve(y.data(), ws, back));
      EXPECT_LT((back - q).cwiseAbs().maxCoeff(), 1e-9);
      ++checked;
    }
    EXPECT_EQ(checked, 100);
  }
}

// The chart's IK and no obstacles.
class Free final : public ChartMotionStates {
 public:
  explicit Free(const SrsChart& chart) : chart_(chart), ws_(chart.MakeWorkspace()) {}
  bool Solve(const double* x, int, Eigen::Ref<Eigen::VectorXd> q) override { return chart_.Solve(x, ws_, q); }
  bool Valid(const double*, int, const Eigen::Ref<const Eigen::VectorXd>&) override { return true; }

 private:
  const SrsChart& chart_;
  SrsChart::Workspace ws_;
};

TEST(SrsChart, AMotionAcrossJointOnesAxisIsNotContinuousOneBesideItIs) {
  // The tool pointing forward (+x) on the plane x = 0.126 m (the wrist 0.126 m behind the tool, on the
  // plane x = 0 through joint 1's axis): the chart's u runs along y, and at u = 0 the wrist stands on
  // joint 1's axis, where the swivel's reference plane turns over.
  ToolConstraintSpec s;
  s.axis_B = Eigen::Vector3d(1, 0, 0);
  s.plane = ToolConstraintSpec::Plane{Eigen::Vector3d(0.126, 0, 0), Eigen::Vector3d(1, 0, 0)};
  const SrsSolver solver(Iiwa());
  const ToolConstraintFunction f(Iiwa(), s);
  Eigen::VectorXd q0(7);
  q0 << 0.0, 0.3, 0.0, 1.9, 0.0, -1.0, 0.0;  // the branch (+, -, -), which reaches both sides here
  const SrsChart chart(solver, f, *solver.BranchOf(q0), q0, std::nullopt, {});
  ASSERT_STREQ(chart.position_chart(), "cartesian in plane");
  // u, v, roll, swivel: the tool 0.86 m high, 0.1 m either side of the axis, the elbow at swivel -2.5.
  auto state = [&](double u) {
    std::vector<double> x(static_cast<std::size_t>(chart.size()), 0.0);
    for (std::size_t i = 0; i < chart.coordinates().size(); ++i) {
      const std::string& n = chart.coordinates()[i].name;
      double& v = x[static_cast<std::size_t>(chart.slot(static_cast<int>(i)))];
      if (n == "u_m") v = u;
      if (n == "v_m") v = 0.5;  // above the shoulder's foot on the plane
      if (n == "swivel_rad") v = -2.5;
    }
    return x;
  };
  Free free(chart);
  std::vector<double> scratch(static_cast<std::size_t>(chart.size()));
  Eigen::VectorXd qa(7), qb(7), qc(7);
  const auto a = state(0.1), b = state(-0.1), c = state(0.25);
  ASSERT_TRUE(free.Solve(a.data(), 0, qa));
  ASSERT_TRUE(free.Solve(b.data(), 1, qb));
  // Both ends exist, the wrist on either side of joint 1's axis, but the motion between them jumps.
  EXPECT_LT(testing::IiwaDhArmPoints(qa).wrist.y() * testing::IiwaDhArmPoints(qb).wrist.y(), 0.0);
  const ChartWalk across = WalkChartMotion(chart, a.data(), b.data(), 0.05, false, free, scratch.data());
  EXPECT_FALSE(across.valid);
  EXPECT_FALSE(across.continuous);
  EXPECT_NEAR(across.t_valid, 0.5, 0.05);
  // Beside the axis the same walk is continuous, every joint step within the motion step.
  std::vector<Eigen::VectorXd> states;
  const ChartWalk beside = WalkChartMotion(chart, a.data(), c.data(), 0.05, false, free, scratch.data(), &states);
  EXPECT_TRUE(beside.valid);
  EXPECT_TRUE(beside.continuous);
  ASSERT_FALSE(states.empty());
  Eigen::VectorXd previous = qa;
  for (const Eigen::VectorXd& q : states) {
    EXPECT_LE((q - previous).cwiseAbs().maxCoeff(), 0.05 + 1e-12);
    previous = q;
  }
  ASSERT_TRUE(free.Solve(c.data(), 1, qc));
  EXPECT_LT((states.back() - qc).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace srsplan::planner
