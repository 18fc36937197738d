// Every shipped scenario, mutated key by key (deleted, given a value of another type, duplicated), is
// either accepted or refused with a ScenarioError whose message starts with a scenario file's name and
// names a field: no yaml-cpp exception, no other error type, no message without a field.
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "planner/scenario/scenario_loader.h"
#include "tests/test_support.h"

namespace srsplan::scenario {
namespace {

namespace fs = std::filesystem;

const fs::path kScenarios = SRSPLAN_SOURCE_DIR "/scenarios";

// A path to one key: map keys and sequence indices from the root.
using KeyPath = std::vector<std::string>;

// Every key path of a map (recursively, through sequences).
void KeyPaths(const YAML::Node& node, KeyPath prefix, std::vector<KeyPath>* out) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      KeyPath p = prefix;
      p.push_back(kv.first.Scalar());
      out->push_back(p);
      KeyPaths(kv.second, p, out);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      KeyPath p = prefix;
      p.push_back("#" + std::to_string(i));
      KeyPaths(node[i], p, out);
    }
  }
}

enum class Mutation { kDelete, kRetype, kDuplicate };

// Emits `node` as YAML, applying `mutation` to the key at `target` (relative paths of the scenarios
// folder made absolute, so the mutant can live elsewhere).
void Emit(YAML::Emitter& out, const YAML::Node& node, const KeyPath& here, const KeyPath& target, Mutation mutation) {
  if (node.IsMap()) {
    out << YAML::BeginMap;
    for (const auto& kv : node) {
      KeyPath p = here;
      p.push_back(kv.first.Scalar());
      if (p == target && mutation == Mutation::kDelete) continue;
      const int copies = p == target && mutation == Mutation::kDuplicate ? 2 : 1;
      for (int k = 0; k < copies; ++k) {
        out << YAML::Key << kv.first.Scalar() << YAML::Value;
        if (p == target && mutation == Mutation::kRetype) {
          // Another type: a scalar becomes a map, a map a list, a list a scalar.
          if (kv.second.IsScalar() || kv.second.IsNull()) {
            out << YAML::Flow << YAML::BeginMap << YAML::Key << "retyped" << YAML::Value << 1 << YAML::EndMap;
          } else if (kv.second.IsMap()) {
            out << YAML::Flow << YAML::BeginSeq << 1 << YAML::EndSeq;
          } else {
            out << "retyped";
          }
        } else {
          Emit(out, kv.second, p, target, mutation);
        }
      }
    }
    out << YAML::EndMap;
  } else if (node.IsSequence()) {
    out << YAML::BeginSeq;
    for (std::size_t i = 0; i < node.size(); ++i) {
      KeyPath p = here;
      p.push_back("#" + std::to_string(i));
      Emit(out, node[i], p, target, mutation);
    }
    out << YAML::EndSeq;
  } else if (node.IsScalar()) {
    const std::string& text = node.Scalar();
    const bool relative_file = (text.rfind("../", 0) == 0 || text.size() > 5) && fs::exists(kScenarios / text) &&
                               !fs::is_directory(kScenarios / text);
    if (relative_file) {
      out << (kScenarios / text).lexically_normal().string();
    } else if (node.Tag() == "!") {
      out << YAML::DoubleQuoted << text;
    } else {
      out << text;
    }
  } else {
    out << YAML::Null;
  }
}

std::string Describe(const KeyPath& path, Mutation mutation) {
  std::string out = mutation == Mutation::kDelete ? "delete " : mutation == Mutation::kRetype ? "retype " : "duplicate ";
  for (std::size_t i = 0; i < path.size(); ++i) out += (i ? "." : "") + path[i];
  return out;
}

TEST(ScenarioMutations, EveryErrorNamesTheFileAndAField) {
  srsplan::testing::ScopedTempDir tmp("mutations");
  // "FILE: FIELD: what": FIELD a dotted path of keys with [index]es (the field a message names).
  const std::regex field(R"(^[A-Za-z_][A-Za-z0-9_]*(\[[0-9]+\])*(\.[A-Za-z_][A-Za-z0-9_]*(\[[0-9]+\])*)*$)");
  int mutants = 0, refused = 0;
  for (const auto& entry : fs::directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".yaml") continue;
    const YAML::Node root = YAML::LoadFile(entry.path().string());
    std::vector<KeyPath> paths;
    KeyPaths(root, {}, &paths);
    for (const KeyPath& path : paths) {
      for (Mutation m : {Mutation::kDelete, Mutation::kRetype, Mutation::kDuplicate}) {
        const std::string what = entry.path().filename().string() + ": " + Describe(path, m);
        SCOPED_TRACE(what);
        YAML::Emitter out;
        Emit(out, root, {}, path, m);
        ASSERT_TRUE(out.good()) << out.GetLastError();
        const fs::path file = tmp / ("mutant_" + std::to_string(mutants++) + "_" + entry.path().filename().string());
        srsplan::testing::WriteText(file, std::string(out.c_str()) + "\n");
        try {
          LoadScenarioPlan(file.string());
        } catch (const ScenarioError& e) {
          ++refused;
          const std::string message = e.what();
          // The mutant's name, or (a sweep) the name of the scenario file it runs.
          const std::string::size_type yaml = message.find(".yaml: ");
          ASSERT_NE(yaml, std::string::npos) << message;
          const std::string prefix = message.substr(0, yaml + 5);
          EXPECT_TRUE(prefix == file.string() || fs::exists(prefix)) << message;
          const std::string rest = message.substr(yaml + 7);
          const std::string::size_type colon = rest.find(": ");
          ASSERT_NE(colon, std::string::npos) << message;
          EXPECT_TRUE(std::regex_match(rest.substr(0, colon), field)) << "names no field: " << message;
        } catch (const std::exception& e) {
          ADD_FAILURE() << "not a ScenarioError: " << e.what();
        }
      }
    }
  }
  // Most mutants are refused (a required key deleted, a wrong type, a duplicate); some are valid files.
  EXPECT_GT(mutants, 500);
  EXPECT_GT(refused, mutants / 2);
  std::printf("%d mutants, %d refused\n", mutants, refused);
}

}  // namespace
}  // namespace srsplan::scenario
