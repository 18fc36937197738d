// libFuzzer target: 16 doubles (any bits: NaN, infinities and huge values included) as a pose, a seed and
// the tolerances -> every registered IK solver returns a status, never crashes or hangs, and an answer it
// calls solved is checked by an independent forward kinematics (the iiwa's DH parameters,
// tests/test_support.h): a full, finite q inside the joint limits, whose errors are the ones the solver
// reports; for the SRS solvers also within both tolerances. KDL's and TRAC-IK's "solved" means their own
// criterion (IkStatus::kSolved), which is per twist component and, in KDL's rotation test, blind below
// about 1e-6: their answers can miss the tolerance, which the strict check of `bench ik` and `run` counts.
// Layout: position (m) x, y, z; quaternion w, x, y, z (normalised when its norm is finite and non-zero,
// else used as it is); seed q1..q7 (rad); position tolerance (m); rotation tolerance (rad); missing bytes are
// zero. An input of exactly 16 doubles (the seed corpus and the regressions) runs on every registered solver;
// any other runs on one, so that a campaign spends its inputs on mutations rather than on nine solvers per
// pose: the one picked by a 129th byte, or by the length of a shorter input (modulo the number of solvers, in
// registry order; tools/fuzz.sh gives the campaign 129-byte seeds and -max_len=129 -len_control=0). Each
// solver runs with a small iteration cap (and TRAC-IK with a short budget) so that no input takes long.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "ik/solver_registry.h"
#include "tests/fuzz/fuzz_support.h"
#include "tests/test_support.h"

namespace {

struct Solvers {
  std::vector<std::unique_ptr<srsplan::IkSolver>> solvers;
  std::vector<std::unique_ptr<srsplan::IkWorkspace>> workspaces;
  Solvers() {
    for (const std::string& name : srsplan::SolverNames()) {
      srsplan::SolverConfig config;
      config.name = name;
      config.tracik.workers = 1;  // one thread: the same input gives the same answer
      solvers.push_back(srsplan::MakeSolver(config, srsplan::testing::Iiwa()));
      workspaces.push_back(solvers.back()->MakeWorkspace());
    }
  }
};

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

std::string Describe(const double* v) {
  std::string out;
  char buf[32];
  for (int i = 0; i < 16; ++i) {
    std::snprintf(buf, sizeof buf, "%s%.17g", i ? ", " : "[", v[i]);
    out += buf;
  }
  return out + "]";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using srsplan::fuzz::Check;
  static const Solvers all;
  const srsplan::fuzz::CpuTimeBound bound;
  double v[16] = {};
  std::memcpy(v, data, std::min(size, sizeof v));
  Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  const double norm = q.norm();
  if (std::isfinite(norm) && norm > 0.0) q.normalize();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  const Eigen::Map<const Eigen::VectorXd> seed(v + 7, 7);
  srsplan::IkOptions options;
  options.position_tolerance_m = v[14];
  options.rotation_tolerance_rad = v[15];
  options.max_iterations = 20;
  options.timeout_s = 0.005;
  const srsplan::RobotModel& model = srsplan::testing::Iiwa();
  srsplan::IkResult result;
  std::size_t first = 0;
  std::size_t end = all.solvers.size();
  if (size != sizeof v) {
    first = (size > sizeof v ? data[sizeof v] : size) % all.solvers.size();
    end = first + 1;
  }
  for (std::size_t i = first; i < end; ++i) {
    const srsplan::IkSolver& solver = *all.solvers[i];
    solver.Solve(X, seed, options, *all.workspaces[i], &result);
    const std::string who = solver.name() + " on " + Describe(v);
    Check(std::string(srsplan::to_string(result.status)) != "unknown", who + ": a known status");
    if (!result.solved()) continue;
    Check(result.q.size() == 7 && result.q.allFinite(), who + ": solved with a full, finite q");
    Check(model.WithinLimits(result.q), who + ": solved inside the joint limits");
    const srsplan::testing::PoseGap gap = srsplan::testing::IiwaPoseGap(result.q, X);
    // The DH model and the URDF agree to rounding (about 1e-15 m); 1e-9 allows for it.
    // Equal values also when both are infinite: a target 1e215 m away has an error whose norm overflows
    // (found by a campaign: KDL with eps = 1e300 calls any target solved, and both FKs say inf m).
    const auto same = [](double a, double b) { return a == b || std::abs(a - b) <= 1e-9; };
    Check(same(gap.position_m, result.position_error_m) && same(gap.rotation_rad, result.rotation_error_rad),
          who + ": the errors reported are the FK's (" + Num(gap.position_m) + " m, " + Num(gap.rotation_rad) +
              " rad; the solver says " + Num(result.position_error_m) + " m, " + Num(result.rotation_error_rad) + " rad)");
    if (srsplan::FindSolver(solver.name())->family != srsplan::SolverFamily::kSrs) continue;
    Check(gap.position_m <= options.position_tolerance_m + 1e-9,
          who + ": solved within the position tolerance (" + Num(gap.position_m) + " m; the solver says " +
              Num(result.position_error_m) + ")");
    Check(gap.rotation_rad <= options.rotation_tolerance_rad + 1e-9,
          who + ": solved within the rotation tolerance (" + Num(gap.rotation_rad) + " rad; the solver says " +
              Num(result.rotation_error_rad) + ")");
  }
  return 0;
}
