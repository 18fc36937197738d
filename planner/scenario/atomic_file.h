#pragma once

#include <string>

namespace srsplan::scenario {

/** Writes `contents` to `path` through a temporary file in the same folder and a rename, so a reader
 *  never sees a half-written file and a failed write leaves the old file in place. Throws
 *  std::runtime_error naming the path on failure. */
void WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace srsplan::scenario
