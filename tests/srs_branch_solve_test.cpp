// SrsSolver::SolveOnBranch, the SRS IK's single-branch step at a given swivel: against the test's own DH
// model and swivel definition, it gives back the configuration whose pose, swivel and branch it is
// handed; another branch gives another answer of the same pose and swivel (or none); out-of-reach and
// bad input are reported; no heap allocation per call.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "ik/srs_solver.h"
#include "test_support.h"

namespace srsplan {
namespace {

using testing::Iiwa;
using testing::IiwaDhForwardKinematics;
using testing::IiwaDhSwivel;
using testing::RandomJoints;
using testing::Reproducer;

// The branch of q read off the URDF joints: the iiwa's joint 4 turns the other way than the paper's
// (SrsStructure's sign -1), so the paper's theta_4 is -q4.
SrsBranch BranchOfIiwa(const Eigen::VectorXd& q) {
  SrsBranch b;
  b.sign = {q[1] > 0 ? 1 : -1, -q[3] > 0 ? 1 : -1, q[5] > 0 ? 1 : -1};
  return b;
}

// Random configurations inside the limits whose bends are clear of zero (a definite branch).
std::vector<Eigen::VectorXd> Configurations(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::VectorXd> out;
  while (static_cast<int>(out.size()) < n) {
    const Eigen::VectorXd q = RandomJoints(Iiwa(), rng, 0.02);
    if (std::abs(q[1]) > 0.05 && std::abs(q[3]) > 0.05 && std::abs(q[5]) > 0.05) out.push_back(q);
  }
  return out;
}

TEST(SrsSolveOnBranch, GivesBackTheConfigurationWhosePoseSwivelAndBranchItIsHanded) {
  const SrsSolver solver(Iiwa());
  auto ws = solver.MakeWorkspace();
  IkResult r;
  const Eigen::VectorXd zeros = Eigen::VectorXd::Zero(7);
  int index = 0;
  for (const Eigen::VectorXd& q : Configurations(2000, 7)) {
    SCOPED_TRACE(Reproducer("configuration", 7, index++, q));
    solver.SolveOnBranch(IiwaDhForwardKinematics(q), IiwaDhSwivel(q), BranchOfIiwa(q), zeros, IkOptions{}, *ws, &r);
    ASSERT_EQ(r.status, IkStatus::kSolved) << r.reason;
    // The iiwa's roll joints span less than a turn, so the pose, swivel and branch fix the joints.
    EXPECT_LT((r.q - q).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_EQ(r.iterations, 0);
  }
}

TEST(SrsSolveOnBranch, AnotherBranchGivesAnotherAnswerOfTheSamePoseAndSwivelOrNone) {
  const SrsSolver solver(Iiwa());
  auto ws = solver.MakeWorkspace();
  IkResult r;
  const Eigen::VectorXd zeros = Eigen::VectorXd::Zero(7);
  int answered = 0, refused = 0, index = 0;
  for (const Eigen::VectorXd& q : Configurations(300, 8)) {
    const Eigen::Isometry3d X = IiwaDhForwardKinematics(q);
    const double swivel = IiwaDhSwivel(q);
    for (int flip = 0; flip < 3; ++flip) {
      SCOPED_TRACE(Reproducer("configuration", 8, index, q) + ", flipped bend " + std::to_string(flip));
      SrsBranch b = BranchOfIiwa(q);
      b.sign[static_cast<std::size_t>(flip)] *= -1;
      solver.SolveOnBranch(X, swivel, b, zeros, IkOptions{}, *ws, &r);
      if (r.status != IkStatus::kSolved) {
        EXPECT_TRUE(r.status == IkStatus::kNoCandidateInLimits) << to_string(r.status);
        ++refused;
        continue;
      }
      ++answered;
      const testing::PoseGap gap = testing::IiwaPoseGap(r.q, X);
      EXPECT_LT(gap.position_m, 1e-9);
      EXPECT_LT(gap.rotation_rad, 1e-9);
      EXPECT_NEAR(std::remainder(IiwaDhSwivel(r.q) - swivel, 2 * M_PI), 0.0, 1e-7);
      EXPECT_EQ(BranchOfIiwa(r.q), b);
      EXPECT_TRUE(Iiwa().WithinLimits(r.q));
    }
    ++index;
  }
  // Both outcomes occur (the test checks something either way).
  EXPECT_GT(answered, 50);
  EXPECT_GT(refused, 50);
}

TEST(SrsSolveOnBranch, ReportsAPoseOutOfReachAndBadInput) {
  const SrsSolver solver(Iiwa());
  auto ws = solver.MakeWorkspace();
  IkResult r;
  const Eigen::VectorXd zeros = Eigen::VectorXd::Zero(7);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(1.5, 0.0, 0.4);  // the tip reaches at most 0.95 m from the shoulder
  solver.SolveOnBranch(far, 0.0, SrsBranch{}, zeros, IkOptions{}, *ws, &r);
  EXPECT_EQ(r.status, IkStatus::kOutOfReach);
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
  solver.SolveOnBranch(bad, 0.0, SrsBranch{}, zeros, IkOptions{}, *ws, &r);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
}

TEST(SrsSolveOnBranch, BranchOfReadsTheSignsOfTheBendsAndRefusesAZeroBend) {
  const SrsSolver solver(Iiwa());
  for (const Eigen::VectorXd& q : Configurations(50, 9)) {
    const auto b = solver.BranchOf(q);
    ASSERT_TRUE(b.has_value());
    EXPECT_EQ(*b, BranchOfIiwa(q));
  }
  Eigen::VectorXd q = Configurations(1, 10).front();
  q[3] = 0.0;  // the elbow straight
  EXPECT_FALSE(solver.BranchOf(q).has_value());
  SrsBranch b;
  b.sign = {1, -1, 1};
  EXPECT_EQ(to_string(b), "(+, -, +)");
}

TEST(SrsSolveOnBranch, AllocatesNothingPerCall) {
  const SrsSolver solver(Iiwa());
  auto ws = solver.MakeWorkspace();
  IkResult r;
  r.q = Eigen::VectorXd::Zero(7);
  const Eigen::VectorXd zeros = Eigen::VectorXd::Zero(7);
  const auto qs = Configurations(100, 11);
  std::vector<Eigen::Isometry3d> poses;
  std::vector<double> swivels;
  for (const auto& q : qs) {
    poses.push_back(IiwaDhForwardKinematics(q));
    swivels.push_back(IiwaDhSwivel(q));
  }
  int solved = 0;
  long allocations = 0;
  {
    const testing::CountAllocations count;
    for (std::size_t i = 0; i < qs.size(); ++i) {
      solver.SolveOnBranch(poses[i], swivels[i], BranchOfIiwa(qs[i]), zeros, IkOptions{}, *ws, &r);
      solved += r.solved();
    }
    allocations = count.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(solved, 100);
}

}  // namespace
}  // namespace srsplan
