// Helpers shared by the unit tests: temporary folders, file text, the bundled iiwa model and seeded
// random joint vectors. Not part of any library.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "ik/joint_sampling.h"
#include "ik/kinematics.h"
#include "ik/robot_model.h"

namespace srsplan::testing {

inline std::string IiwaUrdfPath() { return SRSPLAN_SOURCE_DIR "/meshes/iiwa14/urdf/iiwa14.urdf"; }
/** The folder holding the iiwa package (so package://iiwa14_description resolves through package.xml). */
// The bundled LBR iiwa 14, loaded once per test program.
inline const RobotModel& Iiwa() {
  static const RobotModel model = RobotModel::FromUrdfFile(IiwaUrdfPath());
  return model;
}

inline std::string MeshesDir() { return SRSPLAN_SOURCE_DIR "/meshes"; }

inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("test: cannot read " + path.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("test: cannot write " + path.string());
  out << text;
}

/** `text` with exactly one occurrence of `from` replaced by `to`; fails the test when `from` is not
 *  found exactly once (so a test URDF never silently stays unchanged). */
inline std::string ReplaceOnce(const std::string& text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "test URDF edit: '" << from << "' not found";
  if (pos == std::string::npos) return text;
  EXPECT_EQ(text.find(from, pos + from.size()), std::string::npos) << "test URDF edit: '" << from << "' is not unique";
  std::string out = text;
  out.replace(pos, from.size(), to);
  return out;
}

/** A fresh folder under the test temp dir, unique per process and call, removed on destruction. */
class ScopedTempDir {
 public:
  explicit ScopedTempDir(const std::string& tag = "srsplan") {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
    if (info) name += std::string("_") + info->name();
    path_ = std::filesystem::path(::testing::TempDir()) / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScopedTempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScopedTempDir(const ScopedTempDir&) = delete;
  ScopedTempDir& operator=(const ScopedTempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& rest) const { return path_ / rest; }

 private:
  std::filesystem::path path_;
};

/** Everything under `dir` (hidden entries included, links not followed): one line per entry with its
 *  relative path, type, permission bits and its bytes (a file's contents, a link's target), sorted.
 *  Two equal snapshots mean the tree is byte-for-byte the same. */
inline std::string TreeSnapshot(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> lines;
  auto mode = [](const fs::file_status& st) { return std::to_string(static_cast<unsigned>(st.permissions()) & 07777u); };
  lines.push_back(". dir " + mode(fs::symlink_status(dir)));
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    const fs::file_status st = fs::symlink_status(it->path());
    const std::string name = fs::relative(it->path(), dir).string();
    if (fs::is_symlink(st)) {
      lines.push_back(name + " link -> " + fs::read_symlink(it->path()).string());
    } else if (fs::is_directory(st)) {
      lines.push_back(name + " dir " + mode(st));
    } else {
      std::ifstream in(it->path(), std::ios::binary);
      std::stringstream bytes;
      bytes << in.rdbuf();
      lines.push_back(name + " file " + mode(st) + " " + std::to_string(bytes.str().size()) + " bytes: " + bytes.str());
    }
  }
  std::sort(lines.begin(), lines.end());
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

/** What a run of the srsplan program printed and returned. */
struct CliRun {
  int exit_code{-1};
  std::string out;
  std::string err;
};

/** Runs the program `binary` with `args` with ROS_PACKAGE_PATH unset (so the caller's environment does not
 *  change the outcome) and `env` prepended (e.g. "PATH=... "), stdout and stderr captured to files in
 *  `dir` (so stderr is not a terminal), which are removed again. */
inline CliRun RunProgram(const std::filesystem::path& dir, const std::string& binary, const std::string& args,
                         const std::string& env = "") {
  static std::atomic<int> counter{0};
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const std::filesystem::path out = dir / ("stdout_" + tag + ".txt"), err = dir / ("stderr_" + tag + ".txt");
  const std::string command = "env -u ROS_PACKAGE_PATH " + env + "'" + binary + "' " + args + " > '" + out.string() +
                              "' 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = ReadText(out);
  run.err = ReadText(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return run;
}

/** Runs `srsplan ARGS` (SRSPLAN_BINARY), as RunProgram. */
inline CliRun RunSrsplan(const std::filesystem::path& dir, const std::string& args, const std::string& env = "") {
  return RunProgram(dir, SRSPLAN_BINARY, args, env);
}

// The CLI's output files, read through these helpers only (so a change of columns or keys is made here).

/** A CSV file with a header line: cells as text, looked up by column name. */
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /** Index of column `name`; fails the test and returns -1 when there is none. */
  int Column(const std::string& name) const;
  /** Column `name` of every row as numbers. */
  std::vector<double> Numbers(const std::string& name) const;
};
CsvTable ReadCsv(const std::filesystem::path& file);

/** The joint vectors of a trajectory_<label>.csv (`run`: columns q1..qN; a plan: q1_rad..qN_rad), one per
 *  row, in the file's order. */
std::vector<Eigen::VectorXd> TrajectoryJoints(const std::filesystem::path& csv, int num_joints);

/** metrics.json of a plan run: the figures of projection `label` (keys `solved`, `max_violation`, ...). */
const nlohmann::json& PlanProjectionMetrics(const nlohmann::json& metrics, const std::string& label);

/** Options that find the bundled iiwa meshes from a URDF written anywhere. */
// One triangle (0,0,0), (x_mm,0,0), (0,y_mm,0) in COLLADA 1.4.1, written in millimetres (unit tag 0.001)
// with Z up.
inline std::string TriangleDaeMillimetres(double x_mm, double y_mm) {
  const std::string head = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="millimeter" meter="0.001"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri">
      <mesh>
        <source id="tri-pos">
          <float_array id="tri-pos-array" count="9">)";
  const std::string tail = R"(</float_array>
          <technique_common>
            <accessor source="#tri-pos-array" count="3" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="tri-vtx"><input semantic="POSITION" source="#tri-pos"/></vertices>
        <triangles count="1"><input semantic="VERTEX" source="#tri-vtx" offset="0"/><p>0 1 2</p></triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene"><node id="n"><instance_geometry url="#tri"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
  return head + "0 0 0 " + std::to_string(x_mm) + " 0 0 0 " + std::to_string(y_mm) + " 0" + tail;
}

inline RobotModelOptions IiwaMeshOptions() {
  RobotModelOptions options;
  options.package_path = {MeshesDir()};
  return options;
}

/** A joint vector uniform inside the model's limits ([-pi, pi] for continuous joints). */
inline Eigen::VectorXd RandomJoints(const RobotModel& model, std::mt19937_64& rng, double margin_rad = 0.0) {
  return SampleJointsUniform(model, rng, margin_rad);
}

/** The real LBR iiwa's standard DH parameters (a_i = 0), written out here so the tests do not share
 *  code with ik/: A_i = Rz(theta_i) Tz(d_i) Rx(alpha_i); URDF joint convention (joint 4 included).
 *  The product A_1 ... A_frames: the tool flange for 7; for 3 its origin is the elbow point (the
 *  origin of joint 4's frame, where the upper and lower arm meet). */
inline Eigen::Isometry3d IiwaDhForwardKinematics(const Eigen::VectorXd& q, int frames = 7) {
  const double d[7] = {0.36, 0.0, 0.42, 0.0, 0.40, 0.0, 0.126};
  const double alpha[7] = {-M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, M_PI / 2, 0.0};
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int i = 0; i < frames; ++i) {
    const double ct = std::cos(q[i]), st = std::sin(q[i]);
    const double ca = std::cos(alpha[i]), sa = std::sin(alpha[i]);
    Eigen::Matrix4d A;
    A << ct, -st * ca, st * sa, 0.0,
         st, ct * ca, -ct * sa, 0.0,
         0.0, sa, ca, d[i],
         0.0, 0.0, 0.0, 1.0;
    T = T * A;
  }
  Eigen::Isometry3d X;
  X.matrix() = T;
  return X;
}

