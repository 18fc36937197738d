// report.html in a real browser: Debian's chromium, headless, loads a small run's report. The page
// says through <body> attributes (--dump-dom) that it parsed its data and built the expected number of
// meshes and frames without a JavaScript error, and that its own FK of the exported joint frames puts
// the elbow where the run's FK did; a screenshot at a fixed frame (kept in the build folder, see
// kShotDir) shows the robot. Counts are checked against the URDF and the CSV files, read here.
// Not skipped: without chromium the test fails and says how to install it.
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include <png.h>
#include <unistd.h>

#include <gtest/gtest.h>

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
  if (::geteuid() == 0) command += " --no-sandbox";  // chromium refuses to run as root with its sandbox
  command += " " + mode + " '" + url + "' > '" + out.string() + "' 2> '" + err.string() + "'";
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

// A small run (the paper's circle, 2 cycles of 50 points, srs and kdl, with plots), shared by the tests.
class ReportInBrowser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScopedTempDir("report_browser");
    const auto r = RunSrsplan(dir_->path(), "run '" SRSPLAN_SOURCE_DIR "/scenarios/circle.yaml' --out '" +
                                                Results().string() +
                                                "' --solvers srs,kdl --set task.cycles=2 --set task.points_per_cycle=50");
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
  EXPECT_EQ(rows, 101u);
  EXPECT_EQ(body.at("data-frames"), std::to_string(rows));
  EXPECT_EQ(body.at("data-solvers"), "2");
  EXPECT_EQ(body.at("data-obstacles"), "0");
  EXPECT_EQ(body.at("data-frame"), "30");
  // The page's FK (three.js matrices, float32 joints) against the run's elbow points (C++ FK, doubles).
  EXPECT_LT(std::stod(body.at("data-fk-error-m")), 1e-5);
}

TEST_F(ReportInBrowser, ScreenshotAtAFixedFrameShowsTheRobot) {
  fs::create_directories(kShotDir);
  const fs::path shot = kShotDir / "report.png";
  fs::remove(shot);
  const Browser b = RunChromium(dir_->path(), "--screenshot='" + shot.string() + "'",
                                Url(Results() / "report.html", "#frame=30&solver=srs&compare=kdl"));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  ASSERT_TRUE(fs::exists(shot)) << b.err;
  const Image img = ReadPng(shot);
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 900);
  double sum = 0, sum2 = 0;
  std::size_t orange = 0;
  const std::size_t pixels = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  for (std::size_t i = 0; i < pixels; ++i) {
    const int r = img.rgb[3 * i], g = img.rgb[3 * i + 1], bl = img.rgb[3 * i + 2];
    const double y = 0.299 * r + 0.587 * g + 0.114 * bl;
    sum += y;
    sum2 += y * y;
    // The moving links' KUKA orange (0xf07d00) under any lighting: red well above green above blue.
    if (r > 90 && r > 1.4 * g && g > 1.5 * bl + 10) ++orange;
  }
  const double mean = sum / static_cast<double>(pixels);
  const double variance = sum2 / static_cast<double>(pixels) - mean * mean;
  std::printf("screenshot %s: luminance mean %.1f, variance %.1f, orange pixels %.2f %%\n", shot.c_str(), mean,
              variance, 100.0 * static_cast<double>(orange) / static_cast<double>(pixels));
  EXPECT_GT(variance, 100.0) << "a blank page has variance 0";
  EXPECT_GT(static_cast<double>(orange), 0.005 * static_cast<double>(pixels)) << "the robot is not drawn";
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
}

}  // namespace
