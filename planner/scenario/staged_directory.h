#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace srsplan::scenario {

/**
 * A results folder built in a hidden sibling (`.NAME.tmp-PID`) and moved into place by Commit(), so
 * that a reader sees either no folder or a complete one. The staging folder gets the results marker
 * (results_marker.h) first, so every folder srsplan writes carries it.
 *
 * All checks happen in the constructor, before the caller does any work:
 *  - never the current folder or one above it, nor the root;
 *  - an existing target is refused unless `replace` (--force), and even then it is replaced only when it
 *    is a folder (not a link) carrying the marker, and it neither is nor holds any of `inputs` (the
 *    scenario, URDF, mesh, scene files and package folders of this run), by path as given or resolved.
 * Missing parent folders are created, and removed again (when still empty) if the staged folder is never
 * committed; the destructor removes the staging folder. Nothing else is ever removed. Throws
 * std::runtime_error naming the folder.
 */
class StagedDirectory {
 public:
  /** `replace_option`: the caller's way to allow replacing (`--force`, Python's `force=True`), named by
   *  the refusal of an existing target. */
  StagedDirectory(const std::string& target, bool replace, const std::vector<std::string>& inputs = {},
                  const std::string& command_line = "", const std::string& replace_option = "--force");
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  /** The staging folder to write into. */
  const std::filesystem::path& path() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }
  /**
   * Moves the staging folder to the target. An existing target (allowed by `replace`, and checked again)
   * is swapped with the staging folder in one atomic rename (Linux's RENAME_EXCHANGE) and then removed,
   * so at every instant the target holds either the old results or the new ones. On a file system without the atomic swap, the old folder is
   * renamed aside first and put back when the new one cannot be moved in.
   */
  void Commit();

 private:
  /** Removes the staging folder and the parents this object created (those still empty). */
  void RemoveStaged();

  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool replace_{false};
  bool committed_{false};
  std::vector<std::string> inputs_;
  std::vector<std::filesystem::path> created_parents_;
};

/** Why `target` may not be replaced by a run reading `inputs` ("" when it may): it is a link, not a
 *  folder, has no results marker (when it lies inside a results folder, the message says so), or is or
 *  holds one of the inputs. */
std::string WhyNotReplaceable(const std::filesystem::path& target, const std::vector<std::string>& inputs);

}  // namespace srsplan::scenario