/** The iiwa's shoulder P2, elbow P3 and wrist P4 in the base frame by the DH chain above (the origins
 *  of frames 1, 3 and 5 of d = 0.36, 0, 0.42, 0, 0.40, 0, 0.126). */
struct IiwaArmPoints {
  Eigen::Vector3d shoulder, elbow, wrist;
};
inline IiwaArmPoints IiwaDhArmPoints(const Eigen::VectorXd& q) {
  const double d[7] = {0.36, 0.0, 0.42, 0.0, 0.40, 0.0, 0.126};
  const double alpha[7] = {-M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, M_PI / 2, 0.0};
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  IiwaArmPoints p;
  for (int i = 0; i < 5; ++i) {
    const double ct = std::cos(q[i]), st = std::sin(q[i]), ca = std::cos(alpha[i]), sa = std::sin(alpha[i]);
    Eigen::Matrix4d A;
    A << ct, -st * ca, st * sa, 0.0, st, ct * ca, -ct * sa, 0.0, 0.0, sa, ca, d[i], 0.0, 0.0, 0.0, 1.0;
    T = T * A;
    if (i == 0) p.shoulder = T.block<3, 1>(0, 3);
    if (i == 2) p.elbow = T.block<3, 1>(0, 3);
    if (i == 4) p.wrist = T.block<3, 1>(0, 3);
  }
  return p;
}

