// libFuzzer target: any bytes as a scenario file -> a loaded, validated scenario (or sweep) or a
// ScenarioError whose message starts with the file it blames, never a crash, a hang or another exception.
// The bytes are written to scenarios/fuzz.yaml in a private folder that mirrors the repository (meshes/
// and the shipped scenarios linked in), so that the seed corpus (scenarios/*.yaml, with their relative
// paths) loads whole. The robot is loaded once per distinct robot section and then copied: loading the
// iiwa's URDF dominated the time per input, and the loader's own work is what is fuzzed here.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <unistd.h>

#include "planner/scenario/scenario_loader.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

namespace fs = std::filesystem;

// The private folder: ROOT/scenarios/fuzz.yaml beside links to the shipped scenarios, ROOT/meshes linked.
struct Sandbox {
  fs::path root;
  std::string file;
  Sandbox() {
    std::string pattern = (fs::temp_directory_path() / "srsplan-fuzz-scenario-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) srsplan::fuzz::Fail("cannot make a temporary folder");
    root = pattern;
    fs::create_directory(root / "scenarios");
    fs::create_directory_symlink(SRSPLAN_SOURCE_DIR "/meshes", root / "meshes");
    for (const auto& e : fs::directory_iterator(SRSPLAN_SOURCE_DIR "/scenarios")) {
      fs::create_symlink(e.path(), root / "scenarios" / e.path().filename());
    }
    file = (root / "scenarios" / "fuzz.yaml").string();
  }
  ~Sandbox() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
};

std::string Key(const srsplan::scenario::RobotArgs& a) {
  return a.urdf + "\n" + a.base_link + "\n" + a.tip_link + "\n" + a.package_path + "\n" + std::to_string(a.srs_tolerance_mm);
}

srsplan::RobotModel CachedRobot(const srsplan::scenario::RobotArgs& args) {
  static std::map<std::string, srsplan::RobotModel> cache;
  const std::string key = Key(args);
  auto it = cache.find(key);
  if (it == cache.end()) {
    srsplan::RobotModel model = srsplan::scenario::LoadRobot(args, srsplan::scenario::RobotArgsContext::kScenarioFile);
    if (cache.size() > 64) cache.clear();  // bounded: fuzzed file names are many
    it = cache.emplace(key, std::move(model)).first;
  }
  return it->second;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using srsplan::fuzz::Check;
  static const Sandbox sandbox;
  const srsplan::fuzz::CpuTimeBound bound;
  {
    std::ofstream out(sandbox.file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  srsplan::scenario::LoadOptions options;
  options.load_robot = CachedRobot;
  try {
    const srsplan::scenario::ScenarioPlan plan = srsplan::scenario::LoadScenarioPlan(sandbox.file, options);
    Check(!plan.runs.empty(), "a loaded scenario has a run");
    for (const auto& s : plan.runs) {
      Check(s.model != nullptr && s.spec.model == s.model.get(), "every run has its robot");
      Check(s.spec.initial_joints.size() == s.model->num_joints(), "initial joints for every joint");
      Check(s.spec.plan.has_value() || !s.spec.solvers.empty(), "a path run has a solver");
    }
  } catch (const srsplan::scenario::ScenarioError& e) {
    // The message starts with the file to blame: this one, or a file it names (a scene file, a sweep's run,
    // a URDF), followed by ": " or a line number.
    const std::string what = e.what();
    const std::string blamed = what.substr(0, what.find(':'));
    Check(!blamed.empty() && (blamed == sandbox.file || fs::path(blamed).is_absolute() ||
                              what.rfind("--", 0) == 0),
          "a ScenarioError names the file: " + what);
  }
  return 0;
}
