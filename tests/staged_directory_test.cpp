// Unit tests of app/staged_directory: results appear whole or not at all.
#include "planner/scenario/staged_directory.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace srsplan::scenario {
namespace {

namespace fs = std::filesystem;
using srsplan::testing::ReadText;
using srsplan::testing::ScopedTempDir;
using srsplan::testing::WriteText;

// Everything in `dir`, hidden entries included.
std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(StagedDirectory, CommitMovesTheFolderIntoPlace) {
  ScopedTempDir tmp("staged");
  const fs::path target = tmp / "a" / "b" / "out";
  {
    StagedDirectory staged(target.string(), false);
    EXPECT_FALSE(fs::exists(target));
    EXPECT_EQ(staged.path().parent_path(), target.parent_path());
    WriteText(staged.path() / "metrics.json", "{}");
    staged.Commit();
  }
  EXPECT_EQ(ReadText(target / "metrics.json"), "{}");
  EXPECT_EQ(Entries(target.parent_path()), std::vector<std::string>{"out"});
}

TEST(StagedDirectory, WithoutCommitNothingIsLeftBehind) {
  ScopedTempDir tmp("staged");
  const fs::path target = tmp / "new_parent" / "deeper" / "out";
  {
    StagedDirectory staged(target.string(), false);
    WriteText(staged.path() / "half.csv", "1,2");
  }
  EXPECT_TRUE(Entries(tmp.path()).empty()) << "the created parents must be removed again";
}

TEST(StagedDirectory, AnExistingFolderIsRefusedWithoutReplace) {
  ScopedTempDir tmp("staged");
  const fs::path target = tmp / "out";
  WriteText(target / "old.txt", "old");
  try {
    StagedDirectory staged(target.string(), false);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("already exists (pass --force to replace it)"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ReadText(target / "old.txt"), "old");
  EXPECT_EQ(Entries(tmp.path()), std::vector<std::string>{"out"});
}

TEST(StagedDirectory, NeverReplacesTheCurrentFolderOrOneAboveIt) {
  // `--out .` or a scenario named ".." with --force must not delete the user's folder.
  ScopedTempDir tmp("staged");
  WriteText(tmp / "work" / "keep.txt", "keep");
  const fs::path before = fs::current_path();
  fs::current_path(tmp / "work");
  for (const std::string& target : std::vector<std::string>{".", "..", "results/..", fs::current_path().string()}) {
    SCOPED_TRACE(target);
    try {
      StagedDirectory staged(target, true);
      ADD_FAILURE() << "accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("refusing to write results over the current folder"), std::string::npos)
          << e.what();
    }
  }
  fs::current_path(before);
  EXPECT_EQ(ReadText(tmp / "work" / "keep.txt"), "keep");
  EXPECT_EQ(Entries(tmp / "work"), std::vector<std::string>{"keep.txt"});
}

TEST(StagedDirectory, ReplaceKeepsTheOldFolderUntilCommit) {
  ScopedTempDir tmp("staged");
  const fs::path target = tmp / "out";
  WriteText(target / "old.txt", "old");
  {
    StagedDirectory staged(target.string(), true);
    WriteText(staged.path() / "new.txt", "new");
  }  // failed run: the old results stay
  EXPECT_EQ(Entries(target), std::vector<std::string>{"old.txt"});
  EXPECT_EQ(Entries(tmp.path()), std::vector<std::string>{"out"});
  {
    StagedDirectory staged(target.string(), true);
    WriteText(staged.path() / "new.txt", "new");
    staged.Commit();
  }
  EXPECT_EQ(Entries(target), std::vector<std::string>{"new.txt"});
  EXPECT_EQ(Entries(tmp.path()), std::vector<std::string>{"out"});
}

}  // namespace
}  // namespace srsplan::scenario
