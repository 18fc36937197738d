// report.html in a real browser: Debian's chromium, headless, loads a small run's report. The page
// says through <body> attributes (--dump-dom) that it parsed its data and built the expected number of
// meshes and frames without a JavaScript error, and that its own FK of the exported joint frames puts
// the elbow where the run's FK did; what it draws (read back from its meshes with `#probe=`) puts every
// solver's tool frame and elbow where the test's own DH model puts the trajectory CSV's joints;
// screenshots at fixed frames (kept in the build folder, see
// kShotDir) show the robot, with red links where the run's clearance file says the arm is in the wall
// and none where it is clear. Counts and frames come from the URDF and the CSV files, read here.
// Not skipped: without chromium the test fails and says how to install it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <png.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace {

namespace fs = std::filesystem;
using srsplan::testing::ReadText;
using srsplan::testing::RunSrsplan;
using srsplan::testing::ScopedTempDir;
using srsplan::testing::WriteText;

/** Where the screenshots are kept after the test (the README's picture is one of them). */
const fs::path kShotDir = fs::path(SRSPLAN_TEST_OUTPUT_DIR) / "report_browser";

std::string FindChromium() {
  if (const char* env = std::getenv("SRSPLAN_CHROMIUM"); env && *env) return env;
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  std::vector<std::string> dirs;
  for (std::string d; std::getline(ss, d, ':');) dirs.push_back(d);
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    for (const auto& d : dirs) {
      const fs::path p = fs::path(d) / name;
      if (::access(p.c_str(), X_OK) == 0) return p.string();
    }
  }
  return "";
}

struct Browser {
  int exit_code{-1};
  std::string out;
  std::string err;
};

// Headless chromium on `url` with `mode` (--dump-dom or --screenshot=FILE); a fresh profile each time.
// --virtual-time-budget lets the page's scripts run to completion before the DOM is dumped.
Browser RunChromium(const fs::path& work, const std::string& mode, const std::string& url) {
  const std::string chromium = FindChromium();
  static int counter = 0;
  const fs::path profile = work / ("profile_" + std::to_string(counter++));
  const fs::path out = work / "chromium_out.txt", err = work / "chromium_err.txt";
  std::string command = "timeout 300 '" + chromium + "' --headless --disable-gpu --enable-unsafe-swiftshader"
                        " --use-angle=swiftshader --no-first-run --disable-extensions --hide-scrollbars"
                        " --window-size=1280,900 --virtual-time-budget=15000 --user-data-dir='" +
                        profile.string() + "'";
  // Without its sandbox: chromium refuses the sandbox as root and cannot set it up in containers that
  // lack user namespaces; the page is our own file and the browser never goes online here.
  command += " --no-sandbox " + mode + " '" + url + "' > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  Browser b;
  b.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  b.out = ReadText(out);
  b.err = ReadText(err);
  fs::remove_all(profile);
  return b;
}

// The attributes of the dumped page's <body> element.
std::map<std::string, std::string> BodyAttributes(const std::string& dom) {
  std::map<std::string, std::string> out;
  const auto begin = dom.find("<body");
  if (begin == std::string::npos) return out;
  const std::string tag = dom.substr(begin, dom.find('>', begin) - begin);
  const std::regex attribute("([a-z-]+)=\"([^\"]*)\"");
  for (std::sregex_iterator it(tag.begin(), tag.end(), attribute), end; it != end; ++it) out[(*it)[1]] = (*it)[2];
  return out;
}

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

struct Image {
  int width{0}, height{0};
  std::vector<unsigned char> rgb;
};

Image ReadPng(const fs::path& file) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Image out;
  if (!png_image_begin_read_from_file(&image, file.c_str())) {
    ADD_FAILURE() << file << ": " << image.message;
    return out;
  }
  image.format = PNG_FORMAT_RGB;
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) {
    ADD_FAILURE() << file << ": " << image.message;
    return out;
  }
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  return out;
}

/** Pixel counts of a screenshot. */
struct Colours {
  double variance{0};    ///< of the luminance
  double orange{0};      ///< fraction: the moving links' KUKA orange (0xf07d00) under any lighting
  double red{0};         ///< fraction: clearance colouring (0xff2020 near, 0x7a0000 in contact), shaded
};

