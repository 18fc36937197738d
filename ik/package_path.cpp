#include "ik/package_path.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace srsplan {
namespace fs = std::filesystem;

namespace {

// The <name> of a ROS package manifest, or "" when there is none.
std::string ManifestName(const fs::path& dir) {
  std::ifstream in(dir / "package.xml");
  if (!in) return {};
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const auto open = text.find("<name>");
  if (open == std::string::npos) return {};
  const auto begin = open + 6;
  const auto close = text.find("</name>", begin);
  if (close == std::string::npos) return {};
  std::string name = text.substr(begin, close - begin);
  const auto first = name.find_first_not_of(" \t\r\n");
  const auto last = name.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? std::string{} : name.substr(first, last - first + 1);
}

bool IsPackage(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  return dir.filename() == name || ManifestName(dir) == name;
}

bool IsFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

}  // namespace

MeshNotFound DescribeMeshNotFound(const std::string& uri, const std::vector<std::string>& package_path,
                                  const std::vector<std::string>& tried, bool package_found) {
  auto quoted = [](const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
    return out;
  };
  const std::string kPackage = "package://";
  MeshNotFound out;
  out.detail = "file not found";
  if (uri.rfind(kPackage, 0) == 0 && !package_found) {
    out.package_not_found = true;
    const std::string rest = uri.substr(kPackage.size());
    const std::string name = rest.substr(0, rest.find('/'));
    if (name.empty() || rest.find('/') == std::string::npos) {
      out.detail = "malformed package:// URI (expected package://NAME/path)";
      return out;
    }
    out.detail = "package '" + name + "' not found in the package path (" +
                 (package_path.empty() ? std::string("no folders given") : quoted(package_path)) +
                 ") nor in a folder above the URDF";
  }
  out.detail += tried.empty() ? std::string(" (no candidate path)") : "; tried " + quoted(tried);
  return out;
}

std::vector<std::string> SplitSearchPath(const std::string& colon_separated) {
  std::vector<std::string> out;
  std::stringstream ss(colon_separated);
  std::string item;
  while (std::getline(ss, item, ':')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

std::vector<std::string> PackagePathFromEnvironment() {
  const char* value = std::getenv("ROS_PACKAGE_PATH");
  return value ? SplitSearchPath(value) : std::vector<std::string>{};
}

std::optional<std::string> ResolveMeshUri(const std::string& uri, const std::string& urdf_directory,
                                          const std::vector<std::string>& package_path,
                                          std::vector<std::string>* tried, bool* package_found) {
  if (package_found) *package_found = false;
  auto found_package = [&] {
    if (package_found) *package_found = true;
  };
  auto attempt = [&](const fs::path& p) -> bool {
    if (tried) tried->push_back(p.string());
    return IsFile(p);
  };

  const std::string kPackage = "package://";
  const std::string kFile = "file://";
  if (uri.rfind(kPackage, 0) == 0) {
    const std::string rest_all = uri.substr(kPackage.size());
    const auto slash = rest_all.find('/');
    if (slash == std::string::npos || slash == 0) return std::nullopt;
    const std::string name = rest_all.substr(0, slash);
    const fs::path rest = rest_all.substr(slash + 1);
    for (const std::string& d : package_path) {
      const fs::path dir(d);
      std::error_code ec_name;
      if (fs::is_directory(dir / name, ec_name)) found_package();
      if (attempt(dir / name / rest)) return (dir / name / rest).string();
      if (IsPackage(dir, name)) {
        found_package();
        if (attempt(dir / rest)) return (dir / rest).string();
      }
      std::error_code ec;
      if (fs::is_directory(dir, ec)) {
        // Advance with error codes: an unreadable entry ends the scan instead of throwing.
        for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
          const fs::path& sub = it->path();
          std::error_code ec_sub;
          if (fs::is_directory(sub, ec_sub) && sub.filename() != name && ManifestName(sub) == name) {
            found_package();
            if (attempt(sub / rest)) return (sub / rest).string();
          }
        }
      }
    }
    // The package the URDF itself lives in, found by walking up from its folder.
    if (!urdf_directory.empty()) {
      std::error_code ec;
      fs::path dir = fs::weakly_canonical(fs::absolute(urdf_directory, ec), ec);
      for (; !dir.empty(); dir = dir.parent_path()) {
        if (IsPackage(dir, name)) {
          found_package();
          if (attempt(dir / rest)) return (dir / rest).string();
        }
        if (dir == dir.parent_path()) break;
      }
    }
    return std::nullopt;
  }
  if (uri.rfind(kFile, 0) == 0) {
    const fs::path p = uri.substr(kFile.size());
    if (attempt(p)) return p.string();
    return std::nullopt;
  }
  fs::path p(uri);
  if (p.is_relative() && !urdf_directory.empty()) p = fs::path(urdf_directory) / p;
  if (attempt(p)) return p.lexically_normal().string();
  return std::nullopt;
}

}  // namespace srsplan