/** The swivel angle as srsplan defines it (SrsSolver::SwivelAngle's documentation), written out here on
 *  the DH points: the elbow's angle about the shoulder-wrist axis u from the plane holding u and the
 *  base's z axis, positive by the right hand about u. */
inline double IiwaDhSwivel(const Eigen::VectorXd& q) {
  const IiwaArmPoints p = IiwaDhArmPoints(q);
  const Eigen::Vector3d u = (p.wrist - p.shoulder).normalized();
  const Eigen::Vector3d ref = (Eigen::Vector3d::UnitZ() - u.z() * u).normalized();
  const Eigen::Vector3d e = (p.elbow - p.shoulder) - (p.elbow - p.shoulder).dot(u) * u;
  return std::atan2(u.dot(ref.cross(e)), ref.dot(e));
}

/** Position error (m) and rotation angle (rad) between two poses, computed here (the angle from the
 *  quaternion of R_a^T R_b), independently of ik's ComputePoseError. */
struct PoseGap {
  double position_m;
  double rotation_rad;
};
inline PoseGap PoseGapOracle(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const Eigen::Quaterniond dq(Eigen::Matrix3d(a.linear().transpose() * b.linear()));
  return {(a.translation() - b.translation()).norm(), 2.0 * std::atan2(dq.vec().norm(), std::abs(dq.w()))};
}

/** The pose gap of q's tip on the iiwa (by the DH model above) to the target X. */
inline PoseGap IiwaPoseGap(const Eigen::VectorXd& q, const Eigen::Isometry3d& X) {
  return PoseGapOracle(IiwaDhForwardKinematics(q), X);
}

/** J's singular values, largest first (Eigen's JacobiSVD; defined in test_support.cpp so the suite
 *  instantiates the SVD once). JacobiSVD<Jacobian>, not <MatrixXd>: the test executable would export a
 *  MatrixXd instantiation, which then preempts the one inside libompl (OMPL's Newton projection asserts). */
Eigen::VectorXd SingularValues(const Jacobian& J);

/** Counts the heap allocations (this test program's operator new, test_support.cpp) made while it lives. */
class CountAllocations {
 public:
  CountAllocations();
  ~CountAllocations();
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;
  long count() const;

 private:
  long start_;
};

/** Prints q with full precision, for reproducers in SCOPED_TRACE. */
inline std::string Reproducer(const std::string& label, std::uint64_t seed, int index, const Eigen::VectorXd& q) {
  std::ostringstream os;
  os.precision(17);
  os << label << ": seed " << seed << ", sample " << index << ", q = [";
  for (int i = 0; i < q.size(); ++i) os << (i ? ", " : "") << q[i];
  os << "]";
  return os.str();
}

}  // namespace srsplan::testing
