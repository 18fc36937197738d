#pragma once
// What `bench ik` and `run` tell the user about an arm that is SRS only within a tolerance: the
// tolerance in use, the offsets measured, and the strict errors to expect from the SRS solvers.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ik/srs_structure.h"

namespace srsplan::scenario {

struct Scenario;

/** The SRS solvers of a command, split by whether they refine their answers on the URDF's kinematics
 *  (SrsSolverOptions::refine_on_model, its default resolved for the arm). Labels as the command names them. */
struct SrsSolverLabels {
  std::vector<std::string> refined;
  std::vector<std::string> unrefined;
};

/**
 * The lines to print (without a trailing newline): the SRS tolerance in use and the offsets measured
 * (shoulder, elbow, wrist, straight arm), the idealisation bound, and the strict position errors to expect:
 * up to `position_tolerance_m` from refined solvers, up to UnrefinedErrorBounds from the others (the bound
 * within the idealised arm's reach and the one for targets only the URDF's arm reaches). An exact SRS arm
 * gets one line.
 */
std::vector<std::string> SrsToleranceLines(const SrsStructure& srs, double tolerance_mm, double position_tolerance_m,
                                           const SrsSolverLabels& solvers);

/** The same facts as JSON keys, merged into `robot` (metrics.json's robot section, bench ik's JSON):
 *  srs_offsets_mm {shoulder, elbow, wrist, straight, max}, srs_axis_offsets_mm (per joint),
 *  srs_idealisation_bound_mm, srs_expected_strict_error_mm {refined, unrefined, unrefined_beyond_reach} and
 *  srs_refinement {label: whether that solver refines}. */
void AddSrsToleranceJson(const SrsStructure& srs, double position_tolerance_m, const SrsSolverLabels& solvers,
                         nlohmann::json* robot);

/** The arm's SRS idealisation at the run's tolerance (none when the arm is not SRS at it) and, in `labels`,
 *  which of the run's SRS solvers refine on the URDF's kinematics. */
std::optional<SrsStructure> RunSrsStructure(const Scenario& s, SrsSolverLabels* labels);

}  // namespace srsplan::scenario
