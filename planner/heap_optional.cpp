// HeapOptional's members, instantiated for the physics types the pipeline's headers only declare.
#include "planner/heap_optional.h"

#include "planner/simulation_spec.h"
#include "planner/screw_sequence.h"

namespace srsplan::planner {

template <class T>
HeapOptional<T>::HeapOptional() noexcept = default;
template <class T>
HeapOptional<T>::HeapOptional(const T& value) : value_(std::make_unique<T>(value)) {}
template <class T>
HeapOptional<T>::HeapOptional(const HeapOptional& other)
    : value_(other.value_ ? std::make_unique<T>(*other.value_) : nullptr) {}
template <class T>
HeapOptional<T>::HeapOptional(HeapOptional&& other) noexcept = default;
template <class T>
HeapOptional<T>& HeapOptional<T>::operator=(const HeapOptional& other) {
  if (this != &other) value_ = other.value_ ? std::make_unique<T>(*other.value_) : nullptr;
  return *this;
}
template <class T>
HeapOptional<T>& HeapOptional<T>::operator=(HeapOptional&& other) noexcept = default;
template <class T>
HeapOptional<T>& HeapOptional<T>::operator=(const T& value) {
  value_ = std::make_unique<T>(value);
  return *this;
}
template <class T>
HeapOptional<T>::~HeapOptional() = default;
template <class T>
void HeapOptional<T>::reset() noexcept {
  value_.reset();
}

template class HeapOptional<SimulationSpec>;
template class HeapOptional<ScrewSimulationResult>;

}  // namespace srsplan::planner
