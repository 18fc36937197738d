#include "planner/scenario/srs_approximation.h"

#include <cstdio>

#include "ik/solver_registry.h"
#include "planner/scenario/scenario_loader.h"

namespace srsplan::scenario {
namespace {

std::string Mm(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f mm", 1e3 * m);
  return buf;
}

std::string List(const std::vector<std::string>& labels) {
  std::string out;
  for (const auto& l : labels) out += (out.empty() ? "" : ", ") + l;
  return out;
}

}  // namespace

std::vector<std::string> SrsToleranceLines(const SrsStructure& srs, double tolerance_mm, double position_tolerance_m,
                                           const SrsSolverLabels& solvers) {
  std::vector<std::string> lines;
  char buf[512];
  std::snprintf(buf, sizeof buf, "SRS tolerance %.3f mm; axis offsets measured: shoulder %s, elbow %s, wrist %s, "
                "straight arm %s", tolerance_mm, Mm(srs.shoulder_offset_m).c_str(), Mm(srs.elbow_offset_m).c_str(),
                Mm(srs.wrist_offset_m).c_str(), Mm(srs.straight_offset_m).c_str());
  lines.emplace_back(buf);
  if (!srs.approximate()) {
    lines.back() += "; the arm is SRS: the SRS IK is exact on it";
    return lines;
  }
  const SrsErrorBounds b = UnrefinedErrorBounds(srs, position_tolerance_m);
  std::snprintf(buf, sizeof buf, "  the SRS IK solves the idealised arm, whose FK differs from the URDF's by up to %s",
                Mm(srs.idealisation_position_bound_m).c_str());
  lines.emplace_back(buf);
  if (!solvers.refined.empty()) {
    char tol[64];
    std::snprintf(tol, sizeof tol, "%g m", position_tolerance_m);
    lines.push_back("  refined on the URDF's kinematics (" + List(solvers.refined) +
                    "): strict errors up to the tolerance (" + tol + ") are expected");
  }
  if (!solvers.unrefined.empty()) {
    lines.push_back("  not refined (" + List(solvers.unrefined) + "): strict errors up to about " + Mm(b.position_m) +
                    " are expected (up to " + Mm(b.beyond_reach_position_m) +
                    " for a target only the URDF's arm reaches)");
  }
  return lines;
}

void AddSrsToleranceJson(const SrsStructure& srs, double position_tolerance_m, const SrsSolverLabels& solvers,
                         nlohmann::json* robot) {
  nlohmann::json& j = *robot;
  j["srs_offsets_mm"] = {{"shoulder", 1e3 * srs.shoulder_offset_m}, {"elbow", 1e3 * srs.elbow_offset_m},
                         {"wrist", 1e3 * srs.wrist_offset_m},       {"straight", 1e3 * srs.straight_offset_m},
                         {"max", 1e3 * srs.max_offset_m}};
  std::vector<double> axes;
  for (double d : srs.axis_offset_m) axes.push_back(1e3 * d);
  j["srs_axis_offsets_mm"] = axes;
  j["srs_idealisation_bound_mm"] = 1e3 * srs.idealisation_position_bound_m;
  const SrsErrorBounds b = UnrefinedErrorBounds(srs, position_tolerance_m);
  j["srs_expected_strict_error_mm"] = {{"refined", 1e3 * position_tolerance_m},
                                       {"unrefined", 1e3 * b.position_m},
                                       {"unrefined_beyond_reach", 1e3 * b.beyond_reach_position_m}};
  nlohmann::json refinement = nlohmann::json::object();
  for (const auto& l : solvers.refined) refinement[l] = true;
  for (const auto& l : solvers.unrefined) refinement[l] = false;
  j["srs_refinement"] = refinement;
}

std::optional<SrsStructure> RunSrsStructure(const Scenario& s, SrsSolverLabels* labels) {
  std::optional<SrsStructure> srs;
  try {
    srs = ExtractSrsStructure(*s.model, s.spec.srs_tolerance_m);
  } catch (const ModelError&) {
    return srs;
  }
  for (const auto& entry : s.spec.solvers) {
    const SolverSpec* spec = FindSolver(entry.config.name);
    if (!spec || spec->family != SolverFamily::kSrs) continue;
    (entry.config.srs.refine_on_model.value_or(srs->approximate()) ? labels->refined : labels->unrefined)
        .push_back(entry.label);
  }
  return srs;
}

}  // namespace srsplan::scenario
