// The report writer's C++ side: base64 against RFC 4648's vectors and hand-encoded floats, the page's
// data block decoded back to the numbers of the results files (read here with our own parser), the
// meshes against their OBJ files, scene files optional, and every error path naming its file.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/base64.h"
#include "app/report.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;
using srsplan::app::Base64Decode;
using srsplan::app::Base64Encode;
using srsplan::app::Float32Base64;
using srsplan::app::ReportError;
using srsplan::app::WriteReport;
using srsplan::testing::ReadText;
using srsplan::testing::RunSrsplan;
using srsplan::testing::ScopedTempDir;
using srsplan::testing::WriteText;

std::string Encode(const std::string& s) { return Base64Encode(s.data(), s.size()); }
std::string Decode(const std::string& s) {
  const auto bytes = Base64Decode(s);
  return std::string(bytes.begin(), bytes.end());
}

// RFC 4648, section 10.
TEST(Base64, Rfc4648TestVectors) {
  const std::vector<std::pair<std::string, std::string>> vectors = {
      {"", ""},         {"f", "Zg=="},        {"fo", "Zm8="},       {"foo", "Zm9v"},
      {"foob", "Zm9vYg=="}, {"fooba", "Zm9vYmE="}, {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, coded] : vectors) {
    EXPECT_EQ(Encode(plain), coded) << plain;
    EXPECT_EQ(Decode(coded), plain) << coded;
  }
}

TEST(Base64, RoundTripOfEveryByteValue) {
  std::string all;
  for (int i = 0; i < 256; ++i) all += static_cast<char>(i);
  for (std::size_t len = 0; len <= all.size(); len += 37) EXPECT_EQ(Decode(Encode(all.substr(0, len))), all.substr(0, len));
  EXPECT_EQ(Decode(Encode(all)), all);
}

TEST(Base64, RejectsBadText) {
  EXPECT_THROW(Base64Decode("Zm9"), std::invalid_argument);
  EXPECT_THROW(Base64Decode("Zm9v!A=="), std::invalid_argument);
}

// IEEE 754 single: 1.0f = 0x3F800000, -2.0f = 0xC0000000, little-endian bytes 00 00 80 3F, 00 00 00 C0,
// base64 by hand.
TEST(Base64, Float32LittleEndianByHand) {
  EXPECT_EQ(Float32Base64({1.0}), "AACAPw==");
  EXPECT_EQ(Float32Base64({-2.0}), "AAAAwA==");
  EXPECT_EQ(Float32Base64({1.0, -2.0}), "AACAPwAAAMA=");
}

std::vector<float> DecodeFloats(const std::string& b64) {
  const auto bytes = Base64Decode(b64);
  EXPECT_EQ(bytes.size() % 4, 0u);
  std::vector<float> out(bytes.size() / 4);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::uint32_t u = std::uint32_t{bytes[4 * i]} | std::uint32_t{bytes[4 * i + 1]} << 8 |
                            std::uint32_t{bytes[4 * i + 2]} << 16 | std::uint32_t{bytes[4 * i + 3]} << 24;
    std::memcpy(&out[i], &u, 4);
  }
  return out;
}

std::vector<std::uint32_t> DecodeU32(const std::string& b64) {
  const auto bytes = Base64Decode(b64);
  std::vector<std::uint32_t> out(bytes.size() / 4);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = std::uint32_t{bytes[4 * i]} | std::uint32_t{bytes[4 * i + 1]} << 8 |
             std::uint32_t{bytes[4 * i + 2]} << 16 | std::uint32_t{bytes[4 * i + 3]} << 24;
  }
  return out;
}

// The JSON of <script type="application/json" id="srsplan-data">, with the \/ escapes JSON allows.
nlohmann::json DataBlock(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"srsplan-data\">";
  const auto begin = html.find(open);
  EXPECT_NE(begin, std::string::npos);
  const auto end = html.find("</script>", begin);
  return nlohmann::json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

/** A CSV read here: header and numeric columns by name. */
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<double> Column(const std::string& name) const {
    const auto c = static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
    EXPECT_LT(c, header.size()) << name;
    std::vector<double> out;
    for (const auto& r : rows) out.push_back(std::stod(r.at(c)));
    return out;
  }
};

