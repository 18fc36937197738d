#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "planner/scenario/yaml_reader_internal.h"

namespace srsplan::scenario::internal {

namespace fs = std::filesystem;

void Doc::Fail(const std::string& field, const std::string& what) const {
  throw ScenarioError(file_, field, what);
}

std::string Doc::Resolve(const std::string& p) const {
  const fs::path path(p);
  return path.is_absolute() ? p : (fs::path(file_).parent_path() / path).lexically_normal().string();
}

std::string Join(const std::string& field, const std::string& key) { return field.empty() ? key : field + "." + key; }
std::string Index(const std::string& field, std::size_t i) { return field + "[" + std::to_string(i) + "]"; }

std::string Joined(const std::vector<std::string>& items, const char* separator) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : separator) + s;
  return out;
}

std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  if (node.IsMap()) return "a map";
  if (node.Tag() == "!") return "\"" + node.Scalar() + "\"";  // quoted: a string, not a number
  return node.Scalar();
}

std::string Written(const YAML::Node& node) {
  if (node.IsDefined() && node.IsSequence()) {
    std::string out = "[";
    for (std::size_t i = 0; i < node.size(); ++i) {
      if (!node[i].IsScalar()) return Describe(node);
      out += (i ? ", " : "") + Describe(node[i]);
    }
    return out + "]";
  }
  return Describe(node);
}

bool IsUtf8(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    int extra = 0;
    unsigned int cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      extra = 1;
      cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2;
      cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      extra = 3;
      cp = c & 0x07;
    } else {
      return false;
    }
    if (i + static_cast<std::size_t>(extra) >= n) return false;  // cut short
    for (int k = 1; k <= extra; ++k) {
      if ((s[i + static_cast<std::size_t>(k)] & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (s[i + static_cast<std::size_t>(k)] & 0x3F);
    }
    const unsigned int min_cp[] = {0, 0x80, 0x800, 0x10000};
    if (cp < min_cp[extra] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += static_cast<std::size_t>(extra) + 1;
  }
  return true;
}

namespace {
bool IsPlainScalar(const YAML::Node& node) { return node.IsDefined() && node.IsScalar() && node.Tag() != "!"; }
}  // namespace

YAML::Node Child(const YAML::Node& node, const std::string& key) {
  const YAML::Node& c = node;  // const access never inserts
  if (!node.IsDefined() || !node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node value = c[key];  // yaml-cpp's "invalid" node when the key is missing: never handed out
  return value.IsDefined() ? value : YAML::Node(YAML::NodeType::Undefined);
}

bool Has(const YAML::Node& node, const std::string& key) { return Child(node, key).IsDefined(); }

void CheckMap(const Doc& doc, const YAML::Node& node, const std::string& field, const std::vector<std::string>& allowed) {
  if (!node.IsMap()) doc.Fail(field, "expected a map, got " + Describe(node));
  std::set<std::string> seen;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) doc.Fail(field, "expected text keys, got " + Describe(kv.first));
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second) doc.Fail(Join(field, key), "duplicate key");
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      doc.Fail(Join(field, key), "unknown key (expected one of: " + Joined(allowed) + ")");
    }
  }
}

double Number(const Doc& doc, const YAML::Node& node, const std::string& field, const char* expected) {
  if (IsPlainScalar(node)) {
    const std::string& s = node.Scalar();
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (!s.empty() && end == s.c_str() + s.size() && errno == 0 && std::isfinite(v)) return v;
  }
  doc.Fail(field, std::string("expected ") + expected + ", got " + Describe(node));
}

double Positive(const Doc& doc, const YAML::Node& node, const std::string& field) {
  const double v = Number(doc, node, field, "a positive number");
  if (!(v > 0)) doc.Fail(field, "expected a positive number, got " + Describe(node));
  return v;
}

double NonNegative(const Doc& doc, const YAML::Node& node, const std::string& field) {
  const double v = Number(doc, node, field, "a non-negative number");
  if (v < 0) doc.Fail(field, "expected a non-negative number, got " + Describe(node));
  return v;
}

long long Integer(const Doc& doc, const YAML::Node& node, const std::string& field, long long min_value,
                  long long max_value) {
  const std::string expected = min_value == 1   ? "a positive integer"
                               : min_value == 0 ? "a non-negative integer"
                                                : "an integer >= " + std::to_string(min_value);
  if (IsPlainScalar(node)) {
    const std::string& s = node.Scalar();
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (!s.empty() && end == s.c_str() + s.size() && errno == 0 && v >= min_value) {
      if (v > max_value) doc.Fail(field, "expected at most " + std::to_string(max_value) + ", got " + Describe(node));
      return v;
    }
  }
  doc.Fail(field, "expected " + expected + ", got " + Describe(node));
}

double NumberIn(const Doc& doc, const YAML::Node& node, const std::string& field, const planner::ValueRange& range) {
  if (!IsPlainScalar(node)) doc.Fail(field, "expected " + range.Expected() + ", got " + Describe(node));
  const planner::ValueRange::Parsed p = range.Parse(node.Scalar());
  if (!p.value) doc.Fail(field, p.error);
  return *p.value;
}

Eigen::Vector3d Vector3In(const Doc& doc, const YAML::Node& node, const std::string& field,
                          const planner::ValueRange& range) {
  if (!node.IsDefined() || !node.IsSequence() || node.size() != 3) {
    doc.Fail(field, "expected a list of 3 numbers, got " + Describe(node));
  }
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) v[static_cast<int>(i)] = NumberIn(doc, node[i], Index(field, i), range);
  return v;
}

