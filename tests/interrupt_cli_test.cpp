// CLI tests of SIGINT and SIGTERM: a real `srsplan run` / `bench ik` (SRSPLAN_BINARY) is started, signalled
// once its handlers are installed (the process's caught-signal mask in /proc) and, for a run, once its
// staging folder exists, and must exit with 128 + the signal's number, leave nothing it staged (the
// staging folder, the parent folders it created) and touch nothing else: the tree around the results is
// compared byte for byte (names, contents, modes) before and after, with and without earlier results
// that --force would have replaced.
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/test_support.h"

extern char** environ;

namespace srsplan {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using srsplan::testing::ReadText;
using srsplan::testing::RunSrsplan;
using srsplan::testing::ScopedTempDir;
using srsplan::testing::TreeSnapshot;
using srsplan::testing::WriteText;

// A started srsplan process, its output in files.
struct Child {
  pid_t pid{-1};
  fs::path out, err;
};

Child StartChild(const std::vector<std::string>& args, const fs::path& log_dir) {
  Child c;
  c.out = log_dir / "stdout.txt";
  c.err = log_dir / "stderr.txt";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, c.out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, c.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> argv_text{SRSPLAN_BINARY};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<char*> env;  // without ROS_PACKAGE_PATH, as RunSrsplan
  for (char** e = environ; *e; ++e) {
    if (std::string(*e).rfind("ROS_PACKAGE_PATH=", 0) != 0) env.push_back(*e);
  }
  env.push_back(nullptr);
  // Signals must reach the child with their default disposition and unblocked, whatever the test runner's are.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  const int rc = posix_spawn(&c.pid, SRSPLAN_BINARY, &actions, &attr, argv.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  EXPECT_EQ(rc, 0) << "cannot start " SRSPLAN_BINARY;
  return c;
}

// True while the child runs (reaps it and stores its status when it has ended).
bool Running(const Child& c, int* status) { return ::waitpid(c.pid, status, WNOHANG) == 0; }

// True when the process has handlers for SIGINT and SIGTERM (SigCgt in /proc/PID/status).
bool CatchesInterrupts(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("SigCgt:", 0) == 0) {
      const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
      const auto bit = [](int s) { return 1ULL << (s - 1); };
      return (mask & bit(SIGINT)) && (mask & bit(SIGTERM));
    }
  }
  return false;
}

// Waits (no time limit: CTest's bounds a hang) until `ready` holds while the child runs, sends `signal`
// and returns the child's wait status. Fails when the child ends before it is ready.
int SignalWhenReady(const Child& c, int signal, const std::function<bool()>& ready) {
  int status = 0;
  while (!(CatchesInterrupts(c.pid) && ready())) {
    if (!Running(c, &status)) {
      ADD_FAILURE() << "srsplan ended before it could be interrupted: " << ReadText(c.err);
      return status;
    }
    ::usleep(1000);
  }
  EXPECT_EQ(::kill(c.pid, signal), 0);
  EXPECT_EQ(::waitpid(c.pid, &status, 0), c.pid);
  return status;
}

// The staging folder of a run writing `target`, by the run's pid.
fs::path StagingOf(const fs::path& target, pid_t pid) {
  return target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(pid));
}

// A circle long enough that no run ends before the signal: 400,000 points for KDL.
std::vector<std::string> LongRun(const fs::path& out, bool force) {
  std::vector<std::string> args{"run", SRSPLAN_SOURCE_DIR "/scenarios/circle.yaml", "--out", out.string(),
                                "--solvers", "kdl", "--set", "task.cycles=4000", "--quiet"};
  if (force) args.push_back("--force");
  return args;
}

void ExpectExit(int status, int code, const fs::path& err_file, const std::string& signal_name) {
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0)
                                 << " instead of exiting; stderr: " << ReadText(err_file);
  EXPECT_EQ(WEXITSTATUS(status), code) << ReadText(err_file);
  EXPECT_THAT(ReadText(err_file), HasSubstr("srsplan: interrupted (" + signal_name +
                                            ") and stopped: nothing of this run is left, earlier results are untouched"));
}

TEST(InterruptCli, SigintDuringARunRemovesWhatItStagedAndNothingElse) {
  ScopedTempDir tmp("interrupt");
  ScopedTempDir logs("interrupt_logs");
  const fs::path work = tmp / "work";
  WriteText(work / "keep.txt", "keep\n");
  WriteText(work / ".out.tmp-1" / "not_ours.txt", "a staging name of another process\n");
  const fs::path out = work / "new_a" / "new_b" / "out";
  const std::string before = TreeSnapshot(tmp.path());
  const Child c = StartChild(LongRun(out, false), logs.path());
  const int status = SignalWhenReady(c, SIGINT, [&] { return fs::exists(StagingOf(out, c.pid) / ".srsplan-results"); });
  ExpectExit(status, 130, c.err, "SIGINT");
  EXPECT_EQ(TreeSnapshot(tmp.path()), before) << "the staging folder and the parents the run created must be gone";
  EXPECT_EQ(ReadText(c.out), "");
}

TEST(InterruptCli, SigtermDuringARunWithForceKeepsThePreviousResults) {
  ScopedTempDir tmp("interrupt");
  ScopedTempDir logs("interrupt_logs");
  const fs::path out = tmp / "out";
  const auto first = RunSrsplan(tmp.path(), "run '" SRSPLAN_SOURCE_DIR "/scenarios/circle.yaml' --out '" + out.string() +
                                                "' --solvers srs --set task.cycles=1 --set outputs.plots=false");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string before = TreeSnapshot(tmp.path());
  const Child c = StartChild(LongRun(out, true), logs.path());
  const int status = SignalWhenReady(c, SIGTERM, [&] { return fs::exists(StagingOf(out, c.pid) / ".srsplan-results"); });
  ExpectExit(status, 143, c.err, "SIGTERM");
  EXPECT_EQ(TreeSnapshot(tmp.path()), before) << "the earlier results must be exactly as they were";
}

// A benchmark stops too, and writes no JSON.
TEST(InterruptCli, SigintDuringBenchIkWritesNothing) {
  ScopedTempDir tmp("interrupt");
  ScopedTempDir logs("interrupt_logs");
  const fs::path json = tmp / "bench.json";
  const std::string before = TreeSnapshot(tmp.path());
  const Child c = StartChild({"bench", "ik", "--solvers", "kdl", "--samples", "300000", "--json", json.string(), "--quiet"},
                        logs.path());
  const int status = SignalWhenReady(c, SIGINT, [] { return true; });
  ExpectExit(status, 130, c.err, "SIGINT");
  EXPECT_EQ(TreeSnapshot(tmp.path()), before);
}

}  // namespace
}  // namespace srsplan