Colours Measure(const Image& img) {
  double sum = 0, sum2 = 0;
  std::size_t orange = 0, red = 0;
  const std::size_t pixels = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  for (std::size_t i = 0; i < pixels; ++i) {
    const int r = img.rgb[3 * i], g = img.rgb[3 * i + 1], b = img.rgb[3 * i + 2];
    const double y = 0.299 * r + 0.587 * g + 0.114 * b;
    sum += y;
    sum2 += y * y;
    if (r > 90 && r > 1.4 * g && g > 1.5 * b + 10) ++orange;  // green about half of red, blue near 0
    if (r > 70 && g < 0.3 * r && b < 0.3 * r) ++red;          // green and blue both small
  }
  Colours c;
  const double n = static_cast<double>(pixels);
  c.variance = sum2 / n - (sum / n) * (sum / n);
  c.orange = static_cast<double>(orange) / n;
  c.red = static_cast<double>(red) / n;
  return c;
}

// A small run with a scene: the paper's circle beside a wall (scenarios/circle_near_wall.yaml), one
// cycle of 40 points, the SRS IK with q0 = 0 (hits the wall) and with q0: auto (turns the elbow away).
class ReportInBrowser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScopedTempDir("report_browser");
    const auto r = RunSrsplan(dir_->path(), "run '" SRSPLAN_SOURCE_DIR "/scenarios/circle_near_wall.yaml' --out '" +
                                                Results().string() +
                                                "' --solvers srs,srs_auto --set task.cycles=1 --set task.points_per_cycle=40");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  void SetUp() override {
    ASSERT_FALSE(FindChromium().empty())
        << "chromium not found on PATH (nor SRSPLAN_CHROMIUM): install it with tools/install_deps.sh (Debian "
           "package chromium); this test is not skipped";
    ASSERT_TRUE(fs::exists(Results() / "report.html"));
  }
  static fs::path Results() { return dir_->path() / "results"; }
  static std::string Url(const fs::path& file, const std::string& hash = "") {
    return "file://" + fs::absolute(file).string() + hash;
  }
  // Column `name` of clearance_<label>.csv, read here.
  static std::vector<double> ClearanceColumn(const std::string& label, const std::string& name) {
    std::stringstream ss(ReadText(Results() / ("clearance_" + label + ".csv")));
    std::string line;
    std::getline(ss, line);
    std::vector<std::string> header;
    std::stringstream hs(line);
    for (std::string c; std::getline(hs, c, ',');) header.push_back(c);
    const auto col = static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
    std::vector<double> out;
    while (std::getline(ss, line)) {
      std::stringstream ls(line);
      std::string cell;
      for (std::size_t k = 0; k <= col; ++k) std::getline(ls, cell, ',');
      out.push_back(std::stod(cell));
    }
    return out;
  }
  static Colours Screenshot(const std::string& name, const std::string& hash) {
    fs::create_directories(kShotDir);
    const fs::path shot = kShotDir / name;
    fs::remove(shot);
    const Browser b = RunChromium(dir_->path(), "--screenshot='" + shot.string() + "'", Url(Results() / "report.html", hash));
    EXPECT_EQ(b.exit_code, 0) << b.err;
    EXPECT_TRUE(fs::exists(shot)) << b.err;
    const Image img = ReadPng(shot);
    EXPECT_EQ(img.width, 1280);
    EXPECT_EQ(img.height, 900);
    const Colours c = Measure(img);
    std::printf("screenshot %s (%s): luminance variance %.1f, orange %.2f %%, red %.2f %%\n", shot.c_str(),
                hash.c_str(), c.variance, 100 * c.orange, 100 * c.red);
    return c;
  }
  static ScopedTempDir* dir_;
};
ScopedTempDir* ReportInBrowser::dir_ = nullptr;

TEST_F(ReportInBrowser, PageIsReadyWithTheExpectedMeshesAndFrames) {
  const Browser b = RunChromium(dir_->path(), "--dump-dom", Url(Results() / "report.html", "#frame=30"));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto body = BodyAttributes(b.out);
  ASSERT_EQ(body.count("data-srsplan-status"), 1u) << b.out.substr(0, 2000);
  ASSERT_EQ(body.at("data-srsplan-status"), "ready");
  // One robot per solver, each with the URDF's visuals; one frame per row of the trajectory files.
  const std::size_t visuals = Count(ReadText(SRSPLAN_SOURCE_DIR "/meshes/iiwa14/urdf/iiwa14.urdf"), "<visual>");
  EXPECT_EQ(visuals, 9u);
  EXPECT_EQ(body.at("data-meshes"), std::to_string(2 * visuals));
  const std::size_t rows = Count(ReadText(Results() / "trajectory_srs.csv"), "\n") - 1;
  EXPECT_EQ(rows, 41u);
  EXPECT_EQ(body.at("data-frames"), std::to_string(rows));
  EXPECT_EQ(body.at("data-solvers"), "2");
  EXPECT_EQ(body.at("data-obstacles"), "1");  // the scenario's wall
  EXPECT_EQ(body.at("data-sim-parts"), "0");  // not simulated
  EXPECT_EQ(body.at("data-frame"), "30");
  // The page's FK (three.js matrices, float32 joints) against the run's elbow points (C++ FK, doubles).
  EXPECT_LT(std::stod(body.at("data-fk-error-m")), 1e-5);
}

