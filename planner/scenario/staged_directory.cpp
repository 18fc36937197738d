#include "planner/scenario/staged_directory.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

#include "planner/scenario/atomic_file.h"
#include "planner/scenario/results_marker.h"

namespace srsplan::scenario {

namespace fs = std::filesystem;

namespace {

// `p` made absolute and normal, without a trailing separator.
fs::path Absolute(const fs::path& p) {
  fs::path a = fs::absolute(p).lexically_normal();
  if (!a.has_filename() && a != a.root_path()) a = a.parent_path();
  return a;
}

// `p` with every link of its existing part resolved (as the kernel will follow it).
fs::path Resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(Absolute(p), ec);
  if (ec) return Absolute(p);
  if (!r.has_filename() && r != r.root_path()) r = r.parent_path();
  return r;
}

// True when `a` is `b` or a folder above it (component-wise, both absolute and normal).
bool IsSameOrAbove(const fs::path& a, const fs::path& b) {
  auto ia = a.begin(), ib = b.begin();
  for (; ia != a.end(); ++ia, ++ib) {
    if (ib == b.end() || *ia != *ib) return false;
  }
  return true;
}

// Both spellings of a path: as given (made absolute) and with its links resolved.
std::vector<fs::path> Spellings(const fs::path& p) {
  const fs::path a = Absolute(p), r = Resolved(p);
  return a == r ? std::vector<fs::path>{a} : std::vector<fs::path>{a, r};
}

// A sibling of `target` called .NAME.TAG-PID that does not exist yet (.NAME.TAG-PID-2, ... otherwise).
fs::path FreeSibling(const fs::path& target, const std::string& tag) {
  const std::string base = "." + target.filename().string() + "." + tag + "-" + std::to_string(::getpid());
  std::error_code ec;
  for (int i = 1;; ++i) {
    const fs::path p = target.parent_path() / (i == 1 ? base : base + "-" + std::to_string(i));
    if (!fs::exists(fs::symlink_status(p, ec))) return p;
  }
}

// rename(2) with flags (Linux renameat2); -1 with errno EINVAL/ENOSYS/ENOTSUP where the flag is unsupported.
int RenameWithFlags(const fs::path& from, const fs::path& to, unsigned flags) {
  return ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), flags);
}

bool Unsupported(int err) { return err == EINVAL || err == ENOSYS || err == ENOTSUP; }

}  // namespace

std::string WhyNotReplaceable(const fs::path& target, const std::vector<std::string>& inputs) {
  std::error_code ec;
  const auto status = fs::symlink_status(target, ec);
  if (fs::is_symlink(status)) return "is a symbolic link, not a srsplan results folder; remove it yourself or choose another --out";
  if (!fs::is_directory(status)) return "exists and is not a folder";
  if (!HasResultsMarker(target)) {
    // A sweep's sub-folder: part of the results above it, not results of its own.
    for (fs::path p = Absolute(target).parent_path(); p.has_relative_path(); p = p.parent_path()) {
      if (HasResultsMarker(p)) {
        return "is inside the srsplan results folder '" + p.string() + "'; replace that one or choose another --out";
      }
    }
    return "not a srsplan results folder; remove it yourself or choose another --out";
  }
  const std::vector<fs::path> targets = Spellings(target);
  for (const auto& input : inputs) {
    if (input.empty()) continue;
    for (const auto& i : Spellings(input)) {
      for (const auto& t : targets) {
        if (IsSameOrAbove(t, i)) {
          return std::string(t == i ? "is" : "holds") + " '" + input +
                 "', an input of this run (scenario, robot description, mesh, scene file or package folder); move it "
                 "out first or choose another --out";
        }
      }
    }
  }
  return "";
}