Table ReadTable(const fs::path& file) {
  Table t;
  std::stringstream ss(ReadText(file));
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream ls(l);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    return cells;
  };
  std::getline(ss, line);
  t.header = split(line);
  while (std::getline(ss, line)) {
    if (!line.empty()) t.rows.push_back(split(line));
  }
  return t;
}

// One small run shared by the tests below: 1 cycle of 20 points of the paper's circle, srs and kdl.
class ReportOfRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScopedTempDir("report");
    const auto r = RunSrsplan(dir_->path(), "run '" SRSPLAN_SOURCE_DIR "/scenarios/circle.yaml' --out '" +
                                                (dir_->path() / "run").string() +
                                                "' --solvers srs,kdl --set task.cycles=1 --set task.points_per_cycle=20"
                                                " --set outputs.plots=false");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path Run() { return dir_->path() / "run"; }
  static fs::path Copy(const std::string& name) {
    const fs::path to = dir_->path() / name;
    fs::remove_all(to);
    fs::copy(Run(), to);
    fs::remove(to / "report.html");
    return to;
  }
  static ScopedTempDir* dir_;
};
ScopedTempDir* ReportOfRun::dir_ = nullptr;

TEST_F(ReportOfRun, RunWritesTheReport) { EXPECT_TRUE(fs::exists(Run() / "report.html")); }

TEST_F(ReportOfRun, DataBlockDecodesToTheNumbersOfTheResultsFiles) {
  const fs::path dir = Copy("data");
  const auto summary = WriteReport(dir);
  const nlohmann::json data = DataBlock(ReadText(dir / "report.html"));
  EXPECT_EQ(data.at("format").get<int>(), 1);
  EXPECT_EQ(data.at("frames").get<int>(), 21);  // 20 points + the closing point
  EXPECT_EQ(summary.frames, 21);
  ASSERT_EQ(data.at("solvers").size(), 2u);
  for (const auto& s : data.at("solvers")) {
    const std::string label = s.at("label").get<std::string>();
    SCOPED_TRACE(label);
    const Table t = ReadTable(dir / ("trajectory_" + label + ".csv"));
    ASSERT_EQ(t.rows.size(), 21u);
    const std::vector<float> q = DecodeFloats(s.at("q_f32").get<std::string>());
    ASSERT_EQ(q.size(), 21u * 7u);
    for (int j = 0; j < 7; ++j) {
      const std::vector<double> col = t.Column("q" + std::to_string(j + 1));
      for (std::size_t i = 0; i < col.size(); ++i) EXPECT_EQ(q[i * 7 + j], static_cast<float>(col[i])) << i << " " << j;
    }
    const std::vector<float> elbow = DecodeFloats(s.at("elbow_f32").get<std::string>());
    const std::vector<double> ex = t.Column("elbow_x_m"), ez = t.Column("elbow_z_m");
    ASSERT_EQ(elbow.size(), 21u * 3u);
    for (std::size_t i = 0; i < ex.size(); ++i) {
      EXPECT_EQ(elbow[3 * i], static_cast<float>(ex[i]));
      EXPECT_EQ(elbow[3 * i + 2], static_cast<float>(ez[i]));
    }
    EXPECT_FALSE(s.contains("link_clearance_f32")) << "no clearance files without a scene";
  }
  const Table t = ReadTable(dir / "trajectory_srs.csv");
  const std::vector<float> tool = DecodeFloats(data.at("tool_path_f32").get<std::string>());
  const std::vector<double> ty = t.Column("y_m");
  for (std::size_t i = 0; i < ty.size(); ++i) EXPECT_EQ(tool[3 * i + 1], static_cast<float>(ty[i]));
  EXPECT_TRUE(data.at("scene").is_null());
  EXPECT_EQ(summary.obstacles, 0);
}

