#pragma once

#include <optional>
#include <string>
#include <vector>

namespace srsplan {

/**
 * Resolves a mesh URI of a URDF to a file path.
 *  - `package://NAME/rest`: for each directory D of `package_path` in order, D/NAME/rest, then D/rest
 *    when D itself is package NAME (its folder is called NAME or its package.xml says so), then
 *    D/X/rest for a sub-folder X of D whose package.xml names NAME; finally the folders above
 *    `urdf_directory`, nearest first, that are package NAME.
 *  - `file:///abs/path`: the absolute path.
 *  - anything else: a path, relative to `urdf_directory` unless absolute.
 * Returns std::nullopt when no existing file is found; `tried` (if given) receives the candidates and
 * `package_found` (if given) whether a folder of package NAME was found at all.
 */
std::optional<std::string> ResolveMeshUri(const std::string& uri, const std::string& urdf_directory,
                                          const std::vector<std::string>& package_path,
                                          std::vector<std::string>* tried = nullptr, bool* package_found = nullptr);

/** Why a mesh URI resolved to no file, for messages. */
struct MeshNotFound {
  /** "file not found; tried 'a', 'b'", or for a package:// URI whose package no folder holds "package 'NAME'
   *  not found in the package path ('d1', ...) nor in a folder above the URDF; tried ...", or "malformed
   *  package:// URI (expected package://NAME/path)". */
  std::string detail;
  /** The URI is package:// and no folder of its package was found (the fix is a package path). */
  bool package_not_found{false};
};

/** The MeshNotFound of `uri` from what ResolveMeshUri reported (`tried`, `package_found`) with `package_path`. */
MeshNotFound DescribeMeshNotFound(const std::string& uri, const std::vector<std::string>& package_path,
                                  const std::vector<std::string>& tried, bool package_found);

/** Splits a colon-separated list of directories (as in ROS_PACKAGE_PATH), dropping empty entries. */
std::vector<std::string> SplitSearchPath(const std::string& colon_separated);

/** The directories of the ROS_PACKAGE_PATH environment variable (empty when unset). The library
 *  never reads the environment by itself: callers pass this to RobotModelOptions::package_path. */
std::vector<std::string> PackagePathFromEnvironment();

}  // namespace srsplan
