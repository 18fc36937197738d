// The coupled problems of g (paper Eqs. 22-37): closed form, and NLopt's SLSQP through its C API. Every
// NLopt type stays in this file.
#include <algorithm>
#include <cmath>

#include <nlopt.h>

#include "ik/srs_coupled_sum_internal.h"

namespace srsplan::internal {

double SolveSumQpClosedForm(int n, const double* t, const double* lo, const double* hi, double sum, double* x) {
  // KKT of min sum (x_j - t_j)^2 s.t. sum x_j = sum, lo <= x <= hi: x_j = clamp(t_j + lambda), with the
  // piecewise-linear, non-decreasing f(lambda) = sum x_j solved exactly between breakpoints.
  double bp[2 * kMaxGroup];
  int m = 0;
  for (int j = 0; j < n; ++j) {
    bp[m++] = lo[j] - t[j];
    bp[m++] = hi[j] - t[j];
  }
  std::sort(bp, bp + m);
  auto f = [&](double lambda) {
    double s = 0;
    for (int j = 0; j < n; ++j) s += std::clamp(t[j] + lambda, lo[j], hi[j]);
    return s;
  };
  double lambda = bp[m - 1];
  for (int k = 0; k + 1 < m; ++k) {
    const double fa = f(bp[k]), fb = f(bp[k + 1]);
    if (sum <= fb) {
      lambda = fb > fa ? bp[k] + (sum - fa) * (bp[k + 1] - bp[k]) / (fb - fa) : bp[k];
      break;
    }
  }
  double residual = -sum;
  for (int j = 0; j < n; ++j) {
    x[j] = std::clamp(t[j] + lambda, lo[j], hi[j]);
    residual += x[j];
  }
  return std::abs(residual);
}

namespace {

// The data of one problem, read by the objective and the constraint.
struct Problem {
  int n{0};
  const double* t{nullptr};
  double sum{0};
};

double Objective(unsigned n, const double* x, double* grad, void* data) {
  const auto* p = static_cast<const Problem*>(data);
  double f = 0;
  for (unsigned j = 0; j < n; ++j) {
    const double e = x[j] - p->t[j];
    f += e * e;
    if (grad) grad[j] = 2 * e;
  }
  return f;
}

double SumConstraint(unsigned n, const double* x, double* grad, void* data) {
  const auto* p = static_cast<const Problem*>(data);
  double s = -p->sum;
  for (unsigned j = 0; j < n; ++j) {
    s += x[j];
    if (grad) grad[j] = 1.0;
  }
  return s;
}

}  // namespace

struct CoupledSumSlsqp::Impl {
  nlopt_opt opt[kMaxGroup + 1]{};  // by problem size; [0], [1] unused
  Problem problem;
};

CoupledSumSlsqp::CoupledSumSlsqp() : impl_(std::make_unique<Impl>()) {
  for (int n = 2; n <= kMaxGroup; ++n) {
    nlopt_opt o = nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(n));
    nlopt_set_min_objective(o, Objective, &impl_->problem);
    nlopt_add_equality_constraint(o, SumConstraint, &impl_->problem, 1e-13);
    nlopt_set_xtol_abs1(o, 1e-14);
    nlopt_set_ftol_abs(o, 1e-30);
    nlopt_set_maxeval(o, 500);
    impl_->opt[n] = o;
  }
}

CoupledSumSlsqp::~CoupledSumSlsqp() {
  for (nlopt_opt o : impl_->opt) {
    if (o) nlopt_destroy(o);
  }
}

double CoupledSumSlsqp::Solve(int n, const double* t, const double* lo, const double* hi, double sum, double* x) {
  nlopt_opt o = impl_->opt[n];
  impl_->problem = Problem{n, t, sum};
  nlopt_set_lower_bounds(o, lo);
  nlopt_set_upper_bounds(o, hi);
  // Start: the seed's excess shared equally, clamped into the bounds.
  double excess = sum;
  for (int j = 0; j < n; ++j) excess -= t[j];
  for (int j = 0; j < n; ++j) x[j] = std::clamp(t[j] + excess / n, lo[j], hi[j]);
  double f = 0;
  // Roundoff-limited and other failed stops still leave the last iterate in x; it is checked below.
  nlopt_optimize(o, x, &f);
  double residual = -sum;
  for (int j = 0; j < n; ++j) residual += x[j];
  return std::abs(residual);
}

}  // namespace srsplan::internal