// The iiwa URDF, read here: 7 joints with z offsets and no rotations (meshes/iiwa14/urdf/iiwa14.urdf),
// 9 visuals, each an OBJ whose 'f' lines are triangles.
TEST_F(ReportOfRun, RobotBlockMatchesTheUrdfAndItsMeshFiles) {
  const fs::path dir = Copy("robot");
  const auto summary = WriteReport(dir);
  const nlohmann::json robot = DataBlock(ReadText(dir / "report.html")).at("robot");
  const double z[] = {0.1575, 0.2025, 0.2045, 0.2155, 0.1845, 0.2155, 0.081};
  ASSERT_EQ(robot.at("chain").size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) {
    const auto& p = robot["chain"][i]["X_PJ"];
    EXPECT_NEAR(p[0].get<double>(), 0.0, 1e-12);
    EXPECT_NEAR(p[2].get<double>(), z[i], 1e-12);
    EXPECT_NEAR(p[6].get<double>(), 1.0, 1e-12);  // qw: no rotation
  }
  const std::string urdf = ReadText(SRSPLAN_SOURCE_DIR "/meshes/iiwa14/urdf/iiwa14.urdf");
  std::size_t visuals = 0;
  for (auto pos = urdf.find("<visual>"); pos != std::string::npos; pos = urdf.find("<visual>", pos + 1)) ++visuals;
  EXPECT_EQ(robot.at("visuals").size(), visuals);
  EXPECT_EQ(summary.link_visuals, static_cast<int>(visuals));
  EXPECT_EQ(summary.robot_meshes, 2 * static_cast<int>(visuals));
  for (const auto& m : robot.at("meshes")) {
    const std::string file = m.at("file").get<std::string>();
    SCOPED_TRACE(file);
    std::stringstream obj(ReadText(fs::path(SRSPLAN_SOURCE_DIR "/meshes/iiwa14/meshes/visual") / file));
    std::size_t faces = 0;
    for (std::string line; std::getline(obj, line);) faces += line.rfind("f ", 0) == 0;
    EXPECT_EQ(m.at("triangles").get<std::size_t>(), faces);
    const auto positions = DecodeFloats(m.at("positions_f32").get<std::string>());
    const auto indices = DecodeU32(m.at("indices_u32").get<std::string>());
    EXPECT_EQ(positions.size(), 3 * m.at("vertices").get<std::size_t>());
    EXPECT_EQ(indices.size(), 3 * faces);
    EXPECT_LT(*std::max_element(indices.begin(), indices.end()), m.at("vertices").get<std::uint32_t>());
  }
}

// A scene section and clearance files (written here in the lead's results format) reach the page.
TEST_F(ReportOfRun, SceneAndClearanceFilesAreUsedWhenPresent) {
  const fs::path dir = Copy("scene");
  nlohmann::json m = nlohmann::json::parse(ReadText(dir / "metrics.json"));
  m["scene"] = {{"clearance_margin_m", 0.02},
                {"obstacles",
                 {{{"name", "wall"}, {"shape", "box"}, {"position_m", {-0.2, 0.07, 0.8}},
                   {"quaternion_wxyz", {1, 0, 0, 0}}, {"size_m", {1.0, 0.02, 0.7}}},
                  {{"name", "post"}, {"shape", "cylinder"}, {"position_m", {0.4, 0, 0.3}},
                   {"quaternion_wxyz", {1, 0, 0, 0}}, {"radius_m", 0.05}, {"length_m", 0.6}}}}};
  WriteText(dir / "metrics.json", m.dump(1));
  for (const char* label : {"srs", "kdl"}) {
    std::string csv = "index,min_clearance_m,elbow_clearance_m,closest_link,closest_obstacle,collision,d_a,d_b\n";
    for (int i = 0; i < 21; ++i) {
      csv += std::to_string(i) + "," + std::to_string(0.001 * i) + ",0.5,a,wall,0," + std::to_string(0.001 * i) + ",0.25\n";
    }
    WriteText(dir / (std::string("clearance_") + label + ".csv"), csv);
  }
  const auto summary = WriteReport(dir);
  EXPECT_EQ(summary.obstacles, 2);
  EXPECT_TRUE(summary.clearance);
  const nlohmann::json data = DataBlock(ReadText(dir / "report.html"));
  EXPECT_EQ(data.at("scene").at("obstacles").size(), 2u);
  EXPECT_DOUBLE_EQ(data.at("colour_margin_m").get<double>(), 0.02);
  const auto& s = data.at("solvers")[0];
  EXPECT_EQ(s.at("clearance_links"), nlohmann::json({"a", "b"}));
  const auto d = DecodeFloats(s.at("link_clearance_f32").get<std::string>());
  ASSERT_EQ(d.size(), 42u);
  EXPECT_EQ(d[2 * 7], 0.007f);
  EXPECT_EQ(d[2 * 7 + 1], 0.25f);
}

