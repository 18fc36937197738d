#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace srsplan::scenario {

/**
 * A results folder built in a hidden sibling (`.NAME.tmp-PID`) and renamed into place by Commit(), so
 * that a reader sees either no folder or a complete one. An existing target is refused unless
 * `replace`, and then replaced only by a successful Commit. Missing parent folders are created, and
 * removed again (when still empty) if the staged folder is never committed; the destructor removes
 * the staging folder. Throws std::runtime_error naming the folder.
 */
class StagedDirectory {
 public:
  StagedDirectory(const std::string& target, bool replace);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  /** The staging folder to write into. */
  const std::filesystem::path& path() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }
  /** Moves the staging folder to the target (an existing target, allowed by `replace`, is removed). */
  void Commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool replace_{false};
  bool committed_{false};
  std::vector<std::filesystem::path> created_parents_;
};

}  // namespace srsplan::scenario
