#pragma once

#include <stdexcept>

namespace srsplan::scenario {

/** Raised for a scenario file that cannot be read or is invalid. The message names the file, the
 *  field and what was expected: `circle.yaml: task.radius_m: expected a positive number, got -0.1`. */
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace srsplan::scenario
