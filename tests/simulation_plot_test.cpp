// The simulation figure of plots.gp (planner/scenario/gnuplot_plots): its two panels (depth, slip)
// share one time axis, and a sample whose bolt is in a state the thread forbids (off its helix, past
// the seat) is marked on the depth axis, never drawn as a depth. Checked on the script's text and on
// what gnuplot itself computes from it: the figure's commands are run with `set table`, which writes
// every curve's points (x, y, in range / undefined) instead of drawing them. The expected points are
// the constructed samples' own values and states.
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "planner/scenario/gnuplot_plots.h"
#include "planner/scenario/results_writer.h"
#include "planner/screw_sequence.h"
#include "tests/test_support.h"

namespace srsplan::scenario {
namespace {

namespace fs = std::filesystem;
using planner::BoltState;
using srsplan::testing::ReadText;
using srsplan::testing::RunProgram;
using srsplan::testing::ScopedTempDir;
using srsplan::testing::WriteText;

PlotSpec SimulationSpec() {
  PlotSpec spec;
  spec.title = "screw";
  spec.labels = {"a", "b"};
  spec.simulation = true;
  return spec;
}

// The commands of the simulation figure's PNG (between its `set output` and `unset output`).
std::string SimulationFigure(const std::string& script) {
  const std::string begin = "set output 'simulation.png'\n";
  const std::size_t at = script.find(begin);
  if (at == std::string::npos) return "";
  const std::size_t from = at + begin.size();
  return script.substr(from, script.find("unset output\n", from) - from);
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(SimulationPlot, BothPanelsShareOneTimeAxisSetBeforeTheMultiplot) {
  const std::string fig = SimulationFigure(PlotScript(SimulationSpec()));
  ASSERT_FALSE(fig.empty());
  const std::size_t multiplot = fig.find("set multiplot");
  ASSERT_NE(multiplot, std::string::npos);
  // One x range for the figure, set before the panels, none of them changes it or its margins.
  EXPECT_EQ(Count(fig, "set xrange"), 1);
  EXPECT_LT(fig.find("set xrange [0:t_end]"), multiplot);
  EXPECT_LT(fig.find("set lmargin at screen"), multiplot);
  EXPECT_LT(fig.find("set rmargin at screen"), multiplot);
  const std::string panels = fig.substr(multiplot);
  for (const char* changes : {"set xrange", "autoscale", "set lmargin", "set rmargin", "set logscale", "set x2"}) {
    EXPECT_EQ(panels.find(changes), std::string::npos) << changes;
  }
  EXPECT_EQ(Count(panels, "\nplot "), 2);  // two panels
  // t_end covers every solver's samples.
  EXPECT_EQ(Count(fig, "stats 'simulation_a.csv'"), 1);
  EXPECT_EQ(Count(fig, "stats 'simulation_b.csv'"), 1);
}

struct Curve {
  std::string title;
  std::vector<double> x, y;
  std::vector<char> type;  // i: in range, o: out of range, u: undefined (not drawn)
};

std::vector<Curve> ReadTable(const std::string& text) {
  std::vector<Curve> curves;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# Curve title: ", 0) == 0) {
      curves.push_back({line.substr(15), {}, {}, {}});
    } else if (!line.empty() && line[0] != '#' && !curves.empty()) {
      std::istringstream row(line);
      std::string x, y, type;
      if (row >> x >> y >> type) {
        curves.back().x.push_back(std::strtod(x.c_str(), nullptr));
        curves.back().y.push_back(std::strtod(y.c_str(), nullptr));
        curves.back().type.push_back(type[0]);
      }
    }
  }
  return curves;
}

// Splits a CSV line at its commas.
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) out.push_back(field);
  return out;
}

TEST(SimulationPlot, TheCsvColumnsTheFigureReadsHoldTheirNamedValues) {
  planner::ScrewSimulationResult r;
  planner::ScrewSample s;
  s.time_s = 0.5;
  s.depth_m = 0.001;
  s.commanded_depth_m = 0.002;
  s.slip_deg = 3.0;
  s.grip_force_n = 40.0;
  s.pad_force_n = 55.0;
  s.finger_m = 0.0375;
  s.bolt_state = BoltState::kOffHelix;
  r.samples.push_back(s);
  const std::string csv = SimulationCsv(r);
  std::istringstream in(csv);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  const std::vector<std::string> names = Fields(header), values = Fields(row);
  ASSERT_EQ(names.size(), values.size());
  auto at = [&](const std::string& name) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return values[i];
    }
    return std::string("missing");
  };
  EXPECT_EQ(std::stod(at("time_s")), 0.5);
  EXPECT_EQ(std::stod(at("depth_m")), 0.001);
  EXPECT_EQ(std::stod(at("slip_deg")), 3.0);
  EXPECT_EQ(std::stod(at("grip_force_n")), 40.0);
  EXPECT_EQ(std::stod(at("pad_force_n")), 55.0);
  EXPECT_EQ(std::stod(at("finger_m")), 0.0375);
  EXPECT_EQ(at("bolt_state"), "off_helix");
  // The figure's column numbers (gnuplot counts from 1) name these columns.
  EXPECT_EQ(names[SimulationColumns::kTime - 1], "time_s");
  EXPECT_EQ(names[SimulationColumns::kDepth - 1], "depth_m");
  EXPECT_EQ(names[SimulationColumns::kCommandedDepth - 1], "commanded_depth_m");
  EXPECT_EQ(names[SimulationColumns::kSlip - 1], "slip_deg");
  EXPECT_EQ(names[SimulationColumns::kBoltState - 1], "bolt_state");
}

