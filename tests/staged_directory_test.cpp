// Unit tests of planner/scenario/staged_directory: results appear whole or not at all, and --force replaces only a
// folder srsplan wrote (its marker) that holds none of the run's inputs. Oracles: the file tree itself,
// snapshotted byte for byte (names, contents, modes) before and after.
#include "planner/scenario/staged_directory.h"

#include <atomic>
#include <stdexcept>
#include <thread>

#include <sys/stat.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/scenario/results_marker.h"
#include "tests/test_support.h"

namespace srsplan::scenario {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using srsplan::testing::ReadText;
using srsplan::testing::ScopedTempDir;
using srsplan::testing::TreeSnapshot;
using srsplan::testing::WriteText;

// Everything in `dir`, hidden entries included.
std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A results folder as srsplan writes it: staged, with `file` in it, committed.
void WriteResults(const fs::path& target, const std::string& file, const std::string& text, bool replace = false) {
  StagedDirectory staged(target.string(), replace);
  WriteText(staged.path() / file, text);
  staged.Commit();
}

// The message of the runtime_error that constructing StagedDirectory(target, true, inputs) throws ("" if none).
std::string RefusalOf(const fs::path& target, const std::vector<std::string>& inputs = {}) {
  try {
    StagedDirectory staged(target.string(), true, inputs);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// A tree with files of several modes, a sub-folder and a link, like a user's folder.
void WriteUserTree(const fs::path& dir) {
  WriteText(dir / "notes.txt", "my notes\n");
  WriteText(dir / "data" / "run.csv", "1,2,3\n");
  WriteText(dir / "tool.sh", "#!/bin/sh\necho hi\n");
  fs::permissions(dir / "tool.sh", fs::perms::owner_all | fs::perms::group_read);
  fs::permissions(dir / "data", fs::perms::owner_all);
  fs::create_symlink("notes.txt", dir / "link_to_notes");
}

TEST(StagedDirectory, CommitMovesTheFolderIntoPlace) {
  ScopedTempDir tmp("staged");
  const fs::path target = tmp / "a" / "b" / "out";
  {
    StagedDirectory staged(target.string(), false);
    EXPECT_FALSE(fs::exists(target));
    EXPECT_EQ(staged.path().parent_path(), target.parent_path());
    EXPECT_EQ(staged.path().filename(), ".out.tmp-" + std::to_string(::getpid()));
    WriteText(staged.path() / "metrics.json", "{}");
    staged.Commit();
  }
  EXPECT_EQ(ReadText(target / "metrics.json"), "{}");
  EXPECT_EQ(Entries(target), (std::vector<std::string>{kResultsMarkerFile, "metrics.json"}));
  EXPECT_EQ(Entries(target.parent_path()), std::vector<std::string>{"out"});
}

TEST(StagedDirectory, TheMarkerNamesTheCommandTheVersionAndTheTime) {
  ScopedTempDir tmp("staged");
  const fs::path target = tmp / "out";
  {
    StagedDirectory staged(target.string(), false, {}, "srsplan run circle.yaml --out out");
    staged.Commit();
  }
  const std::string marker = ReadText(target / kResultsMarkerFile);
  EXPECT_THAT(marker, HasSubstr("\ncommand: srsplan run circle.yaml --out out\n"));
  EXPECT_THAT(marker, ::testing::MatchesRegex(".*\nversion: [0-9]+\\.[0-9]+\\.[0-9]+\n.*"));
  EXPECT_THAT(marker, ::testing::MatchesRegex(".*\ntime: 2[0-9]{3}-[01][0-9]-[0-3][0-9]T[0-2][0-9]:[0-5][0-9]:[0-6][0-9]Z\n"));
  EXPECT_TRUE(HasResultsMarker(target));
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

TEST(StagedDirectory, AStagingNameInUseIsLeftAloneAndAnotherTaken) {
  ScopedTempDir tmp("staged");
  const fs::path target = tmp / "out";
  const fs::path stale = tmp / (".out.tmp-" + std::to_string(::getpid()));
  WriteText(stale / "someone_elses.txt", "keep");
  const std::string before = TreeSnapshot(tmp.path());
  {
    StagedDirectory staged(target.string(), false);
    EXPECT_NE(staged.path(), stale);
    EXPECT_EQ(staged.path().parent_path(), tmp.path());
  }
  EXPECT_EQ(TreeSnapshot(tmp.path()), before);
}

TEST(StagedDirectory, AnExistingFolderIsRefusedWithoutReplace) {
  ScopedTempDir tmp("staged");
  const fs::path target = tmp / "out";
  WriteResults(target, "old.txt", "old");
  const std::string before = TreeSnapshot(tmp.path());
  try {
    StagedDirectory staged(target.string(), false);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("already exists (pass --force to replace it)"), std::string::npos) << e.what();
  }
  EXPECT_EQ(TreeSnapshot(tmp.path()), before);
}

TEST(StagedDirectory, NeverReplacesTheCurrentFolderOrOneAboveIt) {
  // `--out .` or a scenario named ".." with --force must not delete the user's folder, even when it is
  // a results folder, and whichever link leads to it.
  ScopedTempDir tmp("staged");
  WriteResults(tmp / "work", "keep.txt", "keep");
  fs::create_directory_symlink(tmp / "work", tmp / "work_link");
  const std::string before = TreeSnapshot(tmp.path());
  const fs::path cwd_before = fs::current_path();
  fs::current_path(tmp / "work");
  for (const std::string& target : std::vector<std::string>{".", "..", "results/..", fs::current_path().string(),
                                                            (tmp / "work_link").string(), "/"}) {
    SCOPED_TRACE(target);
    try {
      StagedDirectory staged(target, true);
      ADD_FAILURE() << "accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("refusing to write results over the current folder"), std::string::npos)
          << e.what();
    }
  }
  fs::current_path(cwd_before);
  EXPECT_EQ(TreeSnapshot(tmp.path()), before);
}

TEST(StagedDirectory, ReplaceKeepsTheOldFolderUntilCommit) {
  ScopedTempDir tmp("staged");
  const fs::path target = tmp / "out";
  WriteResults(target, "old.txt", "old");
  const std::string before = TreeSnapshot(tmp.path());
  {
    StagedDirectory staged(target.string(), true);
    WriteText(staged.path() / "new.txt", "new");
  }  // failed run: the old results stay
  EXPECT_EQ(TreeSnapshot(tmp.path()), before);
  WriteResults(target, "new.txt", "new", true);
  EXPECT_EQ(Entries(target), (std::vector<std::string>{kResultsMarkerFile, "new.txt"}));
  EXPECT_EQ(Entries(tmp.path()), std::vector<std::string>{"out"});
}

// --force on a folder srsplan did not write: refused, the folder byte-for-byte intact.
TEST(StagedDirectory, ReplaceRefusesAFolderWithoutTheMarker) {
  ScopedTempDir tmp("staged");
  const fs::path target = tmp / "mine";
  WriteUserTree(target);
  WriteText(target / "sub" / kResultsMarkerFile, "a marker lower down does not count\n");
  const std::string before = TreeSnapshot(tmp.path());
  EXPECT_THAT(RefusalOf(target),
              HasSubstr(target.string() + ": not a srsplan results folder; remove it yourself or choose another --out"));
  EXPECT_EQ(TreeSnapshot(tmp.path()), before);

  // A file called like the marker is not enough: it must be srsplan's.
  WriteText(target / kResultsMarkerFile, "mine\n");
  const std::string forged = TreeSnapshot(tmp.path());
  EXPECT_THAT(RefusalOf(target), HasSubstr("not a srsplan results folder"));
  EXPECT_EQ(TreeSnapshot(tmp.path()), forged);
}

TEST(StagedDirectory, ReplaceRefusesALinkAFileAndAFolderInsideResults) {
  ScopedTempDir tmp("staged");
  WriteResults(tmp / "results", "metrics.json", "{}");
  fs::create_directory_symlink(tmp / "results", tmp / "latest");
  WriteText(tmp / "plain_file", "text");
  fs::create_directories(tmp / "results" / "inner");
  const std::string before = TreeSnapshot(tmp.path());
  EXPECT_THAT(RefusalOf(tmp / "latest"), HasSubstr("latest: is a symbolic link, not a srsplan results folder"));
  EXPECT_THAT(RefusalOf(tmp / "plain_file"), HasSubstr("plain_file: exists and is not a folder"));
  EXPECT_THAT(RefusalOf(tmp / "results" / "inner"),
              HasSubstr("inner: is inside the srsplan results folder '" + (tmp / "results").string() + "'"));
  EXPECT_EQ(TreeSnapshot(tmp.path()), before);
  // Results written inside results are results of their own: replaced.
  WriteResults(tmp / "results" / "nested", "a.txt", "a");
  WriteResults(tmp / "results" / "nested", "b.txt", "b", true);
  EXPECT_EQ(Entries(tmp / "results" / "nested"), (std::vector<std::string>{kResultsMarkerFile, "b.txt"}));
}

// A results folder that is or holds an input of the run (the scenario, the URDF, a mesh, a scene file, a
// package folder), by its path as given or through a link, is refused, intact.
TEST(StagedDirectory, ReplaceRefusesAResultsFolderHoldingAnInput) {
  ScopedTempDir tmp("staged");
  const fs::path target = tmp / "out";
  WriteResults(target, "metrics.json", "{}");
  WriteText(target / "circle.yaml", "task: {kind: circle}\n");
  WriteText(target / "robot" / "meshes" / "link_1.stl", "solid\n");
  fs::create_directory_symlink(target / "robot", tmp / "robot_link");
  WriteText(tmp / "elsewhere.yaml", "scene: {}\n");
  const std::string before = TreeSnapshot(tmp.path());
  struct Case {
    std::vector<std::string> inputs;
    std::string message;
  };
  const std::vector<Case> cases{
      {{(target / "circle.yaml").string()}, "holds '" + (target / "circle.yaml").string() + "', an input of this run"},
      {{(tmp / "elsewhere.yaml").string(), (target / "robot/meshes/link_1.stl").string()}, "holds '"},
      {{(tmp / "robot_link" / "meshes" / "link_1.stl").string()}, "holds '" + (tmp / "robot_link").string()},
      {{(target / "robot").string()}, "holds '" + (target / "robot").string() + "'"},
      {{target.string()}, "is '" + target.string() + "', an input of this run"},
      {{"out/circle.yaml"}, "holds 'out/circle.yaml'"},
  };
  const fs::path cwd_before = fs::current_path();
  fs::current_path(tmp.path());  // the relative input of the last case
  for (const auto& c : cases) {
    SCOPED_TRACE(c.message);
    EXPECT_THAT(RefusalOf(target, c.inputs), HasSubstr(c.message));
    EXPECT_EQ(TreeSnapshot(tmp.path()), before);
  }
  fs::current_path(cwd_before);
  // Inputs beside it or elsewhere do not stop the replacement.
  EXPECT_EQ(RefusalOf(target, {(tmp / "elsewhere.yaml").string(), tmp.path().string() + "/outside.yaml"}), "");
}

// During the commit the target always holds complete results, the old or the new ones: a reader polling
// it never finds it missing or without its marker (the swap is one rename).
TEST(StagedDirectory, ACommitNeverLeavesTheTargetMissing) {
  ScopedTempDir tmp("staged");
  const fs::path target = tmp / "out";
  WriteResults(target, "metrics.json", "{}");
  std::atomic<bool> done{false};
  std::atomic<long> polls{0}, missing{0};
  std::thread reader([&] {
    while (!done.load()) {
      struct stat st;
      if (::stat((target / kResultsMarkerFile).c_str(), &st) != 0) ++missing;
      ++polls;
    }
  });
  for (int i = 0; i < 400 && missing.load() == 0; ++i) WriteResults(target, "metrics.json", std::to_string(i), true);
  done = true;
  reader.join();
  EXPECT_EQ(missing.load(), 0) << "the target was missing in " << missing.load() << " of " << polls.load() << " polls";
  EXPECT_EQ(Entries(tmp.path()), std::vector<std::string>{"out"}) << "no staging or old folder left beside the results";
}

}  // namespace
}  // namespace srsplan::scenario
