#include "planner/value_range.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace srsplan::planner {
namespace {

// An end of a range: whole numbers in full (1000000, not 1e+06).
std::string Fmt(double v, bool integer) {
  char buf[48];
  std::snprintf(buf, sizeof buf, integer ? "%.0f" : "%.6g", v);
  return buf;
}

std::string WithUnit(double v, bool integer, const char* unit) {
  return Fmt(v, integer) + (*unit ? std::string(" ") + unit : std::string());
}

}  // namespace

std::string ValueRange::Text() const {
  return std::string(min_open ? "(" : "[") + Fmt(min, integer) + ", " + Fmt(max, integer) + "]" +
         (*unit ? std::string(" ") + unit : "");
}

std::string ValueRange::Expected() const {
  if (integer) {
    if (min == 1.0 || (min == 0.0 && min_open)) return "a positive integer";
    if (min == 0.0) return "a non-negative integer";
    return "an integer";
  }
  if (min == 0.0) return min_open ? "a positive number" : "a non-negative number";
  return "a number";
}

std::optional<std::string> ValueRange::Check(double value, const std::string& written) const {
  if (std::isnan(value)) return "expected " + Expected() + ", got " + written;
  const bool low = min_open ? !(value > min) : !(value >= min);
  if (low) {
    if (min == 0.0 || (integer && min == 1.0)) return "expected " + Expected() + ", got " + written;
    return std::string("expected ") + (min_open ? "more than " : "at least ") + WithUnit(min, integer, unit) + ", got " + written;
  }
  if (!(value <= max)) return "expected at most " + WithUnit(max, integer, unit) + ", got " + written;
  if (integer && value != std::floor(value)) return "expected " + Expected() + ", got " + written;
  return std::nullopt;
}

ValueRange::Parsed ValueRange::Parse(const std::string& text) const {
  Parsed out;
  errno = 0;
  char* end = nullptr;
  double v = 0.0;
  bool number = false;
  if (integer) {
    const long long i = std::strtoll(text.c_str(), &end, 10);
    number = !text.empty() && end == text.c_str() + text.size();
    // Beyond long long: the value's sign says which end it misses.
    v = errno == ERANGE ? (i < 0 ? -HUGE_VAL : HUGE_VAL) : static_cast<double>(i);
  } else {
    v = std::strtod(text.c_str(), &end);
    number = !text.empty() && end == text.c_str() + text.size() && std::isfinite(v);  // 1e400: no finite number
  }
  if (!number) {
    out.error = "expected " + Expected() + ", got " + text;
    return out;
  }
  if (auto bad = Check(v, text)) {
    out.error = *bad;
    return out;
  }
  out.value = v;
  return out;
}

}  // namespace srsplan::planner