TEST_F(ReportOfRun, PlotsAreInlinedAsSvg) {
  const fs::path dir = Copy("plots");
  const std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" height=\"10\"></svg>\n";
  WriteText(dir / "elbow.svg", svg);
  const auto summary = WriteReport(dir);
  EXPECT_EQ(summary.plots, 1);
  const std::string html = ReadText(dir / "report.html");
  EXPECT_NE(html.find("data:image/svg+xml;base64," + Base64Encode(svg.data(), svg.size())), std::string::npos);
}

std::string ReportErrorOf(const fs::path& dir) {
  try {
    WriteReport(dir);
  } catch (const ReportError& e) {
    return e.what();
  }
  return "no error";
}

TEST_F(ReportOfRun, ErrorsNameTheFolderOrFileAndLeaveNoReport) {
  const fs::path missing = dir_->path() / "no_such_folder";
  EXPECT_EQ(ReportErrorOf(missing), missing.string() + ": no such results folder (srsplan run --out writes one)");
  const fs::path empty = dir_->path() / "empty";
  fs::create_directories(empty);
  EXPECT_EQ(ReportErrorOf(empty),
            (empty / "metrics.json").string() + ": not found: not the folder of one run (srsplan run writes it)");
  EXPECT_FALSE(fs::exists(empty / "report.html"));

  const fs::path no_traj = Copy("no_traj");
  fs::remove(no_traj / "trajectory_kdl.csv");
  EXPECT_EQ(ReportErrorOf(no_traj),
            (no_traj / "trajectory_kdl.csv").string() + ": not found (metrics.json lists solver kdl)");
  EXPECT_FALSE(fs::exists(no_traj / "report.html"));

  const fs::path bad_json = Copy("bad_json");
  WriteText(bad_json / "metrics.json", "{\"solvers\": ");
  EXPECT_NE(ReportErrorOf(bad_json).find((bad_json / "metrics.json").string() + ": not valid JSON"), std::string::npos);

  const fs::path no_robot = Copy("no_robot");
  nlohmann::json m = nlohmann::json::parse(ReadText(no_robot / "metrics.json"));
  m.erase("robot");
  WriteText(no_robot / "metrics.json", m.dump());
  EXPECT_EQ(ReportErrorOf(no_robot), (no_robot / "metrics.json").string() + ": robot: missing");

  const fs::path short_csv = Copy("short_csv");
  const std::string text = ReadText(short_csv / "trajectory_srs.csv");
  WriteText(short_csv / "trajectory_srs.csv", text.substr(0, text.rfind('\n', text.size() - 2) + 1));
  EXPECT_NE(ReportErrorOf(short_csv).find("trajectory_srs.csv: 20 rows, the first solver's file has 21"),
            std::string::npos)
      << ReportErrorOf(short_csv);
}

TEST_F(ReportOfRun, ReportCommand) {
  const fs::path dir = Copy("cli");
  const auto r = RunSrsplan(dir_->path(), "report '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("report: " + (dir / "report.html").string() + " (2 solvers, 21 frames, 18 robot meshes"),
            std::string::npos)
      << r.out;
  const auto bad = RunSrsplan(dir_->path(), "report '" + (dir_->path() / "nothing").string() + "'");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(bad.err, "srsplan: error: " + (dir_->path() / "nothing").string() +
                         ": no such results folder (srsplan run --out writes one)\n");
}

}  // namespace

