#pragma once

#include <filesystem>
#include <string>

namespace srsplan::scenario {

/**
 * @file
 * The marker file every results folder of srsplan carries, so that `--force` replaces only a folder
 * srsplan itself wrote. It holds the command line, the program's version and the time of the run.
 */

/** The marker's file name inside a results folder. */
inline constexpr const char* kResultsMarkerFile = ".srsplan-results";

/** The marker's text: a first line that identifies it, then `command:`, `version:` and `time:` (UTC,
 *  ISO 8601) lines. `command_line` may be empty (library callers). */
std::string ResultsMarkerText(const std::string& command_line);

/** True when `dir` holds a marker: a regular file (not a link) called kResultsMarkerFile whose first
 *  line is the one ResultsMarkerText writes. */
bool HasResultsMarker(const std::filesystem::path& dir);

/** The command line as one string, each argument quoted for a POSIX shell where it needs it. */
std::string QuotedCommandLine(int argc, const char* const* argv);

}  // namespace srsplan::scenario
