#include "bench/plan_benchmark_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "ik/statistics.h"

namespace srsplan::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Quantile(std::vector<double> v, double p) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  return Percentile(v, p);
}

double Mean(const std::vector<double>& v) {
  if (v.empty()) return kNaN;
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

std::string Num(double v, const char* format = "%.6g") {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// The spaces OMPL provides (and Newton), against which srs_chart is measured.
bool IsOmplSpace(planner::Projection p) {
  return p == planner::Projection::kNewton || p == planner::Projection::kNewtonTight ||
         p == planner::Projection::kAtlas || p == planner::Projection::kTangentBundle;
}

std::string CellName(const PlanCell& c) { return CellPlannerLabel(c) + "/" + planner::to_string(c.projection); }

}  // namespace

PlanCellSummary Summarize(const PlanCell& cell) {
  PlanCellSummary s;
  std::vector<double> plan, simplify, total, lengths, checked, queries;
  for (const PlanRun& r : cell.run_records) {
    ++s.runs;
    plan.push_back(r.planning_s);
    total.push_back(r.total_s);
    checked.push_back(static_cast<double>(r.checked_states));
    queries.push_back(static_cast<double>(r.collision_queries));
    if (r.solved()) {
      ++s.solved;
      simplify.push_back(r.simplify_s);
      lengths.push_back(r.joint_length_rad);
      s.max_violation = std::max(s.max_violation, r.max_violation);
      s.max_segment_violation = std::max(s.max_segment_violation, r.max_segment_violation);
    } else if (r.status == planner::PlanStatus::kInvalidPath) {
      ++s.invalid_paths;
    }
  }
  s.median_s = Quantile(plan, 0.5);
  s.p90_s = Quantile(plan, 0.9);
  s.mean_s = Mean(plan);
  s.simplify_median_s = Quantile(simplify, 0.5);
  s.total_median_s = Quantile(total, 0.5);
  s.length_median_rad = Quantile(lengths, 0.5);
  s.checked_median = Quantile(checked, 0.5);
  s.queries_median = Quantile(queries, 0.5);
  s.ik_median_us = Quantile(cell.call_us, 0.5);
  s.ik_p99_us = Quantile(cell.call_us, 0.99);
  s.ik_max_us = cell.call_us.empty() ? kNaN : *std::max_element(cell.call_us.begin(), cell.call_us.end());
  return s;
}

std::vector<std::string> CompareChart(const std::vector<PlanCell>& cells) {
  std::vector<std::string> lines;
  std::vector<std::string> labels;
  for (const PlanCell& c : cells) {
    if (std::find(labels.begin(), labels.end(), CellPlannerLabel(c)) == labels.end()) labels.push_back(CellPlannerLabel(c));
  }
  char line[512];
  for (const std::string& label : labels) {
    const PlanCell* chart = nullptr;
    for (const PlanCell& c : cells) {
      if (CellPlannerLabel(c) == label && c.projection == planner::Projection::kSrsChart) chart = &c;
    }
    if (!chart) continue;
    const PlanCellSummary cs = Summarize(*chart);
    const PlanCell* best_solved = nullptr;
    const PlanCell* fastest = nullptr;
    const PlanCell* shortest = nullptr;
    PlanCellSummary bs, fs, ss;
    for (const PlanCell& c : cells) {
      if (CellPlannerLabel(c) != label || c.projection == planner::Projection::kSrsChart) continue;
      const PlanCellSummary s = Summarize(c);
      if (!best_solved || s.solved > bs.solved) {
        best_solved = &c;
        bs = s;
      }
      if (!IsOmplSpace(c.projection) || s.solved == 0) continue;
      if (!fastest || s.median_s < fs.median_s) {
        fastest = &c;
        fs = s;
      }
      if (!shortest || s.length_median_rad < ss.length_median_rad) {
        shortest = &c;
        ss = s;
      }
    }
    std::string text = "srs_chart " + label + ": solved " + std::to_string(cs.solved) + "/" + std::to_string(cs.runs);
    if (best_solved) {
      text += " (best other " + std::string(planner::to_string(best_solved->projection)) + " " +
              std::to_string(bs.solved) + "/" + std::to_string(bs.runs) + ")";
    }
    if (fastest) {
      std::snprintf(line, sizeof line, "; median %.4f s vs %.4f s (%s): %.1fx", cs.median_s, fs.median_s,
                    planner::to_string(fastest->projection), fs.median_s / cs.median_s);
      text += line;
    }
    if (shortest && cs.solved > 0) {
      std::snprintf(line, sizeof line, "; length %.3f vs %.3f rad (%s): %.2fx", cs.length_median_rad,
                    ss.length_median_rad, planner::to_string(shortest->projection),
                    cs.length_median_rad / ss.length_median_rad);
      text += line;
    }
    lines.push_back(text);
  }
  return lines;
}

void PrintPlanTable(const std::vector<PlanCell>& cells, std::ostream& out) {
  char line[512];
  std::snprintf(line, sizeof line, "%-16s %-15s %7s %10s %10s %10s %10s %9s %10s %10s %9s %9s %9s %9s\n", "planner",
                "space", "solved", "median_s", "p90_s", "mean_s", "simplify_s", "length", "max_|F|", "max_|F|seg",
                "checked", "queries", "ik_med_us", "ik_p99_us");
  out << line;
  for (const PlanCell& c : cells) {
    const PlanCellSummary s = Summarize(c);
    std::snprintf(line, sizeof line,
                  "%-16s %-15s %3d/%-3d %10.4f %10.4f %10.4f %10.4f %9.3f %10.2e %10.2e %9.0f %9.0f %9.2f %9.2f\n",
                  CellPlannerLabel(c).c_str(), planner::to_string(c.projection), s.solved, s.runs, s.median_s, s.p90_s,
                  s.mean_s, std::isfinite(s.simplify_median_s) ? s.simplify_median_s : 0.0,
                  std::isfinite(s.length_median_rad) ? s.length_median_rad : 0.0, s.max_violation, s.max_segment_violation,
                  s.checked_median, s.queries_median, std::isfinite(s.ik_median_us) ? s.ik_median_us : 0.0,
                  std::isfinite(s.ik_p99_us) ? s.ik_p99_us : 0.0);
    out << line;
  }
  for (const std::string& l : CompareChart(cells)) out << l << "\n";
}

std::string PlanTableCsv(const std::vector<PlanCell>& cells) {
  std::ostringstream out;
  out << "planner,space,time_limit_s,runs,solved,invalid_paths,median_s,p90_s,mean_s,simplify_median_s,total_median_s,"
         "length_median_rad,max_violation,max_segment_violation,checked_median,queries_median,ik_median_us,ik_p99_us,"
         "ik_max_us\n";
  for (const PlanCell& c : cells) {
    const PlanCellSummary s = Summarize(c);
    out << c.planner << "," << planner::to_string(c.projection) << "," << Num(c.time_limit_s) << "," << s.runs << ","
        << s.solved << "," << s.invalid_paths << "," << Num(s.median_s) << "," << Num(s.p90_s) << "," << Num(s.mean_s)
        << "," << Num(s.simplify_median_s) << "," << Num(s.total_median_s) << "," << Num(s.length_median_rad) << ","
        << Num(s.max_violation, "%.3e") << "," << Num(s.max_segment_violation, "%.3e") << "," << Num(s.checked_median)
        << "," << Num(s.queries_median) << "," << Num(s.ik_median_us) << "," << Num(s.ik_p99_us) << ","
        << Num(s.ik_max_us) << "\n";
  }
  return out.str();
}

std::string PlanRunsCsv(const std::vector<PlanCell>& cells) {
  std::ostringstream out;
  out << "cell,planner,space,seed,status,solved,planning_s,simplify_s,total_s,joint_length_rad,max_violation,"
         "checked_states,collision_queries,ik_calls\n";
  for (const PlanCell& c : cells) {
    for (const PlanRun& r : c.run_records) {
      out << CellName(c) << "," << CellPlannerLabel(c) << "," << planner::to_string(c.projection) << "," << r.seed << ","
          << planner::to_string(r.status) << "," << (r.solved() ? 1 : 0) << "," << Num(r.planning_s) << ","
          << Num(r.simplify_s) << "," << Num(r.total_s) << "," << (r.solved() ? Num(r.joint_length_rad) : "") << ","
          << (r.solved() ? Num(r.max_violation, "%.3e") : "") << "," << r.checked_states << "," << r.collision_queries
          << "," << r.projection_calls << "\n";
    }
  }
  return out.str();
}

std::string PlanBenchmarkJson(const std::vector<PlanCell>& cells, const PlanBenchmarkInfo& info) {
  nlohmann::json j;
  j["scenario"] = info.experiment;
  j["host"] = info.host;
  j["machine"] = info.cpu;
  j["date"] = info.date;
  j["first_seed"] = info.first_seed;
  j["time_limit_s"] = info.time_limit_s;
  j["runs"] = info.runs;
  j["total_s"] = info.total_s;
  j["setup"] = info.setup;
  j["ompl_version"] = info.ompl_version;
  nlohmann::json arr = nlohmann::json::array();
  for (const PlanCell& c : cells) {
    const PlanCellSummary s = Summarize(c);
    nlohmann::json runs = nlohmann::json::array();
    for (const PlanRun& r : c.run_records) {
      runs.push_back({{"seed", r.seed},
                      {"status", planner::to_string(r.status)},
                      {"planning_s", r.planning_s},
                      {"simplify_s", r.simplify_s},
                      {"total_s", r.total_s},
                      {"joint_length_rad", r.solved() ? nlohmann::json(r.joint_length_rad) : nlohmann::json(nullptr)},
                      {"max_violation", r.solved() ? nlohmann::json(r.max_violation) : nlohmann::json(nullptr)},
                      {"raw_states", r.raw_states},
                      {"simplified_states", r.simplified_states},
                      {"path_states", r.path_states},
                      {"checked_states", r.checked_states},
                      {"collision_queries", r.collision_queries},
                      {"ik_calls", r.projection_calls}});
    }
    arr.push_back({{"planner", c.planner},
                   {"label", CellPlannerLabel(c)},
                   {"projection", planner::to_string(c.projection)},
                   {"time_limit_s", c.time_limit_s},
                   {"runs", s.runs},
                   {"solved", s.solved},
                   {"success_rate", s.runs ? static_cast<double>(s.solved) / s.runs : 0.0},
                   {"invalid_paths", s.invalid_paths},
                   {"median_time_s", Finite(s.median_s)},
                   {"p90_time_s", Finite(s.p90_s)},
                   {"mean_time_s", Finite(s.mean_s)},
                   {"median_simplify_s", Finite(s.simplify_median_s)},
                   {"median_total_s", Finite(s.total_median_s)},
                   {"median_path_length_rad", Finite(s.length_median_rad)},
                   {"max_violation", s.max_violation},
                   {"max_segment_violation", s.max_segment_violation},
                   {"median_checked_states", Finite(s.checked_median)},
                   {"median_collision_queries", Finite(s.queries_median)},
                   {"ik_call_us", {{"median", Finite(s.ik_median_us)}, {"p99", Finite(s.ik_p99_us)}, {"max", Finite(s.ik_max_us)}}},
                   {"run_records", runs}});
  }
  j["cells"] = arr;
  j["comparison"] = CompareChart(cells);
  return j.dump(2) + "\n";
}

std::string OmplBenchmarkLog(const std::vector<PlanCell>& cells, const PlanBenchmarkInfo& info) {
  std::ostringstream out;
  out.precision(10);
  out << "OMPL version " << info.ompl_version << "\n";
  out << "Experiment " << (info.experiment.empty() ? "NO_NAME" : info.experiment) << "\n";
  out << "0 experiment properties\n";
  out << "Running on " << (info.host.empty() ? "UNKNOWN" : info.host) << "\n";
  out << "Starting at " << info.date << "\n";
  out << "<<<|\n" << info.setup << "\n|>>>\n";
  out << "<<<|\n" << info.cpu << "\n|>>>\n";
  out << info.first_seed << " is the random seed\n";
  out << info.time_limit_s << " seconds per run\n";
  out << "4096 MB per run\n";
  out << info.runs << " runs per planner\n";
  out << info.total_s << " seconds spent to collect the data\n";
  out << "1 enum type\n";
  out << "status";
  for (const std::string& name : planner::OmplPlannerStatusNames()) out << "|" << name;
  out << "\n";
  out << cells.size() << " planners\n";
  // Property names and types, in the sorted order OMPL writes them.
  const std::vector<std::string> properties = {
      "checked states INTEGER",       "collision queries INTEGER", "correct solution BOOLEAN",
      "max violation REAL",           "seed INTEGER",              "simplification time REAL",
      "simplified solution length REAL", "simplified solution segments INTEGER", "solution segments INTEGER",
      "solved BOOLEAN",               "status ENUM",               "time REAL",
      "total time REAL"};
  for (const PlanCell& c : cells) {
    std::string label = CellPlannerLabel(c);
    std::replace(label.begin(), label.end(), '@', '_');
    out << "geometric_" << label << "_" << planner::to_string(c.projection) << "\n";
    out << "2 common properties\n";
    out << "space = " << planner::to_string(c.projection) << "\n";
    out << "time limit REAL = " << c.time_limit_s << "\n";
    out << properties.size() << " properties for each run\n";
    for (const std::string& p : properties) out << p << "\n";
    out << c.run_records.size() << " runs\n";
    for (const PlanRun& r : c.run_records) {
      const bool found = r.raw_states > 0;  // the planner returned a path (checked or not)
      out << r.checked_states << "; " << r.collision_queries << "; " << (r.solved() ? 1 : 0) << "; "
          << (r.solved() ? Num(r.max_violation, "%.6e") : "") << "; " << r.seed << "; "
          << (found ? Num(r.simplify_s) : "") << "; " << (r.solved() ? Num(r.joint_length_rad) : "") << "; "
          << (found ? std::to_string(std::max(0, r.simplified_states - 1)) : "") << "; "
          << (found ? std::to_string(std::max(0, r.raw_states - 1)) : "") << "; " << (r.solved() ? 1 : 0) << "; "
          << r.ompl_status << "; " << Num(r.planning_s) << "; " << Num(r.total_s) << "; \n";
    }
    out << ".\n";
  }
  return out.str();
}

std::string PlanBoxPlotScript(const std::string& title, const std::vector<PlanCell>& cells) {
  std::ostringstream gp;
  gp << "# srsplan bench plan: box plots of every cell (run `gnuplot plots.gp` in this folder).\n"
     << "set datafile separator ','\n"
     << "set style data boxplot\n"
     << "set style boxplot outliers pointtype 7\n"
     << "set style fill solid 0.3 border -1\n"
     << "set boxwidth 0.5\n"
     << "set pointsize 0.4\n"
     << "set xtics rotate by -40 left noenhanced\n"
     << "set key off\n"
     << "set grid ytics\n"
     << "set bmargin 10\n"
     // One box per cell at x = 1, 2, ...: gnuplot cannot find the range of a factor column itself.
     << "set xrange [0.5:" << cells.size() << ".5]\n";
  const struct {
    const char* name;
    const char* ylabel;
    const char* column;
    bool log;
  } plots[] = {{"plan_times", "planning time (s), every run", "($7 > 0 ? $7 : 1/0)", true},
               {"path_lengths", "joint-space path length (rad), solved runs", "($6 == 1 ? $10 : 1/0)", false}};
  for (const auto& p : plots) {
    for (bool svg : {false, true}) {
      gp << (svg ? "set terminal svg size 1100,650 noenhanced\n" : "set terminal pngcairo size 1100,650 noenhanced\n")
         << "set output '" << p.name << (svg ? ".svg" : ".png") << "'\n"
         << "set title '" << title << ": " << p.ylabel << "'\n"
         << "set ylabel '" << p.ylabel << "'\n"
         << (p.log ? "set logscale y\n" : "unset logscale y\n")
         << "plot 'plan_runs.csv' skip 1 using (1):" << p.column << ":(0.5):1\n";
    }
  }
  return gp.str();
}

}  // namespace srsplan::bench