namespace {

TEST(ReportRunFolders, ARunFolderOrTheRunsOfASweep) {
  ScopedTempDir tmp("report_sweep");
  WriteText(tmp / "metrics.json", "{}");
  EXPECT_EQ(srsplan::app::ReportRunFolders(tmp.path()), std::vector<fs::path>{tmp.path()});
  fs::remove(tmp / "metrics.json");
  WriteText(tmp / "sweep.json", R"({"runs": [{"dir": "circle_tol_1e-03"}, {"dir": "square_tol_1e-03"}]})");
  EXPECT_EQ(srsplan::app::ReportRunFolders(tmp.path()),
            (std::vector<fs::path>{tmp / "circle_tol_1e-03", tmp / "square_tol_1e-03"}));
  WriteText(tmp / "sweep.json", R"({"runs": [{"folder": "x"}]})");
  try {
    srsplan::app::ReportRunFolders(tmp.path());
    ADD_FAILURE() << "no error";
  } catch (const ReportError& e) {
    EXPECT_EQ(std::string(e.what()), (tmp / "sweep.json").string() + ": runs[0].dir: missing");
  }
}

}  // namespace

namespace {

TEST_F(ReportOfRun, AFieldOfTheWrongTypeNamesMetricsJson) {
  const fs::path dir = Copy("wrong_type");
  nlohmann::json m = nlohmann::json::parse(ReadText(dir / "metrics.json"));
  m["solver_names"]["srs"] = 3;
  WriteText(dir / "metrics.json", m.dump());
  const std::string what = ReportErrorOf(dir);
  EXPECT_EQ(what.rfind((dir / "metrics.json").string() + ": unexpected content: ", 0), 0u) << what;
  EXPECT_FALSE(fs::exists(dir / "report.html"));
}

}  // namespace

namespace srsplan::app {
namespace {

// A plan's folder (kind: plan): projections with different state counts replay on the longest one's time
// line; the first and last frames are the CSV's first and last states exactly (resampling keeps the ends).
TEST(ReportOfPlan, ProjectionsReplayOnOneTimeLineFromTheirOwnStates) {
  ScopedTempDir tmp("report_plan");
  const fs::path dir = tmp / "plan";
  const auto r = RunSrsplan(tmp.path(), "run '" SRSPLAN_SOURCE_DIR "/scenarios/plan_carry_upright.yaml' --out '" +
                                            dir.string() + "' --quiet --set outputs.plots=false");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(dir / "report.html"));
  const nlohmann::json metrics = nlohmann::json::parse(ReadText(dir / "metrics.json"));
  std::size_t longest = 0, solved = 0;
  for (const auto& [label, p] : metrics.at("solvers").items()) {
    if (!p.at("solved").get<bool>()) continue;
    ++solved;
    longest = std::max(longest, p.at("states").get<std::size_t>());
  }
  ASSERT_GT(solved, 0u);
  const nlohmann::json data = DataBlock(ReadText(dir / "report.html"));
  EXPECT_EQ(data.at("frames").get<std::size_t>(), longest);
  ASSERT_EQ(data.at("solvers").size(), solved);
  EXPECT_FALSE(data.at("scene").is_null()) << "the plan's obstacles are drawn";
  for (const auto& s : data.at("solvers")) {
    const std::string label = s.at("label").get<std::string>();
    SCOPED_TRACE(label);
    const Table t = ReadTable(dir / ("trajectory_" + label + ".csv"));
    const std::vector<float> q = DecodeFloats(s.at("q_f32").get<std::string>());
    ASSERT_EQ(q.size(), longest * 7u);
    for (int j = 0; j < 7; ++j) {
      const std::vector<double> col = t.Column("q" + std::to_string(j + 1) + "_rad");
      EXPECT_NEAR(q[j], col.front(), 1e-6);
      EXPECT_NEAR(q[(longest - 1) * 7 + j], col.back(), 1e-6);
    }
  }
}

}  // namespace
}  // namespace srsplan::app

