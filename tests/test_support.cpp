// The out-of-line helpers of test_support.h.
#include "tests/test_support.h"

#include <atomic>
#include <cstdlib>
#include <new>

#include <Eigen/SVD>

// This test program's global operator new: counts heap allocations while a CountAllocations lives.
namespace {
std::atomic<int> g_counting{0};
std::atomic<long> g_allocations{0};
}  // namespace
void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed) > 0) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace srsplan::testing {

CountAllocations::CountAllocations() : start_(g_allocations.load()) { g_counting.fetch_add(1); }
CountAllocations::~CountAllocations() { g_counting.fetch_sub(1); }
long CountAllocations::count() const { return g_allocations.load() - start_; }

Eigen::VectorXd SingularValues(const Jacobian& J) { return Eigen::JacobiSVD<Jacobian>(J).singularValues(); }

}  // namespace srsplan::testing
