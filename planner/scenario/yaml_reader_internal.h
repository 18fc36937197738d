#pragma once
// Reading YAML documents field by field with errors that name the file, the field and what was
// expected. Internal to planner/scenario: every yaml-cpp type stays in this library.

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <yaml-cpp/yaml.h>

#include "planner/scenario/scenario_error.h"
#include "planner/value_range.h"

namespace srsplan::scenario::internal {

/** Error context of one file; every reader throws ScenarioError. */
class Doc {
 public:
  explicit Doc(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void Fail(const std::string& field, const std::string& what) const;
  const std::string& file() const { return file_; }
  /** A path relative to this file's folder, unless absolute. */
  std::string Resolve(const std::string& path) const;

 private:
  std::string file_;
};

std::string Join(const std::string& field, const std::string& key);
std::string Index(const std::string& field, std::size_t i);
std::string Joined(const std::vector<std::string>& items, const char* separator = ", ");
std::string Fmt(double v);

/** What a value looks like, for "got ..." in messages. */
std::string Describe(const YAML::Node& node);
/** A value as the file writes it, for "got ..." in messages: a scalar's text, a list of scalars as
 *  `[a, b, c]`, otherwise Describe's words. */
std::string Written(const YAML::Node& node);
/** True when `text` is valid UTF-8 (no overlong forms, no surrogates, at most U+10FFFF). */
bool IsUtf8(const std::string& text);

/** node[key] without inserting; an undefined (but valid) node when node is not a map or has no such key,
 *  so that no yaml-cpp InvalidNode escapes a reader. */
YAML::Node Child(const YAML::Node& node, const std::string& key);
bool Has(const YAML::Node& node, const std::string& key);

/** Requires a map whose keys are all in `allowed` (and unique). */
void CheckMap(const Doc& doc, const YAML::Node& node, const std::string& field, const std::vector<std::string>& allowed);

double Number(const Doc& doc, const YAML::Node& node, const std::string& field, const char* expected = "a number");
double Positive(const Doc& doc, const YAML::Node& node, const std::string& field);
double NonNegative(const Doc& doc, const YAML::Node& node, const std::string& field);
/** An integer >= min_value and at most max_value. */
long long Integer(const Doc& doc, const YAML::Node& node, const std::string& field, long long min_value,
                  long long max_value = 10'000'000);
/** A number inside `range` (planner/value_range.h): the message of an out-of-range value is the range's,
 *  the same a command-line flag with that range gives. */
double NumberIn(const Doc& doc, const YAML::Node& node, const std::string& field, const planner::ValueRange& range);
/** Three numbers, each inside `range`. */
Eigen::Vector3d Vector3In(const Doc& doc, const YAML::Node& node, const std::string& field,
                          const planner::ValueRange& range);
/** A direction `[x, y, z]` (components in planner::kDirectionComponentRange, length at least 1e-9),
 *  normalised without overflow; a shorter vector is refused, echoed as written. */
Eigen::Vector3d Direction(const Doc& doc, const YAML::Node& node, const std::string& field);
bool Bool(const Doc& doc, const YAML::Node& node, const std::string& field);
/** A scalar as text; text that is not UTF-8 is refused (it would end up in metrics.json). */
std::string Text(const Doc& doc, const YAML::Node& node, const std::string& field);
std::string Choice(const Doc& doc, const YAML::Node& node, const std::string& field,
                   const std::vector<std::string>& choices);
std::vector<double> Numbers(const Doc& doc, const YAML::Node& node, const std::string& field, std::size_t size);
Eigen::Vector3d Vector3(const Doc& doc, const YAML::Node& node, const std::string& field);
/** A name that may become a folder name: letters, digits, '_', '-', '.', not starting with '.'. */
std::string Name(const Doc& doc, const YAML::Node& node, const std::string& field);
/** A rotation from `rpy_rad: [r, p, y]` (URDF's R = Rz(yaw) Ry(pitch) Rx(roll)) or
 *  `quaternion_wxyz: [w, x, y, z]` under `node`; identity when neither is given, an error for both. */
Eigen::Quaterniond Orientation(const Doc& doc, const YAML::Node& node, const std::string& field, bool* given = nullptr);

/** Reads and parses a YAML file; malformed YAML names the line and column. */
YAML::Node ReadYaml(const std::string& path);

/** Applies `--set FIELD=VALUE` (VALUE in YAML) to a document. */
void ApplyOverride(YAML::Node root, const std::string& spec);

}  // namespace srsplan::scenario::internal