// What the page draws, read back from its meshes (`#probe=`), against the trajectory CSVs' joints put
// through the test's own DH model: at five frames, for every replayed solver, the tool frame (position
// and orientation) and the elbow point. The page poses float32 joints: 1e-5 m and 1e-5 rad allowed.
TEST_F(ReportInBrowser, EverySolversDrawnToolFrameAndElbowMatchAnIndependentFkOfTheCsvJoints) {
  const std::vector<int> frames = {0, 9, 20, 33, 40};
  std::string list;
  for (int f : frames) list += (list.empty() ? "" : ",") + std::to_string(f);
  const Browser b = RunChromium(dir_->path(), "--dump-dom", Url(Results() / "report.html", "#frame=5&probe=" + list));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto body = BodyAttributes(b.out);
  ASSERT_EQ(body.at("data-srsplan-status"), "ready");
  EXPECT_EQ(body.at("data-frame"), "5") << "probing leaves the shown frame alone";
  ASSERT_EQ(body.count("data-fk-probe"), 1u);
  std::map<std::pair<std::string, int>, std::vector<double>> drawn;
  std::stringstream entries(body.at("data-fk-probe"));
  for (std::string entry; std::getline(entries, entry, ';');) {
    std::stringstream es(entry);
    std::string label;
    int frame = -1;
    es >> label >> frame;
    std::vector<double> v(10);
    for (double& x : v) es >> x;
    ASSERT_FALSE(es.fail()) << "probe entry '" << entry << "'";
    drawn[{label, frame}] = v;
  }
  const std::vector<std::string> solvers = {"srs", "srs_auto"};
  EXPECT_EQ(drawn.size(), solvers.size() * frames.size());
  for (const std::string& label : solvers) {
    const std::vector<Eigen::VectorXd> q =
        srsplan::testing::TrajectoryJoints(Results() / ("trajectory_" + label + ".csv"), 7);
    ASSERT_EQ(q.size(), 41u);
    for (int f : frames) {
      SCOPED_TRACE(label + " frame " + std::to_string(f));
      ASSERT_EQ(drawn.count({label, f}), 1u);
      const std::vector<double>& v = drawn.at({label, f});
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
      X.linear() = Eigen::Quaterniond(v[6], v[3], v[4], v[5]).normalized().toRotationMatrix();
      const auto gap = srsplan::testing::PoseGapOracle(X, srsplan::testing::IiwaDhForwardKinematics(q[f]));
      EXPECT_LT(gap.position_m, 1e-5);
      EXPECT_LT(gap.rotation_rad, 1e-5);
      const Eigen::Vector3d elbow = srsplan::testing::IiwaDhForwardKinematics(q[f], 3).translation();
      EXPECT_LT((Eigen::Vector3d(v[7], v[8], v[9]) - elbow).norm(), 1e-5);
    }
  }
  // The two solvers' arms differ (q0: auto turns the elbow away), so each is checked on its own pose.
  double largest_elbow_gap = 0.0;
  for (int f : frames) {
    if (!drawn.count({"srs", f}) || !drawn.count({"srs_auto", f})) continue;
    const auto &a = drawn.at({"srs", f}), &c = drawn.at({"srs_auto", f});
    largest_elbow_gap = std::max(largest_elbow_gap, std::hypot(a[7] - c[7], a[8] - c[8], a[9] - c[9]));
  }
  EXPECT_GT(largest_elbow_gap, 0.05);
}

// At the frame where the run's clearance file has srs deepest in the wall, the robot is drawn and
// links are red; where srs_auto is clear of the colouring margin everywhere, it is drawn without red.
TEST_F(ReportInBrowser, ScreenshotsAtFixedFramesShowTheRobotAndTheClearanceColouring) {
  const std::vector<double> srs = ClearanceColumn("srs", "min_clearance_m");
  const auto deepest = static_cast<int>(std::min_element(srs.begin(), srs.end()) - srs.begin());
  ASSERT_LT(srs[static_cast<std::size_t>(deepest)], 0.0) << "the scenario's wall no longer reaches the arm";
  const Colours hit = Screenshot("report.png", "#frame=" + std::to_string(deepest) + "&solver=srs&compare=srs_auto");
  EXPECT_GT(hit.variance, 100.0) << "a blank page has variance 0";
  EXPECT_GT(hit.orange + hit.red, 0.01) << "the robot is not drawn";
  EXPECT_GT(hit.orange, 0.001) << "links clear of the wall should keep their colour";
  EXPECT_GT(hit.red, 0.002) << "no link coloured by clearance";

  // The page's colouring margin: the scene's margin_m, or the report's default when that is 0.
  const nlohmann::json m = nlohmann::json::parse(ReadText(Results() / "metrics.json"));
  const double scene_margin = m.at("scene").at("clearance_margin_m").get<double>();
  const double margin = scene_margin > 0 ? scene_margin : 0.03;
  const std::vector<double> aut = ClearanceColumn("srs_auto", "min_clearance_m");
  const auto clearest = static_cast<int>(std::max_element(aut.begin(), aut.end()) - aut.begin());
  ASSERT_GT(aut[static_cast<std::size_t>(clearest)], margin);
  const Colours clear = Screenshot("report_clear.png", "#frame=" + std::to_string(clearest) + "&solver=srs_auto");
  EXPECT_GT(clear.orange, 0.005) << "the robot is not drawn";
  EXPECT_LT(clear.red, 0.0002) << "a link is red although srs_auto is clear of the margin at this frame";
}

