// The Bullet world (scene/physics): the multibody against the model's FK, the helical joint against
// its closed form, a gripped head turned by the wrist, an obstacle in the elbow's path. Every loop is
// capped by a step count; no verdict depends on time.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "ik/kinematics.h"
#include "scene/physics/physics_world.h"
#include "test_support.h"

namespace srsplan::physics {
namespace {

using srsplan::testing::Iiwa;
using srsplan::testing::MeshesDir;

const RobotGeometry& WorldIiwaGeometry() {
  static const RobotGeometry geometry = RobotGeometry::FromModel(Iiwa());
  return geometry;
}

PartModel WorldGripper() { return LoadPartModel(MeshesDir() + "/gripper_2f85/urdf/gripper_2f85.urdf"); }
PartModel WorldBolt() { return LoadPartModel(MeshesDir() + "/m6_bolt/urdf/m6_bolt.urdf"); }
GripperMount GripperAtFlange() {
  GripperMount g;
  g.part = WorldGripper();
  return g;
}
BoltMount BoltInHole() {
  BoltMount b;
  b.part = WorldBolt();
  return b;
}

// The screw scenario's start joints (URDF convention): flange pointing down in front of the robot.
Eigen::VectorXd ScrewStart() {
  Eigen::VectorXd q(7);
  q << 0.527, -0.609, 0.0, 1.430, 0.0, -1.102, -3.0;
  return q;
}

Eigen::Isometry3d TcpInFlange(const PartModel& gripper) {
  return gripper.links[static_cast<std::size_t>(gripper.LinkIndex("gripper_tcp"))].X_PL;
}

// Joints putting the flange at X, by damped least squares from `seed` (iteration-capped).
Eigen::VectorXd WorldSolvePose(const Eigen::Isometry3d& X, Eigen::VectorXd q) {
  Jacobian J;
  for (int it = 0; it < 100; ++it) {
    const Eigen::Isometry3d F = ForwardKinematics(Iiwa(), q);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = X.translation() - F.translation();
    const Eigen::AngleAxisd aa(X.linear() * F.linear().transpose());
    e.tail<3>() = aa.angle() * aa.axis();
    if (e.norm() < 1e-12) break;
    GeometricJacobian(Iiwa(), q, &J);
    q += J.transpose() * (J * J.transpose() + 1e-9 * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(e);
  }
  EXPECT_LT((ForwardKinematics(Iiwa(), q).translation() - X.translation()).norm(), 1e-9);
  return q;
}

std::unique_ptr<PhysicsWorld> BuildOrFail(const WorldSpec& spec) {
  auto built = PhysicsWorld::Build(spec);
  EXPECT_EQ(built.status, BuildStatus::kOk) << built.message;
  return std::move(built.world);
}

TEST(PhysicsWorld, ModelCarriesTheUrdfInertialsWithTheFlangeFoldedIntoLinkSeven) {
  const RobotModel& model = Iiwa();
  ASSERT_EQ(model.inertias().size(), 8u);
  // Hand computation from the URDF: link 7 0.320 kg at z 0.0175, flange 0.058 kg at 0.045 - 0.005.
  const BodyInertia& b7 = model.inertias()[7];
  EXPECT_NEAR(b7.mass_kg, 0.378, 1e-12);
  EXPECT_NEAR(b7.p_BC.z(), (0.320 * 0.0175 + 0.058 * 0.040) / 0.378, 1e-12);
  // Parallel axis about the joint axis (z) adds nothing; about x each part adds m d^2 to the sum.
  const double d7 = 0.0175 - b7.p_BC.z(), df = 0.040 - b7.p_BC.z();
  const double izz7 = 0.320 * 0.05 * 0.05 / 2.0, izzf = 0.058 * 0.04 * 0.04 / 2.0;
  EXPECT_NEAR(b7.I_C(2, 2), izz7 + izzf, 1e-7);
  const double ixx7 = 0.320 * (3 * 0.05 * 0.05 + 0.035 * 0.035) / 12.0;
  const double ixxf = 0.058 * (3 * 0.04 * 0.04 + 0.01 * 0.01) / 12.0;
  EXPECT_NEAR(b7.I_C(0, 0), ixx7 + 0.320 * d7 * d7 + ixxf + 0.058 * df * df, 1e-7);
  double total = 0.0;
  for (const auto& b : model.inertias()) total += b.mass_kg;
  EXPECT_NEAR(total, 29.5, 1e-9);  // the datasheet total the URDF is split from
}

TEST(PhysicsWorld, MultibodyLinkFramesMatchForwardKinematicsAtRandomConfigurations) {
  WorldSpec spec;
  spec.robot = &Iiwa();
  spec.geometry = &WorldIiwaGeometry();
  spec.gripper = GripperAtFlange();
  auto world = BuildOrFail(spec);
  ASSERT_TRUE(world);
  std::mt19937_64 rng(11);
  std::vector<Eigen::Isometry3d> expected;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = srsplan::testing::RandomJoints(Iiwa(), rng);
    world->ResetRobot(q, 0.01);
    JointFrames(Iiwa(), q, &expected);
    const std::vector<Eigen::Isometry3d> got = world->BodyFrames();
    ASSERT_EQ(got.size(), expected.size() + 1);
    for (std::size_t i = 0; i < expected.size(); ++i) {
      // got[0] is the base; JointFrames lists joint 1..n frames and the tip.
      const Eigen::Isometry3d& X = got[i + 1];
      EXPECT_LT((X.translation() - expected[i].translation()).norm(), 1e-9) << "frame " << i << " trial " << trial;
      EXPECT_LT((X.linear() - expected[i].linear()).norm(), 1e-9) << "frame " << i << " trial " << trial;
    }
    const Eigen::Isometry3d tool = ForwardKinematics(Iiwa(), q) * TcpInFlange(spec.gripper->part);
    EXPECT_LT((world->ToolFrame().translation() - tool.translation()).norm(), 1e-9);
  }
}

// The robot far from the bolt: folded up at q = 0 while the hole is 0.8 m away.
WorldSpec BoltOnlySpec(double friction_torque_nm) {
  WorldSpec spec;
  spec.robot = &Iiwa();
  spec.geometry = &WorldIiwaGeometry();
  BoltMount bolt = BoltInHole();
  bolt.X_WH.translation() = Eigen::Vector3d(0.8, 0.0, 0.1);
  bolt.friction_torque_nm = friction_torque_nm;
  spec.bolt = bolt;
  return spec;
}

TEST(PhysicsWorld, TorqueOnTheFreeBoltAdvancesItByThePitchPerTurn) {
  for (double pitch : {0.001, 0.00125}) {
    WorldSpec spec = BoltOnlySpec(0.0);
    spec.bolt->pitch_m = pitch;
    auto world = BuildOrFail(spec);
    ASSERT_TRUE(world);
    world->ResetRobot(Eigen::VectorXd::Zero(7));
    const double slide0 = world->bolt_slide_m(), turn0 = world->bolt_turn_rad();
    // A right-hand thread goes in under a torque about the hole's -z (clockwise from above).
    int steps = 0;
    for (; steps < 20000 && world->bolt_turn_rad() - turn0 > -2.0 * M_PI; ++steps) {
      world->ApplyBoltTorque(-0.001);
      world->Step();
    }
    ASSERT_LT(steps, 20000) << "the bolt did not turn once within the step cap";
    const double turns = (world->bolt_turn_rad() - turn0) / (2.0 * M_PI);
    const double advance = world->bolt_slide_m() - slide0;
    // Closed form of the helix: slide = pitch * turns (both negative: going in).
    EXPECT_NEAR(advance, pitch * turns, 0.02 * pitch * std::abs(turns)) << "pitch " << pitch;
    EXPECT_NEAR(advance, pitch * turns, 1e-6) << "pitch " << pitch;
  }
}

TEST(PhysicsWorld, ThreadFrictionHoldsTheBoltBelowItsTorque) {
  auto world = BuildOrFail(BoltOnlySpec(0.05));
  ASSERT_TRUE(world);
  const double turn0 = world->bolt_turn_rad();
  for (int i = 0; i < 500; ++i) {
    world->ApplyBoltTorque(-0.02);  // below the 0.05 N m bound: held
    world->Step();
  }
  EXPECT_LT(std::abs(world->bolt_turn_rad() - turn0), 1e-3);
  for (int i = 0; i < 500; ++i) {
    world->ApplyBoltTorque(-0.2);  // above: turns
    world->Step();
  }
  EXPECT_LT(world->bolt_turn_rad() - turn0, -0.1);
}

TEST(PhysicsWorld, GrippedHeadTurnedByTheWristAdvancesTheBolt) {
  WorldSpec spec;
  spec.robot = &Iiwa();
  spec.geometry = &WorldIiwaGeometry();
  spec.gripper = GripperAtFlange();
  const Eigen::VectorXd q0 = ScrewStart();
  spec.bolt = BoltInHole();
  spec.bolt->X_WH = HoleFrameUnderTool(spec.bolt->part, ForwardKinematics(Iiwa(), q0) * TcpInFlange(spec.gripper->part));
  auto world = BuildOrFail(spec);
  ASSERT_TRUE(world);
  world->ResetRobot(q0, 0.0);
  world->CommandGripper(GripperCommand::kClose);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(7);
  double grip = 0.0;
  for (int i = 0; i < 1000; ++i) {  // 37.5 mm at 50 mm/s, then pressing
    world->SetJointTargets(q0, zero);
    grip = world->Step().grip_force_n;
  }
  // Closed on the 10 mm head: each finger at (85 - 10) / 2 mm, pressing with the grip force.
  EXPECT_NEAR(world->finger_position_m(), 0.0375, 3e-4);
  EXPECT_NEAR(grip, spec.gripper->grip_force_n, 0.1 * spec.gripper->grip_force_n);
  const double slide0 = world->bolt_slide_m(), turn0 = world->bolt_turn_rad();
  // The tool turns a quarter turn about its z (into the hole) while descending by a quarter pitch,
  // in 1 s: joints from damped least squares on the flange pose at 51 waypoints, linear in between.
  const double quarter = M_PI / 2.0;
  const Eigen::Isometry3d X0 = ForwardKinematics(Iiwa(), q0);
  std::vector<Eigen::VectorXd> waypoints{q0};
  for (int k = 1; k <= 50; ++k) {
    const double u = k / 50.0;
    Eigen::Isometry3d X = X0 * Eigen::AngleAxisd(u * quarter, Eigen::Vector3d::UnitZ());
    X.translation() += X0.linear().col(2) * (u * spec.bolt->pitch_m / 4.0);
    waypoints.push_back(WorldSolvePose(X, waypoints.back()));
  }
  const int steps = 1000;
  double max_penetration = 0.0;
  for (int i = 1; i <= steps + 200; ++i) {
    const double s = std::min(1.0, i / static_cast<double>(steps)) * 50.0;
    const int k = std::min(49, static_cast<int>(s));
    const Eigen::VectorXd& a = waypoints[static_cast<std::size_t>(k)];
    const Eigen::VectorXd& b = waypoints[static_cast<std::size_t>(k + 1)];
    world->SetJointTargets(a + (s - k) * (b - a), i <= steps ? Eigen::VectorXd((b - a) * 50.0) : zero);
    max_penetration = std::max(max_penetration, world->Step().max_penetration_m);
  }
  const double bolt_roll = -(world->bolt_turn_rad() - turn0);
  const double advance = slide0 - world->bolt_slide_m();
  EXPECT_NEAR(bolt_roll, quarter, 2.0 * M_PI / 180.0);  // slip below 2 degrees
  std::printf("bolt roll %.6f deg, advance %.9f m, helix residual %.3e m, penetration %.3e m\n", bolt_roll * 180 / M_PI,
              advance, advance - spec.bolt->pitch_m * bolt_roll / (2 * M_PI), max_penetration);
  // The closed loop arm - pads - thread lets the slide drift off the helix by about 14 um over this
  // quarter turn (Bullet 3.24, 100 iterations; more iterations or MLCP do not change it).
  EXPECT_NEAR(advance, spec.bolt->pitch_m / 4.0, 0.1 * spec.bolt->pitch_m / 4.0);
  EXPECT_LT(max_penetration, 5e-4);
}

TEST(PhysicsWorld, ObstacleInTheElbowsPathIsReportedAsContact) {
  WorldSpec spec;
  spec.robot = &Iiwa();
  spec.geometry = &WorldIiwaGeometry();
  // Swing joint 1 from 0 to 1 rad with the elbow bent; a box sits where the elbow passes at 0.5 rad.
  Eigen::VectorXd qa = Eigen::VectorXd::Zero(7), qb = Eigen::VectorXd::Zero(7);
  qa[1] = qb[1] = 0.6;
  qa[3] = qb[3] = -1.2;
  qb[0] = 1.0;
  Eigen::VectorXd qm = qa;
  qm[0] = 0.5;
  std::vector<Eigen::Isometry3d> frames;
  JointFrames(Iiwa(), qm, &frames);
  Obstacle box;
  box.name = "pillar";
  box.shape = ObstacleShape::kBox;
  box.size_m = Eigen::Vector3d(0.05, 0.05, 0.05);
  box.X_BO.translation() = frames[3].translation();  // the elbow joint's origin at q_m
  spec.obstacles.push_back(box);
  auto world = BuildOrFail(spec);
  ASSERT_TRUE(world);
  world->ResetRobot(qa);
  bool elbow_hit = false;
  std::string links;
  const int steps = 2000;
  for (int i = 1; i <= steps && !elbow_hit; ++i) {
    const double u = i / static_cast<double>(steps);
    world->SetJointTargets(qa + u * (qb - qa), (qb - qa) / (steps * 1e-3));
    for (const auto& c : world->Step().robot_scene) {
      EXPECT_EQ(c.obstacle, "pillar");
      links += c.robot_link + " ";
      if (c.robot_link == "iiwa_link_3" || c.robot_link == "iiwa_link_4") elbow_hit = true;
    }
  }
  EXPECT_TRUE(elbow_hit) << "links in contact: " << links;
  // Without the box nothing is reported.
  spec.obstacles.clear();
  auto free_world = BuildOrFail(spec);
  free_world->ResetRobot(qa);
  for (int i = 1; i <= steps; ++i) {
    const double u = i / static_cast<double>(steps);
    free_world->SetJointTargets(qa + u * (qb - qa), (qb - qa) / (steps * 1e-3));
    ASSERT_TRUE(free_world->Step().robot_scene.empty());
  }
}


TEST(PhysicsWorld, DroppedBoltComesToRestOnThePlate) {
  WorldSpec spec = BoltOnlySpec(0.0);
  spec.bolt->free = true;  // no thread: it falls 8 mm through the opening until its head meets the plate
  auto world = BuildOrFail(spec);
  ASSERT_TRUE(world);
  const Eigen::Vector3d z = spec.bolt->X_WH.linear().col(2), top = spec.bolt->X_WH.translation();
  EXPECT_NEAR((world->BoltFrame().translation() - top).dot(z), 0.008, 1e-12);
  Eigen::Vector3d before = Eigen::Vector3d::Zero();
  for (int i = 1; i <= 2000; ++i) {
    world->Step();
    if (i == 1900) before = world->BoltFrame().translation();
  }
  const Eigen::Isometry3d X = world->BoltFrame();
  // The bearing face (the bolt frame's origin) on the plate's top face, the bolt upright and at rest.
  EXPECT_NEAR((X.translation() - top).dot(z), 0.0, 3e-4);
  EXPECT_GT(X.linear().col(2).dot(z), std::cos(1.0 * M_PI / 180.0));
  EXPECT_LT((X.translation() - before).norm(), 1e-5);
}

TEST(PhysicsWorld, ClosedGripperHoldsTheBoltAgainstGravityForTwoSeconds) {
  WorldSpec spec;
  spec.robot = &Iiwa();
  spec.geometry = &WorldIiwaGeometry();
  spec.gripper = GripperAtFlange();
  const Eigen::VectorXd q0 = ScrewStart();
  const Eigen::Isometry3d X_WT = ForwardKinematics(Iiwa(), q0) * TcpInFlange(spec.gripper->part);
  spec.bolt = BoltInHole();
  spec.bolt->free = true;
  // The plate under the tool so that the resting head's centre is 2.5 mm below the pads' centre (the
  // pads then end 0.5 mm above the plate): hole z = -tool z, head centre k/2 = 2 mm above the plate.
  Eigen::Isometry3d X_WH = X_WT * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  X_WH.translation() -= X_WH.linear().col(2) * (0.002 + 0.0025);
  spec.bolt->X_WH = X_WH;
  auto world = BuildOrFail(spec);
  ASSERT_TRUE(world);
  world->ResetRobot(q0, 0.0);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(7);
  world->CommandGripper(GripperCommand::kOpen);
  for (int i = 0; i < 500; ++i) {  // the bolt falls onto the plate
    world->SetJointTargets(q0, zero);
    world->Step();
  }
  world->CommandGripper(GripperCommand::kClose);
  for (int i = 0; i < 1000; ++i) {
    world->SetJointTargets(q0, zero);
    world->Step();
  }
  auto along_tool = [&] { return (world->BoltFrame().translation() - world->ToolFrame().translation()).dot(
                              world->ToolFrame().linear().col(2)); };
  const double held0 = along_tool();
  // Lift the tool 20 mm in 1 s, then hold for 2 s.
  Eigen::Isometry3d X_up = ForwardKinematics(Iiwa(), q0);
  X_up.translation().z() += 0.02;
  const Eigen::VectorXd q_up = WorldSolvePose(X_up, q0);
  for (int i = 1; i <= 3000; ++i) {
    const double u = std::min(1.0, i / 1000.0);
    world->SetJointTargets(q0 + u * (q_up - q0), i <= 1000 ? Eigen::VectorXd(q_up - q0) : zero);
    world->Step();
  }
  const double lifted = (world->BoltFrame().translation() - X_WH.translation()).dot(X_WH.linear().col(2));
  EXPECT_GT(lifted, 0.018) << "the bolt left the plate with the gripper";
  EXPECT_LT(std::abs(along_tool() - held0), 5e-4) << "slid in the pads";
  std::printf("bolt lifted %.6f m, slid %.3e m in the pads\n", lifted, along_tool() - held0);
}

TEST(PhysicsWorld, RobotTracksAJointTrajectoryWithinOneCentiradian) {
  WorldSpec spec;
  spec.robot = &Iiwa();
  spec.geometry = &WorldIiwaGeometry();
  spec.gripper = GripperAtFlange();
  auto world = BuildOrFail(spec);
  ASSERT_TRUE(world);
  // Every joint swings 0.3 rad about the screw start (joint 7 at 0, away from its limit) with a 4 s
  // period (at most 0.47 rad/s, within every joint's limit), gripper attached; the stated bound is 0.01 rad.
  Eigen::VectorXd q0 = ScrewStart();
  q0[6] = 0.0;
  world->ResetRobot(q0, 0.0);
  double worst = 0.0;
  const double w = 2.0 * M_PI / 4.0;
  for (int i = 1; i <= 4000; ++i) {
    const double t = i * 1e-3;
    const Eigen::VectorXd q = q0 + Eigen::VectorXd::Constant(7, 0.3 * std::sin(w * t));
    world->SetJointTargets(q, Eigen::VectorXd::Constant(7, 0.3 * w * std::cos(w * t)));
    world->Step();
    worst = std::max(worst, (world->joint_positions() - q).cwiseAbs().maxCoeff());
  }
  std::printf("max tracking error %.3e rad\n", worst);
  EXPECT_LT(worst, 0.01);
}

TEST(PhysicsWorld, BadSettingsAndPartsAreErrorsNamingTheField) {
  WorldSpec spec = BoltOnlySpec(0.05);
  spec.settings.time_step_s = 0.01;
  auto built = PhysicsWorld::Build(spec);
  EXPECT_EQ(built.status, BuildStatus::kInvalidSettings);
  EXPECT_NE(built.message.find("time_step_s"), std::string::npos) << built.message;
  spec.settings = PhysicsSettings{};
  spec.gripper = GripperAtFlange();
  // A bolt head wider than the open gripper.
  for (auto& c : spec.bolt->part.links[2].collisions) {
    if (c.kind == PartCollision::Kind::kCylinder && c.dimensions_m.x() > 0.004) c.dimensions_m.x() = 0.05;
  }
  built = PhysicsWorld::Build(spec);
  EXPECT_EQ(built.status, BuildStatus::kInvalidPart);
  EXPECT_NE(built.message.find("too narrow for the bolt head"), std::string::npos) << built.message;
  spec.bolt = BoltInHole();
  spec.gripper->grip_force_n = 500.0;
  built = PhysicsWorld::Build(spec);
  EXPECT_NE(built.message.find("grip_force_n"), std::string::npos) << built.message;
}

}  // namespace
}  // namespace srsplan::physics
