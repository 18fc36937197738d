// CLI tests of what `srsplan run --force` may replace: only a folder srsplan wrote (its marker), never one
// that is or holds an input of the run (scenario, URDF, mesh, scene file, package folder), and the check
// comes before any work. The real program (SRSPLAN_BINARY); the oracle is the file tree, snapshotted byte
// for byte (names, contents, modes) before and after every refused run.
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/test_support.h"

namespace srsplan {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using srsplan::testing::CliRun;
using srsplan::testing::IiwaUrdfPath;
using srsplan::testing::ReadText;
using srsplan::testing::ReplaceOnce;
using srsplan::testing::RunSrsplan;
using srsplan::testing::ScopedTempDir;
using srsplan::testing::TreeSnapshot;
using srsplan::testing::WriteText;

const char* kMarker = ".srsplan-results";

// A short circle on the bundled iiwa (by absolute path), with `extra` appended.
std::string CircleYaml(const std::string& extra = "") {
  return "robot: {urdf: " + IiwaUrdfPath() + "}\n"
         "initial_joints: {values: [0.526, -0.609, 0, -1.431, 0, -1.102, 0.526], convention: paper}\n"
         "solvers: {srs: {}}\ntask: {kind: circle, radius_m: 0.05, points_per_cycle: 8, cycles: 1}\n"
         "outputs: {plots: false}\n" + extra;
}

std::string ForceRun(const fs::path& scenario, const fs::path& out, const std::string& more = "") {
  return "run '" + scenario.string() + "' --out '" + out.string() + "' --force --quiet" + more;
}

// An ASCII STL of one triangle.
const char* kTriangleStl = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0.1 0 0\nvertex 0 0.1 0\n"
                           "endloop\nendfacet\nendsolid t\n";

// Runs `args` in `tmp`, expects a refusal naming `message` with exit 1 and nothing printed on stdout, and
// the whole of `tmp` byte-for-byte as before.
void ExpectRefused(const ScopedTempDir& tmp, const std::string& args, const std::string& message) {
  const std::string before = TreeSnapshot(tmp.path());
  const CliRun r = RunSrsplan(tmp.path(), args);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr(message));
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(TreeSnapshot(tmp.path()), before) << "a refused run must leave every file as it was";
}

// The data loss: the scenario's own folder as --out with --force.
TEST(ResultsFolderCli, ForceRefusesAFolderSrsplanDidNotWrite) {
  ScopedTempDir tmp("force_cli");
  const fs::path dir = tmp / "some_dir";
  WriteText(dir / "circle.yaml", CircleYaml());
  WriteText(dir / "notes.txt", "mine\n");
  fs::permissions(dir / "notes.txt", fs::perms::owner_read);
  ExpectRefused(tmp, ForceRun(dir / "circle.yaml", dir),
                dir.string() + ": not a srsplan results folder; remove it yourself or choose another --out");
  // An empty folder is no exception: srsplan did not make it.
  fs::create_directory(tmp / "empty");
  ExpectRefused(tmp, ForceRun(dir / "circle.yaml", tmp / "empty"), "not a srsplan results folder");
}

// A results folder the user later put an input of this run into.
TEST(ResultsFolderCli, ForceRefusesAResultsFolderHoldingTheRunsInputs) {
  ScopedTempDir tmp("force_cli");
  const fs::path out = tmp / "out";
  WriteText(tmp / "first.yaml", CircleYaml());
  ASSERT_EQ(RunSrsplan(tmp.path(), ForceRun(tmp / "first.yaml", out)).exit_code, 0);
  ASSERT_TRUE(fs::exists(out / kMarker));

  // The scenario itself.
  WriteText(out / "circle.yaml", CircleYaml());
  ExpectRefused(tmp, ForceRun(out / "circle.yaml", out), "holds '" + (out / "circle.yaml").string() + "', an input of this run");
  // The URDF (its meshes found through the bundled package folder).
  WriteText(out / "robot" / "arm.urdf", ReadText(IiwaUrdfPath()));
  WriteText(tmp / "urdf.yaml", ReplaceOnce(CircleYaml(), "robot: {urdf: " + IiwaUrdfPath() + "}",
                                           "robot: {urdf: out/robot/arm.urdf, package_path: [" +
                                               srsplan::testing::MeshesDir() + "]}"));
  ExpectRefused(tmp, ForceRun(tmp / "urdf.yaml", out), "holds '" + (out / "robot" / "arm.urdf").string() + "'");
  // The robot's package folder (and so its meshes), through a link inside the results folder.
  fs::create_directories(out / "pkgs");
  fs::create_directory_symlink(fs::path(srsplan::testing::MeshesDir()) / "iiwa14", out / "pkgs" / "iiwa14_description");
  WriteText(tmp / "pkg.yaml", ReplaceOnce(CircleYaml(), "robot: {urdf: " + IiwaUrdfPath() + "}",
                                          "robot: {urdf: " + IiwaUrdfPath() + ", package_path: [out/pkgs]}"));
  ExpectRefused(tmp, ForceRun(tmp / "pkg.yaml", out), "holds '" + (out / "pkgs").string() + "'");
  // A mesh obstacle's file.
  WriteText(out / "parts" / "tri.stl", kTriangleStl);
  WriteText(tmp / "mesh.yaml",
            CircleYaml("scene: {obstacles: [{name: tri, mesh: {file: out/parts/tri.stl}, position_m: [1.5, 1.5, 0]}]}\n"));
  WriteText(tmp / "outside_mesh.yaml",
            CircleYaml("scene: {obstacles: [{name: tri, mesh: {file: parts/tri.stl}, position_m: [1.5, 1.5, 0]}]}\n"));
  ExpectRefused(tmp, ForceRun(tmp / "mesh.yaml", out), "holds '" + (out / "parts" / "tri.stl").string() + "'");
  // A scene file (its mesh elsewhere).
  WriteText(tmp / "parts" / "tri.stl", kTriangleStl);
  WriteText(out / "scene.yaml", "obstacles: [{name: tri, mesh: {file: " + (tmp / "parts" / "tri.stl").string() +
                                    "}, position_m: [1.5, 1.5, 0]}]\n");
  WriteText(tmp / "scene_file.yaml", CircleYaml("scene_file: out/scene.yaml\n"));
  ExpectRefused(tmp, ForceRun(tmp / "scene_file.yaml", out), "holds '" + (out / "scene.yaml").string() + "'");
  // The current folder (the test's), whatever it holds.
  ExpectRefused(tmp, "run '" + (tmp / "first.yaml").string() + "' --out . --force",
                ".: refusing to write results over the current folder or one above it");

  // Without the inputs inside, the same folder is replaced.
  fs::remove(out / "circle.yaml");
  fs::remove_all(out / "robot");
  fs::remove_all(out / "pkgs");
  fs::remove_all(out / "parts");
  fs::remove(out / "scene.yaml");
  const CliRun r = RunSrsplan(tmp.path(), ForceRun(tmp / "outside_mesh.yaml", out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / kMarker));
  EXPECT_THAT(ReadText(out / kMarker), HasSubstr("\ncommand: " SRSPLAN_BINARY " run " + (tmp / "outside_mesh.yaml").string() +
                                                  " --out " + out.string() + " --force --quiet\n"));
}

