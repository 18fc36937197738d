#pragma once

#include <string>

#include "planner/scenario/robot_args.h"

namespace srsplan::app {

struct BenchIkArgs {
  scenario::RobotArgs robot;
  int samples{10000};
  double tol{1e-5};
  unsigned long long seed{42};
  std::string solvers;  ///< empty = every available solver
  std::string seed_policy{"zeros"};
  std::string json_path;
  int max_iterations{0};  ///< 0 = each solver's default
  double timeout_ms{0};   ///< 0 = each solver's default
  /** SRS solvers' refinement on the URDF's kinematics: "auto" (on for an arm that is SRS only within the
   *  tolerance), "on" or "off". */
  std::string srs_refine{"auto"};
  bool quiet{false};
};

/** `srsplan bench ik`: runs the experiment, prints the table, writes JSON. Returns the exit code. */
int RunBenchIk(const BenchIkArgs& args);

}  // namespace srsplan::app
