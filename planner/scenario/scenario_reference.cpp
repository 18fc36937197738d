// `srsplan reference`: the Markdown tables of every scenario field, generated from the field table.
#include <sstream>

#include "planner/scenario/field_table_internal.h"
#include "planner/scenario/scenario_loader.h"

namespace srsplan::scenario {

namespace {

using namespace internal;

std::string Table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::ostringstream os;
  os << "|";
  for (const auto& h : header) os << " " << h << " |";
  os << "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) os << "---|";
  os << "\n";
  for (const auto& r : rows) {
    os << "|";
    for (const auto& cell : r) os << " " << cell << " |";
    os << "\n";
  }
  return os.str();
}

}  // namespace

std::string ScenarioReferenceMarkdown() {
  std::vector<Row> rows;
  for (const auto& f : TopSection().fields) {
    if (f.key == "robot") {
      AddRows(RobotSection(), "", "robot.", &rows);
    } else if (f.key == "tolerances") {
      AddRows(TolerancesSection(), "", "tolerances.", &rows);
    } else if (f.key == "scene") {
      rows.push_back({"`scene`", f.default_text, RangeText(f), f.meaning});
      for (const auto& g : SceneSection().fields) {
        if (g.key == "self_collision") {
          AddRows(SelfCollisionSection(), "", "scene.self_collision.", &rows);
        } else if (g.key == "obstacles") {
          rows.push_back({"`scene.obstacles`", g.default_text, RangeText(g), g.meaning});
          AddRows(ObstacleSection(), "obstacle: ", "", &rows);
        } else {
          rows.push_back({"`scene." + g.key + "`", g.default_text, RangeText(g), g.meaning});
        }
      }
    } else if (f.key == "outputs") {
      AddRows(OutputsSection(), "", "outputs.", &rows);
    } else if (f.key == "simulate") {
      AddRows(SimulateSection(), "", "simulate.", &rows);
    } else if (f.key == "solvers") {
      rows.push_back({"`solvers`", f.default_text, RangeText(f), f.meaning});
      rows.push_back({"`solvers.L.solver`", "L", "", "the registered solver: " + SolverNameList()});
      AddRows(KdlSection(), "kdl: ", "", &rows, true);
      AddRows(TracIkSection(), "tracik*: ", "", &rows, true);
      AddRows(SrsSection(), "srs*: ", "", &rows, true);
    } else if (f.key == "task") {
      rows.push_back({"`task.kind`", "required", "", Joined(AllTaskKindNames(), ", ")});
    } else {
      rows.push_back({"`" + f.key + "`", f.default_text, RangeText(f), f.meaning});
    }
  }
  std::vector<std::vector<std::string>> top;
  for (const auto& r : rows) top.push_back({r.field, r.default_text, r.range, r.meaning});

  std::vector<std::vector<std::string>> tasks;
  for (const auto& k : TaskKinds()) {
    bool first = true;
    for (std::size_t i = 1; i < k.section().fields.size(); ++i) {
      const auto& f = k.section().fields[i];
      tasks.push_back({first ? k.kind : "", "`" + f.key + "`", f.default_text, RangeText(f), f.meaning});
      first = false;
    }
  }
  {
    bool first = true;
    for (std::size_t i = 1; i < PlanSection().fields.size(); ++i) {
      const auto& f = PlanSection().fields[i];
      tasks.push_back({first ? "plan" : "", "`" + f.key + "`", f.default_text, RangeText(f), f.meaning});
      first = false;
      if (f.key == "constraint") {
        for (const auto& g : PlanConstraintSection().fields) {
          tasks.push_back({"", "`constraint." + g.key + "`", g.default_text, RangeText(g), g.meaning});
        }
      }
    }
  }
  std::vector<std::vector<std::string>> sweep;
  for (const auto& f : SweepTopSection().fields) {
    if (f.key == "sweep") {
      for (const auto& g : SweepSection().fields) {
        sweep.push_back({"`sweep." + g.key + "`", g.default_text, RangeText(g), g.meaning});
      }
    } else {
      sweep.push_back({"`" + f.key + "`", f.default_text, RangeText(f), f.meaning});
    }
  }
  return Table({"field", "default", "range", "meaning"}, top) + "\n" +
         Table({"kind", "field", "default", "range", "meaning"}, tasks) +
         "\nA sweep file runs other scenario files at several values instead (Table IV):\n\n" +
         Table({"field", "default", "range", "meaning"}, sweep);
}

}  // namespace srsplan::scenario