TEST(SimulationPlot, ImpossibleStatesAreMarkedOnTheDepthAxisAndNotDrawnAsDepth) {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not on PATH";
  ScopedTempDir tmp("simulation_plot");
  // Samples every 10 ms: the bolt threaded, then off its helix (a 12 mm "depth" that is no depth),
  // past the seat, then seated again. Solver b is the same, one sample longer (t_end is its last time).
  const std::vector<BoltState> states{BoltState::kThreaded, BoltState::kOffHelix, BoltState::kPastSeat,
                                      BoltState::kThreaded, BoltState::kSeated};
  const std::vector<double> depth_mm{1.0, 12.0, 9.0, 2.0, 3.0};
  for (const std::string label : {"a", "b"}) {
    planner::ScrewSimulationResult r;
    const std::size_t n = label == "a" ? 4 : 5;
    for (std::size_t i = 0; i < n; ++i) {
      planner::ScrewSample s;
      s.time_s = 0.01 * static_cast<double>(i + 1);
      s.phase = planner::ScrewPhase::kStroke;
      s.depth_m = 1e-3 * depth_mm[i];
      s.commanded_depth_m = 1e-3 * static_cast<double>(i);
      s.slip_deg = 0.1 * static_cast<double>(i + 1);
      s.bolt_state = states[i];
      r.samples.push_back(s);
    }
    WriteText(tmp.path() / ("simulation_" + label + ".csv"), SimulationCsv(r));
  }
  const std::string fig = SimulationFigure(PlotScript(SimulationSpec()));
  ASSERT_FALSE(fig.empty());
  WriteText(tmp.path() / "table.gp", "set table 'simulation.tab'\n" + fig + "unset table\n");
  const auto run = RunProgram(tmp.path(), "gnuplot", "-e \"cd '" + tmp.path().string() + "'\" table.gp");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<Curve> curves = ReadTable(ReadText(tmp.path() / "simulation.tab"));
  // Per solver: depth, commanded depth, the impossible-state marks; then the slip panel's two curves.
  ASSERT_EQ(curves.size(), 8u);
  for (std::size_t k = 0; k < 2; ++k) {
    const Curve& depth = curves[3 * k];
    const Curve& marks = curves[3 * k + 2];
    const Curve& slip = curves[6 + k];
    const std::size_t n = k == 0 ? 4 : 5;
    SCOPED_TRACE(depth.title);
    ASSERT_EQ(depth.x.size(), n);
    ASSERT_EQ(slip.x.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
      const bool possible = states[i] == BoltState::kThreaded || states[i] == BoltState::kSeated;
      const double t = 0.01 * static_cast<double>(i + 1);
      EXPECT_NEAR(depth.x[i], t, 1e-9);
      EXPECT_NEAR(slip.x[i], t, 1e-9);  // the same times on the slip panel, all within the shared range
      EXPECT_EQ(slip.type[i], 'i');
      if (possible) {
        EXPECT_EQ(depth.type[i], 'i') << "t " << t;
        EXPECT_NEAR(depth.y[i], depth_mm[i], 1e-9);
      } else {
        EXPECT_EQ(depth.type[i], 'u') << "t " << t << ": an impossible state drawn as depth";
      }
    }
    // The marks: exactly the impossible samples, on the axis (depth 0).
    std::vector<double> marked;
    for (std::size_t i = 0; i < marks.x.size(); ++i) {
      if (marks.type[i] == 'i') {
        marked.push_back(marks.x[i]);
        EXPECT_EQ(marks.y[i], 0.0);
      }
    }
    ASSERT_EQ(marked.size(), 2u);
    EXPECT_NEAR(marked[0], 0.02, 1e-9);
    EXPECT_NEAR(marked[1], 0.03, 1e-9);
  }
}

}  // namespace
}  // namespace srsplan::scenario
