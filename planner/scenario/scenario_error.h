#pragma once

#include <stdexcept>
#include <string>

namespace srsplan::scenario {

/** Raised for a scenario file that cannot be read or is invalid. The message names the file, the
 *  field and what was expected: `circle.yaml: task.radius_m: expected a positive number, got -0.1`.
 *  Errors about one field also carry the file and the field apart (empty when the error is not about
 *  one field of one file), for callers that report them in their own terms (the Python module). */
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  /** `file: field: what` (`file: what` when field is empty). */
  ScenarioError(const std::string& file, const std::string& field, const std::string& what)
      : std::runtime_error(file + ": " + (field.empty() ? "" : field + ": ") + what), file_(file), field_(field) {}

  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  std::string field_;
};

}  // namespace srsplan::scenario
