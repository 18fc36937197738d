#include "scene/self_collision.h"

namespace srsplan {

std::string to_string(PairCheck check) {
  switch (check) {
    case PairCheck::kChecked: return "checked";
    case PairCheck::kAdjacent: return "adjacent";
    case PairCheck::kAlwaysColliding: return "always";
    case PairCheck::kNeverColliding: return "never";
    case PairCheck::kSkippedByUser: return "skipped_by_user";
    case PairCheck::kCheckedByUser: return "checked_by_user";
  }
  return "unknown";
}

SelfCollisionMatrix::SelfCollisionMatrix(int num_links)
    : n_(num_links),
      table_(static_cast<std::size_t>(num_links) * static_cast<std::size_t>(num_links), PairCheck::kChecked),
      counts_(table_.size(), 0) {
  for (int i = 0; i + 1 < n_; ++i) set(i, i + 1, PairCheck::kAdjacent);
}

void SelfCollisionMatrix::set(int a, int b, PairCheck check) {
  table_[Index(a, b)] = check;
  table_[Index(b, a)] = check;
}

bool SelfCollisionMatrix::IsChecked(int a, int b) const {
  if (a == b) return false;
  const PairCheck c = at(a, b);
  return c == PairCheck::kChecked || c == PairCheck::kCheckedByUser;
}

std::vector<std::pair<int, int>> SelfCollisionMatrix::CheckedPairs() const {
  std::vector<std::pair<int, int>> pairs;
  for (int a = 0; a < n_; ++a) {
    for (int b = a + 1; b < n_; ++b) {
      if (IsChecked(a, b)) pairs.emplace_back(a, b);
    }
  }
  return pairs;
}

void SelfCollisionMatrix::set_sampling(int samples, int a, int b, int collisions) {
  samples_ = samples;
  counts_[Index(a, b)] = collisions;
  counts_[Index(b, a)] = collisions;
}

}  // namespace srsplan
