#pragma once

#include <string>
#include <vector>

namespace srsplan::scenario {

/** "CPU model, N cores" of this machine, for benchmark reports. */
std::string MachineDescription();

/** "load average 1min 5min 15min" from /proc/loadavg (empty figures where it cannot be read). */
std::string LoadAverage();

/** Splits a `--solvers` value "a,b,c" into labels, in order; an empty item or a list naming nothing is an
 *  error naming the flag. */
std::vector<std::string> SplitSolverLabels(const std::string& list);

}  // namespace srsplan::scenario