// The status is worth checking only if a broken page says so: a wrong data format, a bad hash.
TEST_F(ReportInBrowser, ErrorsAreReportedOnTheBody) {
  const fs::path broken = dir_->path() / "broken.html";
  WriteText(broken, srsplan::testing::ReplaceOnce(ReadText(Results() / "report.html"), "\"format\":1,", "\"format\":99,"));
  Browser b = RunChromium(dir_->path(), "--dump-dom", Url(broken));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(BodyAttributes(b.out)["data-srsplan-status"], "error: unknown data format 99");

  b = RunChromium(dir_->path(), "--dump-dom", Url(Results() / "report.html", "#solver=nope"));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(BodyAttributes(b.out)["data-srsplan-status"], "error: #solver=nope: no such solver");

  b = RunChromium(dir_->path(), "--dump-dom", Url(Results() / "report.html", "#probe=3,41"));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(BodyAttributes(b.out)["data-srsplan-status"], "error: #probe=3,41: bad frame 41");
}

// A short simulated screw run (scenarios/screw_sim.yaml, srs, 2 strokes of 30 points): the page draws
// the parts' URDFs' visual meshes (plate, bolt, the gripper's palm and fingers) and, at a frame inside the second stroke, the bolt at the
// depth of simulation_srs.csv's last sample at or before the time metrics.json gives that frame.
TEST(ReportInBrowserSimulated, PlateAndBoltAreDrawnAtTheSimulatedDepth) {
  ASSERT_FALSE(FindChromium().empty()) << "chromium not found: install it with tools/install_deps.sh";
  ScopedTempDir tmp("report_browser_sim");
  const fs::path out = tmp / "run";
  const auto r = RunSrsplan(tmp.path(), "run '" SRSPLAN_SOURCE_DIR "/scenarios/screw_sim.yaml' --out '" +
                                            out.string() + "' --solvers srs --set outputs.plots=false"
                                            " --set task.screw_points=30 --set task.reset_points=20");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const int frame = 30 + 20 + 15;
  const Browser b = RunChromium(tmp.path(), "--dump-dom", "file://" + out.string() + "/report.html#frame=" +
                                                              std::to_string(frame));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto body = BodyAttributes(b.out);
  ASSERT_EQ(body.at("data-srsplan-status"), "ready");
  const std::size_t visuals = Count(ReadText(SRSPLAN_SOURCE_DIR "/meshes/m6_bolt/urdf/m6_bolt.urdf"), "<visual>") +
                              Count(ReadText(SRSPLAN_SOURCE_DIR "/meshes/gripper_2f85/urdf/gripper_2f85.urdf"), "<visual>");
  EXPECT_EQ(visuals, 5u);  // plate, bolt, palm, two fingers
  EXPECT_EQ(body.at("data-sim-parts"), std::to_string(visuals));
  EXPECT_EQ(body.at("data-frames"), "80");
  // The oracle: the frame's time (metrics.json) and the CSV's samples, read here.
  const nlohmann::json m = nlohmann::json::parse(ReadText(out / "metrics.json"));
  const double t = m.at("simulation").at("srs").at("frame_time_s").at(frame).get<double>();
  std::stringstream ss(ReadText(out / "simulation_srs.csv"));
  std::string line;
  std::getline(ss, line);
  double depth = 0;
  while (std::getline(ss, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    if (static_cast<float>(std::stod(cells.at(0))) > static_cast<float>(t)) break;
    depth = std::stod(cells.at(3));  // depth_m
  }
  EXPECT_GT(depth, 0.0005) << "one stroke turns the bolt in by about 0.75 mm";
  EXPECT_NEAR(std::stod(body.at("data-sim-depth-m")), depth, 1e-9);
}

}  // namespace
