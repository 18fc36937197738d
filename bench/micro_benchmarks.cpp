// Google Benchmark micro-costs: FK, the Jacobian, manipulability and one IK solve of each solver.
#include <random>

#include <benchmark/benchmark.h>

#include "ik/joint_sampling.h"
#include "ik/kdl_solver.h"
#include "ik/kinematics.h"
#include "ik/srs_solver.h"
#include "ik/srs_map_g_internal.h"
#include "ik/srs_map_h_internal.h"
#include "ik/trac_ik_solver.h"

namespace {

const srsplan::RobotModel& Iiwa() {
  static const srsplan::RobotModel model =
      srsplan::RobotModel::FromUrdfFile(SRSPLAN_SOURCE_DIR "/meshes/iiwa14/urdf/iiwa14.urdf");
  return model;
}

std::vector<Eigen::VectorXd> Configurations(int count) {
  std::mt19937_64 rng(7);
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < count; ++k) qs.push_back(srsplan::SampleJointsUniform(Iiwa(), rng));
  return qs;
}

void BM_ForwardKinematics(benchmark::State& state) {
  const auto qs = Configurations(256);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(srsplan::ForwardKinematics(Iiwa(), qs[k++ % qs.size()]));
  }
}
BENCHMARK(BM_ForwardKinematics);

void BM_GeometricJacobian(benchmark::State& state) {
  const auto qs = Configurations(256);
  srsplan::Jacobian J(6, 7);
  std::size_t k = 0;
  for (auto _ : state) {
    srsplan::GeometricJacobian(Iiwa(), qs[k++ % qs.size()], &J);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_GeometricJacobian);

void BM_Manipulability(benchmark::State& state) {
  const auto qs = Configurations(256);
  srsplan::Jacobian J(6, 7);
  std::size_t k = 0;
  for (auto _ : state) {
    srsplan::GeometricJacobian(Iiwa(), qs[k++ % qs.size()], &J);
    benchmark::DoNotOptimize(srsplan::Manipulability(J));
  }
}
BENCHMARK(BM_Manipulability);

// One solve per iteration over 256 random reachable targets, from zeros, at tolerance `tol`.
void SolveBenchmark(benchmark::State& state, const srsplan::IkSolver& solver, double tol) {
  std::vector<Eigen::Isometry3d> targets;
  for (const auto& q : Configurations(256)) targets.push_back(srsplan::ForwardKinematics(Iiwa(), q));
  auto ws = solver.MakeWorkspace();
  srsplan::IkResult result;
  srsplan::IkOptions options;
  options.position_tolerance_m = options.rotation_tolerance_rad = tol;
  const Eigen::VectorXd seed = Eigen::VectorXd::Zero(7);
  std::size_t k = 0;
  for (auto _ : state) {
    solver.Solve(targets[k++ % targets.size()], seed, options, *ws, &result);
    benchmark::DoNotOptimize(result.q.data());
  }
}

void BM_KdlSolve(benchmark::State& state) { SolveBenchmark(state, srsplan::KdlSolver(Iiwa()), 1e-5); }
BENCHMARK(BM_KdlSolve);

// TRAC-IK Speed with its defaults: 5 ms timeout, two workers (CPU time counts the calling thread only).
void BM_TracIkSolve(benchmark::State& state) { SolveBenchmark(state, srsplan::TracIkSolver(Iiwa()), 1e-5); }
BENCHMARK(BM_TracIkSolve);

// SRS at tol 1e-6: the paper's stopping rule, then the exact fixed point.
void BM_SrsSolve(benchmark::State& state) { SolveBenchmark(state, srsplan::SrsSolver(Iiwa()), 1e-6); }
void BM_SrsExactSolve(benchmark::State& state) {
  srsplan::SrsSolverOptions options;
  options.exact_fixed_point = true;
  SolveBenchmark(state, srsplan::SrsSolver(Iiwa(), options), 1e-6);
}
BENCHMARK(BM_SrsSolve);
BENCHMARK(BM_SrsExactSolve);

// The two mappings alone (exact fixed point): h from q0 = 0, then g on h's joint positions.
struct SrsInputs {
  std::vector<Eigen::Vector3d> P_nt, l4_hat, P3, P4;
  std::vector<Eigen::Matrix3d> R_des;
  std::vector<Eigen::Vector3d> P_des;
};
const SrsInputs& Inputs(const srsplan::SrsSolver& solver, srsplan::internal::HParams* hp) {
  static SrsInputs in;
  const auto& srs = solver.structure();
  hp->l1 = srs.l1;
  hp->l2 = srs.l2;
  hp->l3 = srs.l3;
  const srsplan::PaperJointLimits limits = srsplan::PaperLimits(srs, Iiwa());
  for (int b = 0; b < 3; ++b) hp->bend_max[b] = limits.bend_max[static_cast<std::size_t>(b)];
  hp->exact_fixed_point = true;
  hp->fixed_point_tol = std::numeric_limits<double>::infinity();
  if (!in.P_nt.empty()) return in;
  for (const auto& q : Configurations(256)) {
    const Eigen::Isometry3d X = srs.X_BC.inverse() * srsplan::ForwardKinematics(Iiwa(), q) * srs.X_7T.inverse();
    const Eigen::Vector3d l4 = X.linear().col(2);
    in.P_nt.push_back(X.translation() - srs.l4 * l4);
    in.l4_hat.push_back(l4);
    in.R_des.push_back(X.linear());
    in.P_des.push_back(X.translation());
  }
  return in;
}
void BM_SrsMapH(benchmark::State& state) {
  const srsplan::SrsSolver solver(Iiwa());
  srsplan::internal::HParams hp;
  const SrsInputs& in = Inputs(solver, &hp);
  Eigen::Vector3d P3_0, P4_0;
  srsplan::internal::ElbowAndWrist(solver.structure(), Eigen::Matrix<double, 7, 1>::Zero(), &P3_0, &P4_0);
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % in.P_nt.size();
    benchmark::DoNotOptimize(srsplan::internal::MapH(hp, in.P_nt[i], in.l4_hat[i], P3_0, P4_0));
  }
}
BENCHMARK(BM_SrsMapH);
void BM_SrsMapG(benchmark::State& state) {
  const srsplan::SrsSolver solver(Iiwa());
  srsplan::internal::HParams hp;
  const SrsInputs& in = Inputs(solver, &hp);
  Eigen::Vector3d P3_0, P4_0;
  srsplan::internal::ElbowAndWrist(solver.structure(), Eigen::Matrix<double, 7, 1>::Zero(), &P3_0, &P4_0);
  std::vector<srsplan::internal::HResult> h;
  for (std::size_t i = 0; i < in.P_nt.size(); ++i) h.push_back(srsplan::internal::MapH(hp, in.P_nt[i], in.l4_hat[i], P3_0, P4_0));
  srsplan::internal::GParams gp;
  srsplan::internal::SetGLimits(srsplan::PaperLimits(solver.structure(), Iiwa()), &gp);
  Eigen::Matrix<double, 7, 1> candidates[64];
  const Eigen::Matrix<double, 7, 1> theta_init = Eigen::Matrix<double, 7, 1>::Zero();
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % in.P_nt.size();
    benchmark::DoNotOptimize(srsplan::internal::MapG(solver.structure(), gp, h[i].P3, h[i].P4, in.R_des[i],
                                                     in.P_des[i], theta_init, nullptr, candidates, 64));
  }
}
BENCHMARK(BM_SrsMapG);

}  // namespace

BENCHMARK_MAIN();
