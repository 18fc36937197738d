#pragma once

#include <memory>

namespace srsplan::planner {

/**
 * An optional value kept on the heap, so that a header can hold a T it only declares: the physics
 * check's settings and results in RunSpec and SolverOutcome, whose types live in the physics world's
 * headers, which the pipeline's headers do not include. Behaves like std::optional<T> (has_value, *, ->,
 * assignment from a T) with value semantics (copies copy the value). The members are defined where T is
 * complete and instantiated there for each T used (heap_optional.cpp); a user that reads the value
 * includes T's header.
 */
template <class T>
class HeapOptional {
 public:
  HeapOptional() noexcept;
  HeapOptional(const T& value);  // NOLINT: converts like std::optional
  HeapOptional(const HeapOptional& other);
  HeapOptional(HeapOptional&& other) noexcept;
  HeapOptional& operator=(const HeapOptional& other);
  HeapOptional& operator=(HeapOptional&& other) noexcept;
  HeapOptional& operator=(const T& value);
  ~HeapOptional();

  bool has_value() const noexcept { return value_ != nullptr; }
  explicit operator bool() const noexcept { return value_ != nullptr; }
  const T& operator*() const { return *value_; }
  T& operator*() { return *value_; }
  const T* operator->() const { return value_.get(); }
  T* operator->() { return value_.get(); }
  void reset() noexcept;

 private:
  std::unique_ptr<T> value_;
};

}  // namespace srsplan::planner
