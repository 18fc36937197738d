#include "planner/scenario/machine_info.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace srsplan::scenario {

std::string MachineDescription() {
  std::string model = "unknown CPU";
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(line.find_first_not_of(' ', colon + 1));
      break;
    }
  }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores";
}


std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return "load average " + one + " " + five + " " + fifteen;
}

std::vector<std::string> SplitSolverLabels(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');) {
    if (item.empty()) throw std::invalid_argument("--solvers: empty solver name in '" + list + "'");
    out.push_back(item);
  }
  if (!list.empty() && out.empty()) throw std::invalid_argument("--solvers: no solver named");
  return out;
}

}  // namespace srsplan::scenario