StagedDirectory::StagedDirectory(const std::string& target, bool replace, const std::vector<std::string>& inputs,
                                 const std::string& command_line, const std::string& replace_option)
    : replace_(replace) {
  if (target.empty()) throw std::runtime_error("--out: expected a folder name");
  target_ = Absolute(target);
  std::error_code ec;
  // Replacing the current folder or one above it would delete the user's files (and this run's input).
  const fs::path cwd = fs::current_path(ec);
  bool above_cwd = target_ == target_.root_path();
  for (const auto& t : Spellings(target_)) {
    for (const auto& c : Spellings(cwd)) above_cwd = above_cwd || IsSameOrAbove(t, c);
  }
  if (above_cwd) throw std::runtime_error(target + ": refusing to write results over the current folder or one above it");
  if (fs::exists(fs::symlink_status(target_, ec))) {
    if (!replace_) throw std::runtime_error(target + ": already exists (pass " + replace_option + " to replace it)");
    const std::string why = WhyNotReplaceable(target_, inputs);
    if (!why.empty()) throw std::runtime_error(target + ": " + why);
  }
  inputs_ = inputs;
  // Create missing parents, remembering them (outermost last) to remove them again on failure.
  std::vector<fs::path> missing;
  for (fs::path p = target_.parent_path(); !p.empty() && !fs::exists(fs::symlink_status(p, ec)); p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  try {
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
      if (!fs::create_directory(*it, ec)) {
        throw std::runtime_error(target + ": cannot create the folder '" + it->string() + "' (" +
                                 (ec ? ec.message() : std::string("it appeared meanwhile")) + ")");
      }
      created_parents_.insert(created_parents_.begin(), *it);
    }
    const fs::path staging = FreeSibling(target_, "tmp");
    if (!fs::create_directory(staging, ec)) {
      throw std::runtime_error(target + ": cannot create the staging folder '" + staging.string() + "' (" +
                               (ec ? ec.message() : std::string("it appeared meanwhile")) + ")");
    }
    staging_ = staging;
    WriteFileAtomically((staging_ / kResultsMarkerFile).string(), ResultsMarkerText(command_line));
  } catch (...) {
    RemoveStaged();
    throw;
  }
}

void StagedDirectory::RemoveStaged() {
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
  for (const auto& p : created_parents_) {
    if (!fs::remove(p, ec)) break;  // not empty (someone else wrote there) or gone: keep the rest
  }
}

StagedDirectory::~StagedDirectory() {
  if (!committed_) RemoveStaged();
}

void StagedDirectory::Commit() {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target_, ec))) {
    // Never over something that appeared meanwhile (rename(2) would replace an empty folder).
    if (RenameWithFlags(staging_, target_, RENAME_NOREPLACE) != 0) {
      const int err = errno;
      if (!Unsupported(err)) {
        throw std::runtime_error(target_.string() + ": cannot move the results into place (" + std::strerror(err) + ")");
      }
      if (fs::exists(fs::symlink_status(target_, ec))) {
        throw std::runtime_error(target_.string() + ": appeared while the run was going (not replaced)");
      }
      fs::rename(staging_, target_, ec);
      if (ec) throw std::runtime_error(target_.string() + ": cannot move the results into place (" + ec.message() + ")");
    }
    committed_ = true;
    return;
  }
  if (!replace_) throw std::runtime_error(target_.string() + ": appeared while the run was going (not replaced)");
  const std::string why = WhyNotReplaceable(target_, inputs_);
  if (!why.empty()) throw std::runtime_error(target_.string() + ": " + why + " (not replaced)");
  // One atomic swap: the target holds the old results until the instant it holds the new ones.
  if (RenameWithFlags(staging_, target_, RENAME_EXCHANGE) == 0) {
    committed_ = true;
    fs::remove_all(staging_, ec);  // the old results, now under the staging name
    return;
  }
  const int err = errno;
  if (!Unsupported(err)) {
    throw std::runtime_error(target_.string() + ": cannot swap the results into place (" + std::strerror(err) + ")");
  }
  // No atomic swap here: the old folder goes aside under a name of its own and comes back on failure.
  const fs::path old = FreeSibling(target_, "old");
  fs::rename(target_, old, ec);
  if (ec) throw std::runtime_error(target_.string() + ": cannot move the old results aside (" + ec.message() + ")");
  fs::rename(staging_, target_, ec);
  if (ec) {
    const std::string message = ec.message();
    fs::rename(old, target_, ec);
    throw std::runtime_error(target_.string() + ": cannot move the results into place (" + message + ")");
  }
  committed_ = true;
  fs::remove_all(old, ec);
}

}  // namespace srsplan::scenario
