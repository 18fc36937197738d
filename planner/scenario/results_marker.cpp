#include "planner/scenario/results_marker.h"

#include <ctime>
#include <fstream>

namespace srsplan::scenario {

namespace {

constexpr const char* kFirstLine = "srsplan results folder (srsplan run --force may replace it; nothing else is)";

}  // namespace

std::string ResultsMarkerText(const std::string& command_line) {
  char when[32] = "unknown";
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  if (::gmtime_r(&now, &utc)) std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return std::string(kFirstLine) + "\ncommand: " + command_line + "\nversion: " SRSPLAN_VERSION "\ntime: " + when + "\n";
}

bool HasResultsMarker(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path marker = dir / kResultsMarkerFile;
  if (!fs::is_regular_file(fs::symlink_status(marker, ec))) return false;
  std::ifstream in(marker, std::ios::binary);
  std::string line;
  return in && std::getline(in, line) && line == kFirstLine;
}

std::string QuotedCommandLine(int argc, const char* const* argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i] ? argv[i] : "";
    bool plain = !arg.empty();
    for (const char c : arg) {
      const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                        std::string("-_./=:,+@%").find(c) != std::string::npos;
      plain = plain && safe;
    }
    std::string quoted = arg;
    if (!plain) {
      quoted = "'";
      for (const char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
      quoted += "'";
    }
    out += (i ? " " : "") + quoted;
  }
  return out;
}

}  // namespace srsplan::scenario
