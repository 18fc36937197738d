#pragma once

#include <functional>
#include <string>

#include "planner/run_results.h"
#include "planner/run_spec.h"

namespace srsplan::planner {

/** Progress of long steps: (step, solver label, points done, points in all); may be empty. */
using RunProgress = std::function<void(const std::string& step, const std::string& label, int done, int total)>;

/** One step of the pipeline. Steps run in order; each reads the spec and what earlier steps produced. */
class RunStep {
 public:
  virtual ~RunStep() = default;
  virtual const char* name() const = 0;
  /** Throws RunSpecError for input only this step can reject. */
  virtual void Run(const RunSpec& spec, RunResults* results, const RunProgress& progress) const = 0;
};

}  // namespace srsplan::planner