namespace {

// A binary STL's triangle count, read here: the uint32 after the 80-byte header (little-endian).
std::uint32_t StlTriangles(const fs::path& file) {
  const std::string b = ReadText(file);
  EXPECT_GE(b.size(), 84u) << file;
  std::uint32_t n = 0;
  for (int k = 0; k < 4; ++k) n |= std::uint32_t{static_cast<unsigned char>(b[80 + k])} << (8 * k);
  EXPECT_EQ(b.size(), 84u + 50u * n) << file << ": not a binary STL of " << n << " triangles";
  return n;
}

// A short simulated screw run (srs, 2 strokes of 40 points, a reset of 20): the bolt, plate and gripper
// in the page's data block against the results files and the parts' URDFs and STL files.
TEST(ReportOfSimulation, BoltDepthSamplesFrameTimesAndPartMeshesMatchTheResultsFiles) {
  ScopedTempDir tmp("report_sim");
  const fs::path out = tmp / "run";
  const auto r = RunSrsplan(tmp.path(), "run '" SRSPLAN_SOURCE_DIR "/scenarios/screw_sim.yaml' --out '" +
                                            out.string() + "' --solvers srs --set outputs.plots=false"
                                            " --set task.screw_points=40 --set task.reset_points=20");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = WriteReport(out);
  EXPECT_EQ(summary.sim_parts, 5);  // plate, bolt; the gripper's palm and two fingers
  EXPECT_EQ(summary.simulated_solvers, 1);
  const nlohmann::json data = DataBlock(ReadText(out / "report.html"));
  const nlohmann::json& parts = data.at("simulation").at("parts");
  ASSERT_EQ(parts.size(), 5u);
  const fs::path stl = SRSPLAN_SOURCE_DIR "/meshes/m6_bolt/meshes";
  EXPECT_EQ(parts[0].at("link"), "plate");
  EXPECT_EQ(parts[0].at("mesh").at("triangles").get<std::uint32_t>(), StlTriangles(stl / "plate.stl"));
  EXPECT_EQ(DecodeU32(parts[0].at("mesh").at("indices_u32").get<std::string>()).size(), 3u * StlTriangles(stl / "plate.stl"));
  EXPECT_TRUE(parts[0].at("chain").empty()) << "the plate is the part's root";
  EXPECT_EQ(parts[1].at("link"), "bolt");
  EXPECT_EQ(parts[1].at("mesh").at("triangles").get<std::uint32_t>(), StlTriangles(stl / "bolt.stl"));
  EXPECT_EQ(DecodeU32(parts[1].at("mesh").at("indices_u32").get<std::string>()).size(), 3u * StlTriangles(stl / "bolt.stl"));
  // meshes/m6_bolt/urdf/m6_bolt.urdf: thread_slide (prismatic, 8 mm above the plate), thread_turn.
  const nlohmann::json& chain = parts[1].at("chain");
  ASSERT_EQ(chain.size(), 2u);
  EXPECT_EQ(chain[0].at("kind"), "prismatic");
  EXPECT_DOUBLE_EQ(chain[0].at("X_PL")[2].get<double>(), 0.008);
  EXPECT_EQ(chain[1].at("kind"), "revolute");
  // meshes/gripper_2f85/urdf/gripper_2f85.urdf: palm on the root, fingers on prismatic joints (the
  // right one mimics the left with multiplier 1), all on the tool frame.
  const fs::path gstl = SRSPLAN_SOURCE_DIR "/meshes/gripper_2f85/meshes";
  const std::vector<std::pair<std::string, std::string>> gripper = {
      {"gripper_base", "palm.stl"}, {"finger_left", "finger.stl"}, {"finger_right", "finger.stl"}};
  for (std::size_t k = 0; k < gripper.size(); ++k) {
    const nlohmann::json& p = parts[2 + k];
    EXPECT_EQ(p.at("link"), gripper[k].first);
    EXPECT_EQ(p.at("attach"), "tool");
    EXPECT_EQ(p.at("mesh").at("triangles").get<std::uint32_t>(), StlTriangles(gstl / gripper[k].second));
    EXPECT_EQ(p.at("chain").size(), k == 0 ? 0u : 1u);
    if (k > 0) {
      EXPECT_EQ(p.at("chain")[0].at("kind"), "prismatic");
      EXPECT_EQ(p.at("chain")[0].at("multiplier").get<double>(), 1.0);
    }
  }
  EXPECT_EQ(parts[0].at("attach"), "hole");
  EXPECT_EQ(parts[1].at("attach"), "hole");

  const nlohmann::json& sim = data.at("solvers").at(0).at("simulation");
  const Table csv = ReadTable(out / "simulation_srs.csv");
  const std::vector<float> depth = DecodeFloats(sim.at("depth_f32").get<std::string>());
  const std::vector<float> time = DecodeFloats(sim.at("time_f32").get<std::string>());
  const std::vector<double> csv_depth = csv.Column("depth_m"), csv_time = csv.Column("time_s");
  ASSERT_EQ(depth.size(), csv.rows.size());
  ASSERT_EQ(time.size(), csv.rows.size());
  const std::vector<float> finger = DecodeFloats(sim.at("finger_f32").get<std::string>());
  const std::vector<double> csv_finger = csv.Column("finger_m");
  ASSERT_EQ(finger.size(), csv.rows.size());
  for (std::size_t i = 0; i < depth.size(); ++i) {
    EXPECT_EQ(finger[i], static_cast<float>(csv_finger[i])) << i;
    EXPECT_EQ(depth[i], static_cast<float>(csv_depth[i])) << i;
    EXPECT_EQ(time[i], static_cast<float>(csv_time[i])) << i;
  }
  const nlohmann::json m = nlohmann::json::parse(ReadText(out / "metrics.json"));
  EXPECT_FLOAT_EQ(static_cast<float>(depth.back()), static_cast<float>(m.at("simulation").at("srs").at("depth_m").get<double>()));
  EXPECT_DOUBLE_EQ(sim.at("pitch_m").get<double>(), 0.001);  // scenarios/screw_sim.yaml
  // Frame times: one per trajectory row (40 + 20 + 40), rising; the sample at or before a frame's time
  // is of the stroke for frames inside a stroke and of the reset inside the reset (the CSV's phases).
  const std::vector<float> frame_time = DecodeFloats(sim.at("frame_time_f32").get<std::string>());
  ASSERT_EQ(frame_time.size(), 100u);
  const int phase = static_cast<int>(std::find(csv.header.begin(), csv.header.end(), "phase") - csv.header.begin());
  auto phase_at = [&](float t) {
    std::size_t k = 0;
    while (k + 1 < csv_time.size() && static_cast<float>(csv_time[k + 1]) <= t) ++k;
    return csv.rows[k].at(static_cast<std::size_t>(phase));
  };
  for (std::size_t f = 1; f < frame_time.size(); ++f) EXPECT_GT(frame_time[f], frame_time[f - 1]) << f;
  for (int f = 2; f < 40; ++f) EXPECT_EQ(phase_at(frame_time[static_cast<std::size_t>(f)]), "stroke") << f;
  for (int f = 42; f < 60; ++f) EXPECT_EQ(phase_at(frame_time[static_cast<std::size_t>(f)]), "reset") << f;
  for (int f = 62; f < 100; ++f) EXPECT_EQ(phase_at(frame_time[static_cast<std::size_t>(f)]), "stroke") << f;
}

TEST_F(ReportOfRun, WithoutSimulationFilesThereAreNoSimulatedParts) {
  const fs::path dir = Copy("no_sim");
  const auto summary = WriteReport(dir);
  EXPECT_EQ(summary.sim_parts, 0);
  const nlohmann::json data = DataBlock(ReadText(dir / "report.html"));
  EXPECT_TRUE(data.at("simulation").is_null());
  for (const auto& s : data.at("solvers")) EXPECT_TRUE(s.at("simulation").is_null());
}

}  // namespace
