#pragma once
// The coupled problems of g (paper Eqs. 22-37): roll joints that a zero bend couples share one sum,
//   min sum_j (x_j - t_j)^2  s.t.  sum_j x_j = s,  lo_j <= x_j <= hi_j,
// solved by NLopt's SLSQP as the paper does, or in closed form. Internal.

#include <memory>

namespace srsplan::internal {

/** Largest number of roll joints one coupled sum can hold (joints 1, 3, 5, 7 in case 8). */
constexpr int kMaxGroup = 4;

/** Closed form: x_j = clamp(t_j + lambda), lambda solving the piecewise-linear sum exactly (the KKT
 *  conditions of the problem). Returns |sum x - s| (0 when the sum is feasible). No allocation. */
double SolveSumQpClosedForm(int n, const double* t, const double* lo, const double* hi, double sum, double* x);

/**
 * NLopt's SLSQP on the same problem (the paper's method), through NLopt's C API so that nothing is
 * thrown. The NLopt objects for n = 2..kMaxGroup are made once, when the solver is made, and reused:
 * one instance per workspace (NLopt itself still allocates its work arrays inside each optimisation).
 */
class CoupledSumSlsqp {
 public:
  CoupledSumSlsqp();
  ~CoupledSumSlsqp();
  CoupledSumSlsqp(const CoupledSumSlsqp&) = delete;
  CoupledSumSlsqp& operator=(const CoupledSumSlsqp&) = delete;

  /** Returns |sum x - s| of the answer (the iterate NLopt ends with, also after a failed stop).
   *  Precondition: 2 <= n <= kMaxGroup. */
  double Solve(int n, const double* t, const double* lo, const double* hi, double sum, double* x);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace srsplan::internal
