// The out-of-line helpers of test_support.h.
#include "tests/test_support.h"

#include <algorithm>
#include <sstream>
#include <atomic>
#include <cstdlib>
#include <new>

#include <Eigen/SVD>

// This test program's global operator new: counts heap allocations while a CountAllocations lives.
namespace {
std::atomic<int> g_counting{0};
std::atomic<long> g_allocations{0};
}  // namespace
void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed) > 0) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace srsplan::testing {

CountAllocations::CountAllocations() : start_(g_allocations.load()) { g_counting.fetch_add(1); }
CountAllocations::~CountAllocations() { g_counting.fetch_sub(1); }
long CountAllocations::count() const { return g_allocations.load() - start_; }

Eigen::VectorXd SingularValues(const Jacobian& J) { return Eigen::JacobiSVD<Jacobian>(J).singularValues(); }

namespace {

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

CsvTable ReadCsv(const std::filesystem::path& file) {
  std::stringstream in(ReadText(file));
  CsvTable t;
  std::string line;
  if (!std::getline(in, line)) {
    ADD_FAILURE() << file << ": empty, expected a header line";
    return t;
  }
  t.header = SplitCells(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    t.rows.push_back(SplitCells(line));
    EXPECT_EQ(t.rows.back().size(), t.header.size()) << file << ": row " << t.rows.size() << " has another cell count";
  }
  return t;
}

int CsvTable::Column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "CSV: no column '" << name << "'";
  return -1;
}

std::vector<double> CsvTable::Numbers(const std::string& name) const {
  const int c = Column(name);
  std::vector<double> out;
  if (c < 0) return out;
  for (const auto& row : rows) out.push_back(std::stod(row.at(static_cast<std::size_t>(c))));
  return out;
}

std::vector<Eigen::VectorXd> TrajectoryJoints(const std::filesystem::path& csv, int num_joints) {
  const CsvTable t = ReadCsv(csv);
  std::vector<Eigen::VectorXd> rows(t.rows.size(), Eigen::VectorXd(num_joints));
  for (int j = 0; j < num_joints; ++j) {
    const std::string plain = "q" + std::to_string(j + 1);
    const bool has_plain = std::find(t.header.begin(), t.header.end(), plain) != t.header.end();
    const std::vector<double> column = t.Numbers(has_plain ? plain : plain + "_rad");
    for (std::size_t i = 0; i < column.size() && i < rows.size(); ++i) rows[i][j] = column[i];
  }
  return rows;
}

const nlohmann::json& PlanProjectionMetrics(const nlohmann::json& metrics, const std::string& label) {
  return metrics.at("solvers").at(label);
}

}  // namespace srsplan::testing
