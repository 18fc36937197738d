#include "planner/scenario/gnuplot_plots.h"

#include <cerrno>
#include <cstdlib>
#include <sstream>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "planner/scenario/results_writer.h"

namespace srsplan::scenario {

namespace fs = std::filesystem;

namespace {

std::string Quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Each figure is drawn twice, once per terminal, from the same commands.
void Figure(std::ostringstream& gp, const std::string& base, const std::string& body) {
  for (const char* format : {"png", "svg"}) {
    gp << "set terminal @" << format << "_terminal\n"
       << "set output " << Quoted(base + "." + format) << "\n"
       << body << "unset output\n";
  }
}

std::string Prelude() {
  return "reset\nset datafile separator ','\nset grid\nset key outside right top noenhanced\n";
}

}  // namespace

std::string PlotScript(const PlotSpec& spec) {
  const int n = spec.num_joints;
  std::ostringstream gp;
  gp << "# Figures of an `srsplan run`; redraw with `gnuplot plots.gp` in this folder.\n"
     << "png_terminal = (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) ? "
        "\"pngcairo size 1280,760 font 'sans,11'\" : \"png size 1280,760\"\n"
     << "svg_terminal = \"svg size 1280,760 dynamic font 'sans,11'\"\n";

  // A plan's trajectory: index, then q1..qn, then the tool point (x, y, z) and |F|.
  const int joint_column = spec.plan ? 2 : TrajectoryColumns::kFirstJoint;
  const int tool_x = 2 + n, violation = tool_x + 3;
  // Joint trajectories per solver (paper Figs. 2, 5 and 6).
  for (const auto& label : spec.labels) {
    const std::string csv = Quoted("trajectory_" + label + ".csv");
    std::ostringstream body;
    body << Prelude() << "set title " << Quoted(spec.title + ": joint trajectories, " + label) << " noenhanced\n"
         << "set xlabel '" << (spec.plan ? "interpolated state" : "path point") << "'\nset ylabel 'joint angle (rad)'\n";
    if (spec.tip_height) body << "set y2label 'tip height (m)'\nset y2tics\nset ytics nomirror\n";
    body << "plot ";
    for (int j = 0; j < n; ++j) {
      body << (j ? ", \\\n     " : "") << csv << " skip 1 using " << TrajectoryColumns::kIndex << ":"
           << joint_column + j << " with lines lw 1.5 title 'q" << j + 1 << "'";
    }
    if (spec.tip_height) {
      body << ", \\\n     " << csv << " skip 1 using " << TrajectoryColumns::kIndex << ":" << TrajectoryColumns::kTipZ
           << " axes x1y2 with lines dt 2 lw 1.5 lc rgb 'black' title 'tip z'";
    }
    body << "\n";
    Figure(gp, "joints_" + label, body.str());
  }

  // Drift per cycle, log scale; exact zeros are drawn at 1e-17.
  if (spec.closed) {
    std::ostringstream body;
    body << Prelude() << "set title " << Quoted(spec.title + ": joint drift at the start of each cycle") << " noenhanced\n"
         << "set xlabel 'cycle k'\nset ylabel '||q(k) - q(0)|| (rad), zeros drawn at 1e-17'\n"
         << "set logscale y\nset format y '%.0e'\nset yrange [1e-17:*]\n"
         << "plot ";
    for (std::size_t i = 0; i < spec.labels.size(); ++i) {
      const int col = static_cast<int>(i) + 2;
      body << (i ? ", \\\n     " : "") << "'drift.csv' skip 1 using 1:(column(" << col << ") > 1e-17 ? column(" << col
           << ") : 1e-17) with linespoints lw 1.5 pt 7 ps 0.6 title " << Quoted(spec.labels[i]);
    }
    body << "\n";
    Figure(gp, "drift", body.str());
  }

  if (spec.plan) {
    // The tool point from above and from the side, among the obstacles' outlines.
    const struct {
      const char* name;
      const char* view;
      const char* outline;
      int column;
      const char* ylabel;
    } views[] = {{"tool_top", "top", "scene_topview.csv", tool_x + 1, "y (m)"},
                 {"tool_side", "side", "scene_sideview.csv", tool_x + 2, "z (m)"}};
    for (const auto& v : views) {
      std::ostringstream body;
      body << Prelude() << "set title " << Quoted(spec.title + ": tool path, " + v.view + " view") << " noenhanced\n"
           << "set xlabel 'x (m)'\nset ylabel '" << v.ylabel << "'\nset size ratio -1\nplot ";
      const char* sep = "";
      if (spec.scene) {
        body << Quoted(v.outline) << " skip 1 using 1:2 with lines lw 1 lc rgb 'gray30' title 'obstacles'";
        sep = ", \\\n     ";
      }
      for (std::size_t i = 0; i < spec.labels.size(); ++i) {
        body << sep << Quoted("trajectory_" + spec.labels[i] + ".csv") << " skip 1 using " << tool_x << ":" << v.column
             << " with linespoints pt 7 ps 0.3 lw 1.5 lc " << i + 1 << " title " << Quoted(spec.labels[i]);
        sep = ", \\\n     ";
      }
      body << "\n";
      Figure(gp, v.name, body.str());
    }
    // |F| along the path, log scale; exact zeros drawn at 1e-17.
    std::ostringstream body;
    body << Prelude() << "set title " << Quoted(spec.title + ": constraint violation along the path") << " noenhanced\n"
         << "set xlabel 'interpolated state'\nset ylabel '|F|, zeros drawn at 1e-17'\nset logscale y\nset format y '%.0e'\n"
         << "plot ";
    for (std::size_t i = 0; i < spec.labels.size(); ++i) {
      body << (i ? ", \\\n     " : "") << Quoted("trajectory_" + spec.labels[i] + ".csv") << " skip 1 using 1:(column("
           << violation << ") > 1e-17 ? column(" << violation << ") : 1e-17) with lines lw 1.5 lc " << i + 1 << " title "
           << Quoted(spec.labels[i]);
    }
    body << "\n";
    Figure(gp, "violation", body.str());
  }

  // The elbow point: top view and distance from its start.
  if (!spec.plan) {
    std::ostringstream body;
    body << Prelude() << "set multiplot layout 1,2 title " << Quoted(spec.title + ": elbow point") << " noenhanced\n"
         << "set title 'top view (base frame), dot = start'\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n"
         << "set size ratio -1\nset format x '%.2f'\nset format y '%.2f'\nset xtics rotate by -45\n"
         << "set key below horizontal\nplot ";
    for (std::size_t i = 0; i < spec.labels.size(); ++i) {
      const std::string csv = Quoted("trajectory_" + spec.labels[i] + ".csv");
      const std::string xy = std::to_string(TrajectoryColumns::ElbowX(n)) + ":" + std::to_string(TrajectoryColumns::ElbowY(n));
      body << (i ? ", \\\n     " : "") << csv << " skip 1 using " << xy << " with lines lw 1.5 lc " << i + 1
           << " title " << Quoted(spec.labels[i]) << ", \\\n     " << csv << " skip 1 every ::0::0 using " << xy
           << " with points pt 7 ps 1.2 lc " << i + 1 << " notitle";
    }
    body << "\nset size noratio\nset format x '%g'\nset format y '%g'\nset xtics norotate\n"
         << "set title 'distance from its position at point 0'\n"
         << "set xlabel 'path point'\nset ylabel 'mm'\nplot ";
    for (std::size_t i = 0; i < spec.labels.size(); ++i) {
      body << (i ? ", \\\n     " : "") << Quoted("trajectory_" + spec.labels[i] + ".csv") << " skip 1 using "
           << TrajectoryColumns::kIndex << ":" << TrajectoryColumns::ElbowDisplacement(n)
           << " with lines lw 1.5 lc " << i + 1 << " title " << Quoted(spec.labels[i]);
    }
    body << "\nunset multiplot\n";
    Figure(gp, "elbow", body.str());
  }

  if (spec.simulation) {
    // The physics run on one time axis (the same range and margins in both panels): bolt depth (solid)
    // against the commanded depth (dashed), and slip per stroke. A sample whose bolt is in a state the
    // thread forbids (off its helix, past the seat) has no depth: it is marked on the axis, not drawn.
    std::ostringstream body;
    body << Prelude() << "t_end = 0\n";
    for (std::size_t i = 0; i < spec.labels.size(); ++i) {
      body << "stats " << Quoted("simulation_" + spec.labels[i] + ".csv")
           << " skip 1 using " << SimulationColumns::kTime << " nooutput\nt_end = (STATS_max > t_end) ? STATS_max : t_end\n";
    }
    body << "set xrange [0:t_end]\nset lmargin at screen 0.08\nset rmargin at screen 0.78\n"
         << "possible(s) = (s eq 'threaded' || s eq 'seated')\n"
         << "set multiplot layout 2,1 title " << Quoted(spec.title + ": bolt depth and slip (Bullet)")
         << " noenhanced\nset xlabel 'time (s)'\nset ylabel 'depth (mm)'\nplot ";
    for (std::size_t i = 0; i < spec.labels.size(); ++i) {
      const std::string csv = Quoted("simulation_" + spec.labels[i] + ".csv");
      const std::string t = std::to_string(SimulationColumns::kTime) + ":";
      const std::string state = "possible(strcol(" + std::to_string(SimulationColumns::kBoltState) + "))";
      body << (i ? ", \\\n     " : "") << csv << " skip 1 using " << t << "(" << state << " ? $"
           << SimulationColumns::kDepth << "*1e3 : NaN) with lines lw 1.5 lc " << i + 1 << " title " << Quoted(spec.labels[i])
           << ", \\\n     " << csv << " skip 1 using " << t << "($" << SimulationColumns::kCommandedDepth
           << "*1e3) with lines dt 2 lc " << i + 1 << " title " << Quoted(spec.labels[i] + " commanded") << ", \\\n     "
           << csv << " skip 1 using " << t << "(" << state << " ? NaN : 0) with points pt 2 ps 1.2 lc " << i + 1
           << " title " << Quoted(spec.labels[i] + ": impossible state (off helix or past seat)");
    }
    body << "\nset ylabel 'slip in the stroke (deg)'\nplot ";
    for (std::size_t i = 0; i < spec.labels.size(); ++i) {
      body << (i ? ", \\\n     " : "") << Quoted("simulation_" + spec.labels[i] + ".csv")
           << " skip 1 using " << SimulationColumns::kTime << ":" << SimulationColumns::kSlip << " with lines lw 1.5 lc "
           << i + 1 << " title " << Quoted(spec.labels[i]);
    }
    body << "\nunset multiplot\n";
    Figure(gp, "simulation", body.str());
  }

  if (spec.scene) {
    // Clearance along the path: the robot's minimum (solid) and the elbow's (dashed), in mm.
    std::ostringstream body;
    body << Prelude() << "set title " << Quoted(spec.title + ": clearance to the obstacles along the path") << " noenhanced\n"
         << "set xlabel '" << (spec.plan ? "interpolated state" : "path point") << "'\nset ylabel 'clearance (mm); <= 0 is a collision'\n"
         << "set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lw 2 lc rgb 'black'\n";
    if (spec.clearance_margin_m > 0) {
      body << "set arrow 2 from graph 0, first " << 1e3 * spec.clearance_margin_m << " to graph 1, first "
           << 1e3 * spec.clearance_margin_m << " nohead dt 2 lc rgb 'red'\n";
    }
    body << "plot ";
    for (std::size_t i = 0; i < spec.labels.size(); ++i) {
      const std::string csv = Quoted("clearance_" + spec.labels[i] + ".csv");
      body << (i ? ", \\\n     " : "") << csv << " skip 1 using 1:($2*1e3) with lines lw 1.5 lc " << i + 1
           << " title " << Quoted(spec.labels[i] + " (robot)") << ", \\\n     " << csv
           << " skip 1 using 1:($3*1e3) with lines dt 2 lw 1.5 lc " << i + 1 << " title "
           << Quoted(spec.labels[i] + " (elbow)");
    }
    body << "\n";
    Figure(gp, "clearance", body.str());

  }
  if (spec.scene && !spec.plan) {
    // Top view: the obstacles' outlines and each solver's elbow trail.
    std::ostringstream top;
    top << Prelude() << "set title " << Quoted(spec.title + ": top view, obstacles and elbow trails") << " noenhanced\n"
        << "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset size ratio -1\n"
        << "plot 'scene_topview.csv' skip 1 using 1:2 with lines lw 1 lc rgb 'gray30' title 'obstacles'";
    for (std::size_t i = 0; i < spec.labels.size(); ++i) {
      const std::string csv = Quoted("trajectory_" + spec.labels[i] + ".csv");
      const std::string xy = std::to_string(TrajectoryColumns::ElbowX(n)) + ":" + std::to_string(TrajectoryColumns::ElbowY(n));
      // Lines with a mark every 25 points: an elbow that stays still is a visible dot, not nothing.
      top << ", \\\n     " << csv << " skip 1 using " << xy << " with linespoints pt 7 ps 0.6 pi 25 lw 1.5 lc " << i + 1
          << " title " << Quoted(spec.labels[i] + " elbow");
    }
    top << "\n";
    Figure(gp, "topview", top.str());
  }
  return gp.str();
}

PlotRun RunGnuplot(const fs::path& dir) {
  PlotRun run;
  std::string gnuplot;
  if (const char* path = std::getenv("PATH")) {
    std::stringstream ss(path);
    for (std::string d; std::getline(ss, d, ':');) {
      if (d.empty()) continue;
      const fs::path candidate = fs::path(d) / "gnuplot";
      if (::access(candidate.c_str(), X_OK) == 0) {
        gnuplot = candidate.string();
        break;
      }
    }
  }
  if (gnuplot.empty()) {
    run.message = "gnuplot not found on PATH: no plots (install the Debian package gnuplot-nox)";
    return run;
  }
  run.ran = true;
  const fs::path log = dir / "plots.log";
  const pid_t pid = ::fork();
  if (pid < 0) {
    run.message = "cannot start gnuplot: no plots";
    return run;
  }
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    const int fd = ::open("plots.log", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::close(fd);
    }
    const int null_in = ::open("/dev/null", O_RDONLY);
    if (null_in >= 0) ::dup2(null_in, STDIN_FILENO);
    ::execl(gnuplot.c_str(), "gnuplot", "plots.gp", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  run.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!run.ok) {
    run.message = "gnuplot failed (" +
                  (WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status)) : std::string("killed")) +
                  "), see " + log.filename().string() + " in the results: plots may be missing";
  }
  std::error_code ec;
  if (fs::exists(log, ec) && fs::file_size(log, ec) == 0) fs::remove(log, ec);
  return run;
}

}  // namespace srsplan::scenario
