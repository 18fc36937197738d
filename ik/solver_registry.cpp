#include "ik/solver_registry.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace srsplan {

const std::vector<SolverSpec>& RegisteredSolvers() {
  using F = SolverFamily;
  using T = TracIkSolveType;
  static const std::vector<SolverSpec> table = {
      {"kdl", F::kKdl, false, false, T::kSpeed, true, "orocos-kdl's joint-limited Newton-Raphson"},
      {"srs", F::kSrs, false, false, T::kSpeed, true, "the paper's SRS IK, its stopping rule of h"},
      {"srs_exact", F::kSrs, true, false, T::kSpeed, true, "SRS IK, h taken to its exact fixed point"},
      {"srs_fallback", F::kSrs, false, true, T::kSpeed, true, "SRS IK with fallback initial states"},
      {"srs_exact_fallback", F::kSrs, true, true, T::kSpeed, true, "SRS IK, exact fixed point and fallback"},
      {"tracik", F::kTracIk, false, false, T::kSpeed, true, "TRAC-IK Speed (first solution)"},
      {"tracik_distance", F::kTracIk, false, false, T::kDistance, false, "TRAC-IK Distance (whole budget)"},
      {"tracik_manip1", F::kTracIk, false, false, T::kManip1, false, "TRAC-IK Manip1 (whole budget)"},
      {"tracik_manip2", F::kTracIk, false, false, T::kManip2, false, "TRAC-IK Manip2 (whole budget)"},
  };
  return table;
}

const SolverSpec* FindSolver(const std::string& name) {
  for (const auto& s : RegisteredSolvers()) {
    if (name == s.name) return &s;
  }
  return nullptr;
}

std::vector<std::string> SolverNames() {
  std::vector<std::string> names;
  for (const auto& s : RegisteredSolvers()) names.emplace_back(s.name);
  return names;
}

std::string SolverNameList() {
  std::string out;
  for (const auto& s : RegisteredSolvers()) out += (out.empty() ? "" : ", ") + std::string(s.name);
  return out;
}

std::vector<std::string> DefaultBenchmarkSolvers() {
  std::vector<std::string> names;
  for (const auto& s : RegisteredSolvers()) {
    if (s.in_default_benchmark) names.emplace_back(s.name);
  }
  return names;
}

std::string KdlSolverName() {
  for (const auto& s : RegisteredSolvers()) {
    if (s.family == SolverFamily::kKdl) return s.name;
  }
  return "kdl";  // unreachable: the table holds the KDL baseline
}

std::string SrsSolverName(bool exact_fixed_point, bool fallback) {
  for (const auto& s : RegisteredSolvers()) {
    if (s.family == SolverFamily::kSrs && s.srs_exact == exact_fixed_point && s.srs_fallback == fallback) return s.name;
  }
  return "srs";  // unreachable: the table holds all four combinations
}

std::string TracIkSolverName(TracIkSolveType type) {
  for (const auto& s : RegisteredSolvers()) {
    if (s.family == SolverFamily::kTracIk && s.tracik_type == type) return s.name;
  }
  return "tracik";  // unreachable: the table holds every type
}

std::unique_ptr<IkSolver> MakeSolver(const std::string& name, const RobotModel& model) {
  SolverConfig config;
  config.name = name;
  return MakeSolver(config, model);
}

std::unique_ptr<IkSolver> MakeSolver(const SolverConfig& config, const RobotModel& model) {
  const SolverSpec* spec = FindSolver(config.name);
  if (!spec) throw std::invalid_argument("unknown solver '" + config.name + "' (available: " + SolverNameList() + ")");
  switch (spec->family) {
    case SolverFamily::kKdl: return std::make_unique<KdlSolver>(model, config.kdl);
    case SolverFamily::kSrs: {
      SrsSolverOptions options = config.srs;
      options.exact_fixed_point = options.exact_fixed_point || spec->srs_exact;
      if (spec->srs_fallback && options.fallback_q0.empty()) options.fallback_q0 = SrsSolver::DefaultFallbackQ0(model);
      return std::make_unique<SrsSolver>(model, std::move(options));
    }
    case SolverFamily::kTracIk: {
      TracIkOptions options = config.tracik;
      options.solve_type = spec->tracik_type;
      return std::make_unique<TracIkSolver>(model, options);
    }
  }
  throw std::invalid_argument("unknown solver family of '" + config.name + "'");
}

std::vector<std::string> ParseSolverList(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');) {
    if (item.empty()) throw std::invalid_argument("--solvers: empty solver name in '" + list + "'");
    if (!FindSolver(item)) {
      throw std::invalid_argument("--solvers: unknown solver '" + item + "' (available: " + SolverNameList() + ")");
    }
    if (std::find(names.begin(), names.end(), item) == names.end()) names.push_back(item);
  }
  if (names.empty()) throw std::invalid_argument("--solvers: no solver named");
  return names;
}

}  // namespace srsplan
