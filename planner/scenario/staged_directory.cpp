#include "planner/scenario/staged_directory.h"

#include <algorithm>
#include <stdexcept>

#include <unistd.h>

namespace srsplan::scenario {

namespace fs = std::filesystem;

StagedDirectory::StagedDirectory(const std::string& target, bool replace) : replace_(replace) {
  if (target.empty()) throw std::runtime_error("--out: expected a folder name");
  target_ = fs::absolute(fs::path(target)).lexically_normal();
  if (!target_.has_filename()) target_ = target_.parent_path();
  std::error_code ec;
  // Replacing the current folder or one above it would delete the user's files (and this run's input).
  const fs::path cwd = fs::current_path(ec).lexically_normal();
  const auto [mismatch, rest] = std::mismatch(target_.begin(), target_.end(), cwd.begin(), cwd.end());
  if (target_.filename() == ".." || target_.filename() == "." || mismatch == target_.end() || target_ == target_.root_path()) {
    throw std::runtime_error(target + ": refusing to write results over the current folder or one above it");
  }
  if (fs::exists(fs::symlink_status(target_, ec)) && !replace_) {
    throw std::runtime_error(target + ": already exists (pass --force to replace it)");
  }
  if (fs::exists(target_, ec) && !fs::is_directory(target_, ec)) {
    throw std::runtime_error(target + ": exists and is not a folder");
  }
  // Create missing parents, remembering them (outermost last) to remove them again on failure.
  for (fs::path p = target_.parent_path(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created_parents_.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = created_parents_.rbegin(); it != created_parents_.rend(); ++it) {
    if (!fs::create_directory(*it, ec) && ec) {
      throw std::runtime_error(target + ": cannot create the folder '" + it->string() + "' (" + ec.message() + ")");
    }
  }
  staging_ = target_.parent_path() / ("." + target_.filename().string() + ".tmp-" + std::to_string(::getpid()));
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec)) {
    throw std::runtime_error(target + ": cannot create the staging folder '" + staging_.string() + "' (" +
                             ec.message() + ")");
  }
}

StagedDirectory::~StagedDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  for (const auto& p : created_parents_) {
    if (!fs::remove(p, ec)) break;  // not empty (someone else wrote there) or gone: keep the rest
  }
}

void StagedDirectory::Commit() {
  std::error_code ec;
  fs::path old;
  if (fs::exists(fs::symlink_status(target_, ec))) {
    if (!replace_) throw std::runtime_error(target_.string() + ": appeared while the run was going (not replaced)");
    old = target_.parent_path() / ("." + target_.filename().string() + ".old-" + std::to_string(::getpid()));
    fs::remove_all(old, ec);
    fs::rename(target_, old, ec);
    if (ec) throw std::runtime_error(target_.string() + ": cannot move the old results aside (" + ec.message() + ")");
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    const std::string why = ec.message();
    if (!old.empty()) fs::rename(old, target_, ec);
    throw std::runtime_error(target_.string() + ": cannot move the results into place (" + why + ")");
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace srsplan::scenario
