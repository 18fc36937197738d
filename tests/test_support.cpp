// The out-of-line helpers of test_support.h.
#include "tests/test_support.h"

#include <Eigen/SVD>

namespace srsplan::testing {

Eigen::VectorXd SingularValues(const Jacobian& J) { return Eigen::JacobiSVD<Jacobian>(J).singularValues(); }

}  // namespace srsplan::testing
