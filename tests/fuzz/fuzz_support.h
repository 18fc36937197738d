// What the fuzz targets share: how a target reports a broken property (abort, so that libFuzzer and the
// replay driver both count it as a crash, with the reason on stderr), and a per-input CPU-time bound.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include <time.h>

namespace srsplan::fuzz {

/** Prints `what` and aborts: the input breaks a property the target checks. */
[[noreturn]] inline void Fail(const std::string& what) {
  std::fprintf(stderr, "srsplan fuzz target: property broken: %s\n", what.c_str());
  std::abort();
}

inline void Check(bool ok, const std::string& what) {
  if (!ok) Fail(what);
}

/**
 * Fails an input that took more than 1 s of this process's CPU time (SRSPLAN_FUZZ_SLOW_S overrides the
 * bound). CPU time, not wall time: on a loaded machine (or niced) a fast input can wait seconds for a core,
 * and libFuzzer's -timeout is wall time. Hangs are libFuzzer's -timeout's to catch.
 */
class CpuTimeBound {
 public:
  CpuTimeBound() : start_(Now()) {}
  ~CpuTimeBound() {
    static const double limit_s = [] {
      const char* v = std::getenv("SRSPLAN_FUZZ_SLOW_S");
      return v ? std::atof(v) : 1.0;
    }();
    const double used = Now() - start_;
    if (used > limit_s) Fail("a slow input: " + std::to_string(used) + " s of CPU time (over " + std::to_string(limit_s) + " s)");
  }
  CpuTimeBound(const CpuTimeBound&) = delete;
  CpuTimeBound& operator=(const CpuTimeBound&) = delete;

 private:
  static double Now() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  double start_;
};

}  // namespace srsplan::fuzz