Eigen::Vector3d Direction(const Doc& doc, const YAML::Node& node, const std::string& field) {
  const Eigen::Vector3d d = Vector3In(doc, node, field, planner::kDirectionComponentRange);
  // stableNorm: [0, 1e308, -1] has a length, which the plain norm overflows to infinity.
  if (!(d.stableNorm() >= 1e-9)) doc.Fail(field, "expected a nonzero direction (length at least 1e-9), got " + Written(node));
  return d.stableNormalized();
}

bool Bool(const Doc& doc, const YAML::Node& node, const std::string& field) {
  if (IsPlainScalar(node)) {
    if (node.Scalar() == "true") return true;
    if (node.Scalar() == "false") return false;
  }
  doc.Fail(field, "expected true or false, got " + Describe(node));
}

std::string Text(const Doc& doc, const YAML::Node& node, const std::string& field) {
  if (!node.IsDefined() || !node.IsScalar()) doc.Fail(field, "expected text, got " + Describe(node));
  if (!IsUtf8(node.Scalar())) doc.Fail(field, "expected text in UTF-8, got bytes that are not UTF-8");
  return node.Scalar();
}

std::string Choice(const Doc& doc, const YAML::Node& node, const std::string& field,
                   const std::vector<std::string>& choices) {
  if (node.IsDefined() && node.IsScalar() &&
      std::find(choices.begin(), choices.end(), node.Scalar()) != choices.end()) {
    return node.Scalar();
  }
  doc.Fail(field, "expected one of " + Joined(choices) + ", got " + Describe(node));
}

std::vector<double> Numbers(const Doc& doc, const YAML::Node& node, const std::string& field, std::size_t size) {
  if (!node.IsSequence() || node.size() != size) {
    doc.Fail(field, "expected a list of " + std::to_string(size) + " numbers, got " + Describe(node));
  }
  std::vector<double> v;
  for (std::size_t i = 0; i < size; ++i) v.push_back(Number(doc, node[i], Index(field, i)));
  return v;
}

Eigen::Vector3d Vector3(const Doc& doc, const YAML::Node& node, const std::string& field) {
  const auto v = Numbers(doc, node, field, 3);
  return {v[0], v[1], v[2]};
}

std::string Name(const Doc& doc, const YAML::Node& node, const std::string& field) {
  const std::string s = Text(doc, node, field);
  // Names become folder names: no separators, and no leading '.' (".", ".." and hidden folders).
  const bool ok = !s.empty() && s.front() != '.' && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
  if (!ok) doc.Fail(field, "expected letters, digits, '_', '-' or '.' (not first), got " + Describe(node));
  return s;
}

Eigen::Quaterniond Orientation(const Doc& doc, const YAML::Node& node, const std::string& field, bool* given) {
  if (given) *given = false;
  if (Has(node, "rpy_rad") && Has(node, "quaternion_wxyz")) doc.Fail(field, "expected rpy_rad or quaternion_wxyz, not both");
  if (Has(node, "rpy_rad")) {
    const Eigen::Vector3d rpy = Vector3(doc, Child(node, "rpy_rad"), Join(field, "rpy_rad"));
    if (given) *given = true;
    // URDF's convention: R = Rz(yaw) Ry(pitch) Rx(roll).
    return Eigen::Quaterniond(Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()));
  }
  if (Has(node, "quaternion_wxyz")) {
    const std::string qf = Join(field, "quaternion_wxyz");
    const auto w = Numbers(doc, Child(node, "quaternion_wxyz"), qf, 4);
    const Eigen::Quaterniond quat(w[0], w[1], w[2], w[3]);
    if (quat.norm() < 1e-9) doc.Fail(qf, "expected a non-zero quaternion");
    if (given) *given = true;
    return quat.normalized();
  }
  return Eigen::Quaterniond::Identity();
}

YAML::Node ReadYaml(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot read the scenario file (" + std::strerror(errno) + ")");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return YAML::Load(ss.str());
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                        ": malformed YAML: " + e.msg);
  }
}

void ApplyOverride(YAML::Node root, const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) throw ScenarioError("--set " + spec + ": expected FIELD=VALUE");
  std::vector<std::string> keys;
  std::stringstream ss(spec.substr(0, eq));
  for (std::string k; std::getline(ss, k, '.');) {
    if (k.empty()) throw ScenarioError("--set " + spec + ": empty field name");
    keys.push_back(k);
  }
  YAML::Node value;
  try {
    value = YAML::Load(spec.substr(eq + 1));
  } catch (const YAML::ParserException& e) {
    throw ScenarioError("--set " + spec + ": malformed YAML value: " + e.msg);
  }
  if (!root.IsMap()) throw ScenarioError("--set " + spec + ": the scenario is not a map");
  YAML::Node node = root;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string& key = keys[i];
    const bool last = i + 1 == keys.size();
    if (node.IsSequence()) {
      char* end = nullptr;
      const long index = std::strtol(key.c_str(), &end, 10);
      if (end != key.c_str() + key.size() || index < 0 || static_cast<std::size_t>(index) >= node.size()) {
        throw ScenarioError("--set " + spec + ": '" + key + "' is not an index of a list of " +
                            std::to_string(node.size()));
      }
      if (last) {
        node[static_cast<std::size_t>(index)] = value;
      } else {
        YAML::Node next = node[static_cast<std::size_t>(index)];
        node.reset(next);
      }
      continue;
    }
    if (!node.IsMap()) throw ScenarioError("--set " + spec + ": '" + key + "' is below a value that is not a map");
    if (last) {
      node[key] = value;
    } else {
      if (!Has(node, key)) node[key] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = node[key];
      node.reset(next);
    }
  }
}

}  // namespace srsplan::scenario::internal