// The check comes before any work: a run that would fail later (a path out of reach, a plan whose goal
// cannot be solved) reports the refusal, not its own error.
TEST(ResultsFolderCli, TheRefusalComesBeforeAnyWork) {
  ScopedTempDir tmp("force_cli");
  fs::create_directory(tmp / "mine");
  WriteText(tmp / "far.yaml", ReplaceOnce(CircleYaml(), "radius_m: 0.05", "radius_m: 0.5, center_direction: [-1, 0, 0]"));
  ExpectRefused(tmp, ForceRun(tmp / "far.yaml", tmp / "mine"), "not a srsplan results folder");
  const CliRun far = RunSrsplan(tmp.path(), ForceRun(tmp / "far.yaml", tmp / "new"));
  EXPECT_THAT(far.err, HasSubstr("is out of the arm's reach")) << "the oracle: without the refusal the run fails later";

  const std::string plan = ReplaceOnce(ReadText(SRSPLAN_SOURCE_DIR "/scenarios/plan_insert_line.yaml"),
                                       "urdf: ../meshes/iiwa14/urdf/iiwa14.urdf", "urdf: " + IiwaUrdfPath());
  WriteText(tmp / "plan.yaml", ReplaceOnce(plan, "position_m: [0.55, 0.2, 0.2]", "position_m: [3.0, 0.2, 0.2]"));
  ExpectRefused(tmp, ForceRun(tmp / "plan.yaml", tmp / "mine"), "not a srsplan results folder");
  const CliRun bad_goal = RunSrsplan(tmp.path(), ForceRun(tmp / "plan.yaml", tmp / "new"));
  EXPECT_THAT(bad_goal.err, HasSubstr("plan.yaml: task.goal_pose: "));
  EXPECT_FALSE(fs::exists(tmp / "new"));
}

// Sweeps: the results folder holds one sub-folder per run; --force replaces the whole of it, and a
// sub-folder alone is refused (it is part of the sweep's results).
TEST(ResultsFolderCli, ForceReplacesASweepAndRefusesItsSubFolders) {
  ScopedTempDir tmp("force_cli");
  WriteText(tmp / "circle.yaml", CircleYaml());
  WriteText(tmp / "sweep.yaml", "name: sweep\nsweep: {scenarios: [circle.yaml], position_tolerance_m: [1.0e-3, 1.0e-6]}\n");
  const fs::path out = tmp / "out";
  ASSERT_EQ(RunSrsplan(tmp.path(), ForceRun(tmp / "sweep.yaml", out)).exit_code, 0);
  ASSERT_TRUE(fs::exists(out / "circle_tol_1e-03" / "metrics.json"));
  EXPECT_TRUE(fs::exists(out / kMarker));
  EXPECT_FALSE(fs::exists(out / "circle_tol_1e-03" / kMarker)) << "one marker, on the folder --force may replace";
  WriteText(out / "circle_tol_1e-03" / "stale.txt", "from before");
  const CliRun again = RunSrsplan(tmp.path(), ForceRun(tmp / "sweep.yaml", out));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_FALSE(fs::exists(out / "circle_tol_1e-03" / "stale.txt")) << "the whole sweep folder was replaced";
  EXPECT_TRUE(fs::exists(out / "sweep.json"));
  ExpectRefused(tmp, ForceRun(tmp / "circle.yaml", out / "circle_tol_1e-03"),
                "circle_tol_1e-03: is inside the srsplan results folder '" + out.string() + "'");
}

}  // namespace
}  // namespace srsplan
