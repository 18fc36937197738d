#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace srsplan {

/** Why a pair of robot links is or is not checked for self-collision. */
enum class PairCheck {
  kChecked,          ///< can collide: found both in and out of collision among the samples
  kAdjacent,         ///< neighbours in the chain (joined by a joint, bodies without geometry skipped)
  kAlwaysColliding,  ///< in collision in every sample
  kNeverColliding,   ///< in collision in none of the samples
  kSkippedByUser,    ///< listed in SelfCollisionOptions::skip
  kCheckedByUser,    ///< listed in SelfCollisionOptions::check
};

/** "checked", "adjacent", "always", "never", "skipped_by_user", "checked_by_user". */
std::string to_string(PairCheck check);

/** How the self-collision pairs are chosen (as MoveIt's setup assistant does: pairs that never or always
 *  collide in random configurations, and adjacent links, are skipped). */
struct SelfCollisionOptions {
  /** false: no self-collision query at all. */
  bool enabled{true};
  /** Random configurations sampled uniformly inside the joint limits ([-pi, pi] for continuous
   *  joints) when the world is built; 0 skips the sampling (every non-adjacent pair is checked). */
  int samples{10000};
  std::uint64_t seed{1};
  /** Pairs of link names (RobotGeometry names) never checked, whatever the sampling found. */
  std::vector<std::pair<std::string, std::string>> skip;
  /** Pairs always checked, adjacent ones included. Applied after `skip`. */
  std::vector<std::pair<std::string, std::string>> check;
};

/** The symmetric table of PairCheck over the links of a RobotGeometry, with the sampling counts. */
class SelfCollisionMatrix {
 public:
  SelfCollisionMatrix() = default;
  /** All pairs kChecked except adjacent ones (links i and i + 1). */
  explicit SelfCollisionMatrix(int num_links);

  int num_links() const { return n_; }
  PairCheck at(int a, int b) const { return table_[Index(a, b)]; }
  void set(int a, int b, PairCheck check);
  /** True for kChecked and kCheckedByUser. */
  bool IsChecked(int a, int b) const;
  /** The checked pairs (a < b), in increasing a then b. */
  std::vector<std::pair<int, int>> CheckedPairs() const;

  /** Samples drawn and, per pair, how many of them were in collision (0 for unsampled pairs). */
  int samples() const { return samples_; }
  int collisions(int a, int b) const { return counts_[Index(a, b)]; }
  void set_sampling(int samples, int a, int b, int collisions);

 private:
  std::size_t Index(int a, int b) const {
    return static_cast<std::size_t>(a) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(b);
  }
  int n_{0};
  int samples_{0};
  std::vector<PairCheck> table_;
  std::vector<int> counts_;
};

}  // namespace srsplan
