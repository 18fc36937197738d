#pragma once

#include <vector>

namespace srsplan {

/** The p-quantile (0 <= p <= 1) of ascending `sorted`, interpolating linearly between the two nearest
 *  ranks (rank p (n - 1)); 0 for an empty vector. */
double Percentile(const std::vector<double>& sorted, double p);

}  // namespace srsplan
