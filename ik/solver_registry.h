#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ik/ik_solver.h"
#include "ik/kdl_solver.h"
#include "ik/srs_solver.h"
#include "ik/trac_ik_solver.h"

namespace srsplan {

/** The solver families srsplan carries: each has its own options. */
enum class SolverFamily { kKdl, kSrs, kTracIk };

/** One registered solver name and the settings it stands for. The table of these (RegisteredSolvers)
 *  is the one place solver names are written: the command line's lists, the scenario loader, the
 *  solvers' name() and the results all read it. */
struct SolverSpec {
  const char* name;
  SolverFamily family;
  /** SRS: h taken to its exact fixed point; with the default fallback initial states. */
  bool srs_exact{false};
  bool srs_fallback{false};
  /** TRAC-IK: the solve type. */
  TracIkSolveType tracik_type{TracIkSolveType::kSpeed};
  /** Run by `srsplan bench ik` when no solver is named (the TRAC-IK types that spend their whole
   *  budget on every target are left out). */
  bool in_default_benchmark{false};
  /** One line for help texts. */
  const char* summary{""};
};

/** Every registered solver, in the order benchmarks and help texts list them. */
const std::vector<SolverSpec>& RegisteredSolvers();

/** The entry called `name`, or nullptr. */
const SolverSpec* FindSolver(const std::string& name);

/** Every registered name, in table order. */
std::vector<std::string> SolverNames();

/** "a, b, c": every registered name, for messages. */
std::string SolverNameList();

/** The names `srsplan bench ik` runs when --solvers is not given. */
std::vector<std::string> DefaultBenchmarkSolvers();

/** The registered name of the KDL baseline, of an SRS configuration (exact fixed point, fallback) and of a TRAC-IK type. */
std::string KdlSolverName();
std::string SrsSolverName(bool exact_fixed_point, bool fallback);
std::string TracIkSolverName(TracIkSolveType type);

/** A solver and its options, as a scenario file gives them. Only the options of the named solver's
 *  family are used; the name's own settings (an SRS name's exact fixed point and fallback, a TRAC-IK
 *  name's solve type) are applied on top: an empty fallback_q0 becomes SrsSolver::DefaultFallbackQ0. */
struct SolverConfig {
  std::string name;
  KdlSolverOptions kdl;
  SrsSolverOptions srs;
  TracIkOptions tracik;
};

/** Makes the solver config.name with config's options. Throws std::invalid_argument listing the
 *  registered names when the name is unknown, and whatever the solver's constructor throws for invalid
 *  options. */
std::unique_ptr<IkSolver> MakeSolver(const SolverConfig& config, const RobotModel& model);

/** The same with the default options of the named solver. */
std::unique_ptr<IkSolver> MakeSolver(const std::string& name, const RobotModel& model);

/** Splits "a,b,c" into registered names, rejecting empty and unknown ones; duplicates are dropped. */
std::vector<std::string> ParseSolverList(const std::string& list);

}  // namespace srsplan
