// The Bullet adapter: every Bullet type stays in this file.
#include "scene/physics/physics_world.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <btBulletCollisionCommon.h>
#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBodyMLCPConstraintSolver.h>
#include <BulletDynamics/MLCPSolvers/btDantzigSolver.h>

#include "ik/kinematics.h"

namespace srsplan::physics {

const char* to_string(SolverKind kind) {
  switch (kind) {
    case SolverKind::kSequentialImpulse: return "sequential_impulse";
    case SolverKind::kMlcpDantzig: return "mlcp_dantzig";
  }
  return "?";
}

std::optional<SolverKind> ParseSolverKind(const std::string& name) {
  for (SolverKind k : {SolverKind::kSequentialImpulse, SolverKind::kMlcpDantzig}) {
    if (name == to_string(k)) return k;
  }
  return std::nullopt;
}

const char* to_string(LinkCollider kind) {
  return kind == LinkCollider::kCapsule ? "capsule" : "convex_hull";
}

std::optional<LinkCollider> ParseLinkCollider(const std::string& name) {
  for (LinkCollider k : {LinkCollider::kCapsule, LinkCollider::kConvexHull}) {
    if (name == to_string(k)) return k;
  }
  return std::nullopt;
}

const char* to_string(BuildStatus status) {
  switch (status) {
    case BuildStatus::kOk: return "ok";
    case BuildStatus::kInvalidSettings: return "invalid_settings";
    case BuildStatus::kMissingInertia: return "missing_inertia";
    case BuildStatus::kInvalidPart: return "invalid_part";
  }
  return "?";
}

namespace {

// The head bears on the plate when the helix puts the slide within this of the seat (m).
constexpr double kSeatTolerance_m = 1e-12;

// The closing fingers' momentum at the head, as a fraction of the motor's impulse per step, and the
// time constant of their slow-down before it (s).
constexpr double kTouchImpulseFraction = 0.1;
constexpr double kFingerBrakeTime_s = 0.02;

// Impulse bound of the gear constraints (N s or N m s per step): never reached, the coupling is rigid.
constexpr double kGearMaxImpulse = 1e4;

// Collision groups (bits above Bullet's predefined filters).
constexpr int kGroupArm = 1 << 6;
constexpr int kGroupGripper = 1 << 7;
constexpr int kGroupBolt = 1 << 8;
constexpr int kGroupPlate = 1 << 9;
constexpr int kGroupObstacle = 1 << 10;
constexpr int kGroupNone = 1 << 11;

enum class Category { kArm, kGripper, kFinger, kBolt, kCarrier, kPlate, kObstacle };

struct ColliderInfo {
  Category category;
  std::string name;
  // Which finger (0, 1) for a finger's collider, else -1.
  int finger{-1};
};

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

btQuaternion ToBtQuat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

btTransform ToBt(const Eigen::Isometry3d& X) {
  return btTransform(ToBtQuat(X.linear()), ToBt(X.translation()));
}

Eigen::Isometry3d FromBt(const btTransform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btMatrix3x3& R = X.getBasis();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = R[r][c];
  }
  out.translation() = Eigen::Vector3d(X.getOrigin().x(), X.getOrigin().y(), X.getOrigin().z());
  return out;
}

// A body's principal frame C in its joint frame J and its principal moments: Bullet's links carry a
// diagonal inertia in a frame at the centre of mass.
struct Principal {
  double mass{0.0};
  Eigen::Isometry3d X_JC{Eigen::Isometry3d::Identity()};
  Eigen::Vector3d moments{Eigen::Vector3d::Zero()};
};

Principal PrincipalFrame(const BodyInertia& inertia) {
  Principal p;
  p.mass = inertia.mass_kg;
  p.X_JC.translation() = inertia.p_BC;
  const Eigen::Matrix3d& I = inertia.I_C;
  const double off = std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2));
  if (off <= 1e-15 * std::max(I.trace(), 1e-300)) {
    p.moments = I.diagonal();
    return p;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  Eigen::Matrix3d R = eig.eigenvectors();
  if (R.determinant() < 0.0) R.col(2) = -R.col(2);
  p.X_JC.linear() = R;
  p.moments = eig.eigenvalues();
  return p;
}

// The bolt head's diameter: its widest cylinder (and that cylinder's centre in the link frame).
double WidestCylinderDiameter(const PartLink& link, Eigen::Vector3d* center) {
  double best = 0.0;
  for (const auto& c : link.collisions) {
    if (c.kind == PartCollision::Kind::kCylinder && 2.0 * c.dimensions_m.x() > best) {
      best = 2.0 * c.dimensions_m.x();
      if (center) *center = c.X_LS.translation();
    }
  }
  return best;
}

enum class LinkJoint { kFixed, kPrismatic, kRevolute };

// Sets up link `i` of `mb`: its joint frame J at X_PcJ in the parent's link (principal) frame at q = 0,
// the joint axis in J, the body's principal frame. Bullet's rotParentToThis maps parent coordinates
// to this link's (R_C,Pc), the axis is given in this link's frame, the offsets parent-COM-to-pivot in
// the parent's frame and pivot-to-COM in this frame.
void SetupLink(btMultiBody* mb, int i, int parent, const Eigen::Isometry3d& X_PcJ, LinkJoint joint,
               const Eigen::Vector3d& axis_J, const Principal& p) {
  const Eigen::Matrix3d R_CJ = p.X_JC.linear().transpose();
  const btQuaternion rot = ToBtQuat(R_CJ * X_PcJ.linear().transpose());
  const btVector3 axis = ToBt(R_CJ * axis_J);
  const btVector3 parent_to_pivot = ToBt(X_PcJ.translation());
  const btVector3 pivot_to_com = ToBt(R_CJ * p.X_JC.translation());
  const btVector3 moments = ToBt(p.moments);
  switch (joint) {
    case LinkJoint::kFixed:
      mb->setupFixed(i, p.mass, moments, parent, rot, parent_to_pivot, pivot_to_com);
      break;
    case LinkJoint::kPrismatic:
      mb->setupPrismatic(i, p.mass, moments, parent, rot, axis, parent_to_pivot, pivot_to_com, true);
      break;
    case LinkJoint::kRevolute:
      mb->setupRevolute(i, p.mass, moments, parent, rot, axis, parent_to_pivot, pivot_to_com, true);
      break;
  }
}

// q_a + ratio q_b = 0 between two one-dof joints of one multibody, held by one row whose Jacobian is
// all in the multibody's own columns. Bullet's btMultiBodyGearConstraint splits the row into an A part
// and a B part; its MLCP solver assembles the row's diagonal without their cross term, so that every
// MLCP solve of a world with a gear failed and fell back to sequential impulse. Position error is
// corrected by `erp` times Bullet's m_erp per step, like the gear.
class JointCoupling final : public btMultiBodyConstraint {
 public:
  JointCoupling(btMultiBody* mb, int link_a, int link_b, double ratio, double erp)
      : btMultiBodyConstraint(mb, mb, link_a, link_b, 1, false, MULTIBODY_CONSTRAINT_GEAR), ratio_(ratio), erp_(erp) {}

  void finalizeMultiDof() override {
    allocateJacobiansMultiDof();
    jacobianA(0)[6 + m_bodyA->getLink(m_linkA).m_dofOffset] = 1.0;
    jacobianA(0)[6 + m_bodyA->getLink(m_linkB).m_dofOffset] = ratio_;
    m_numDofsFinalized = m_jacSizeBoth;
  }
  int getIslandIdA() const override { return m_bodyA->getLink(m_linkA).m_collider->getIslandTag(); }
  int getIslandIdB() const override { return m_bodyA->getLink(m_linkB).m_collider->getIslandTag(); }

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
    if (m_maxAppliedImpulse == 0.0) return;
    const double error = m_bodyA->getJointPos(m_linkA) + ratio_ * m_bodyA->getJointPos(m_linkB);
    btMultiBodySolverConstraint& row = rows.expandNonInitializing();
    const btVector3 zero(0, 0, 0);
    fillMultiBodyConstraint(row, data, jacobianA(0), jacobianB(0), zero, zero, zero, zero, erp_ * error, info,
                            -m_maxAppliedImpulse, m_maxAppliedImpulse);
    row.m_orgConstraint = this;
    row.m_orgDofIndex = 0;
    row.m_contactNormal1.setZero();
    row.m_contactNormal2.setZero();
    row.m_relpos1CrossNormal.setZero();
    row.m_relpos2CrossNormal.setZero();
  }
  void debugDraw(btIDebugDraw*) override {}

 private:
  double ratio_;
  double erp_;
};

}  // namespace

struct PhysicsWorld::Impl {
  WorldSpec spec;
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btDantzigSolver> dantzig;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  btMultiBodyMLCPConstraintSolver* mlcp{nullptr};
  std::unique_ptr<btMultiBodyDynamicsWorld> world;

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btTriangleMesh>> triangle_meshes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btRigidBody>> statics;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::unique_ptr<btMultiBody> robot;
  std::unique_ptr<btMultiBody> bolt;
  std::vector<ColliderInfo> infos;

  // Bullet's world frame S in the robot's base frame B: the hole frame when there is a bolt, so that the
  // hole's axis is Bullet's z. Bullet chooses the first friction direction of a contact with a normal
  // off z in the x-y plane (btPlaneSpace1): the pads' normals are normal to the axis, so the first
  // direction is the head's turning direction and the second its axis, and the MLCP's per-direction
  // bound is Coulomb's for the torque about the axis.
  Eigen::Isometry3d X_BS{Eigen::Isometry3d::Identity()};
  Eigen::Isometry3d X_SB{Eigen::Isometry3d::Identity()};
  // A Bullet transform (in S) in the base frame, and a base-frame pose or direction in S.
  Eigen::Isometry3d ToBase(const btTransform& X) const { return X_BS * FromBt(X); }
  btTransform ToS(const Eigen::Isometry3d& X_B) const { return ToBt(X_SB * X_B); }
  btVector3 DirToS(const Eigen::Vector3d& v_B) const { return ToBt(X_SB.linear() * v_B); }

  int n{0};
  // Principal frame of each robot multibody link (arm links 0..n-1, then palm and fingers).
  std::vector<Eigen::Isometry3d> robot_X_JC;
  std::vector<btMultiBodyJointMotor*> arm_motors;
  int palm_link{-1};
  std::array<int, 2> finger_links{-1, -1};
  std::array<btMultiBodyJointMotor*, 2> finger_motors{nullptr, nullptr};
  double finger_mass{0.0};
  // Whether each finger's pad pressed on the bolt on the last step.
  std::array<bool, 2> pad_touching{false, false};
  // Whether each finger pressed with the grip force itself (not its velocity motor) on this step.
  std::array<bool, 2> finger_force_control{false, false};
  // Finger position where the pads touch a centred bolt head (the closed limit without a bolt).
  double finger_touch{0.0};
  double finger_lower{0.0};
  double finger_upper{0.0};
  Eigen::Isometry3d X_GT_tcp{Eigen::Isometry3d::Identity()};
  GripperCommand gripper_command{GripperCommand::kOpen};

  std::array<Eigen::Isometry3d, 2> bolt_X_JC;
  // A free bolt's frame at its q = 0 pose.
  Eigen::Isometry3d bolt_X_WB0{Eigen::Isometry3d::Identity()};
  // The thread: slide = helix_k * turn above the seat (right-hand: both decrease going in).
  btMultiBodyConstraint* bolt_gear{nullptr};
  btMultiBodyJointMotor* thread_motor{nullptr};
  btMultiBodyJointMotor* seat_lock{nullptr};
  double helix_k{0.0};
  double seat_slide{0.0};
  // Joint-space masses of the slide (kg) and the turn (kg m^2), armature included.
  double slide_mass{0.0};
  double turn_inertia{0.0};
  bool seated{false};
  double pending_bolt_torque{0.0};
  double pending_bolt_force{0.0};
  Eigen::Vector3d pending_free_bolt_force{Eigen::Vector3d::Zero()};
  // Centre of the bolt's head (its widest cylinder) in the bolt link frame.
  Eigen::Vector3d bolt_head_B{Eigen::Vector3d::Zero()};
  Eigen::Isometry3d BoltFrameNow() const { return ToBase(bolt->getBaseWorldTransform()) * bolt_X_JC[1].inverse(); }
  double time{0.0};

  ~Impl() {
    if (!world) return;
    for (auto& c : constraints) world->removeMultiBodyConstraint(c.get());
    for (auto& body : statics) world->removeRigidBody(body.get());
    for (auto& c : colliders) world->removeCollisionObject(c.get());
    if (robot) world->removeMultiBody(robot.get());
    if (bolt) world->removeMultiBody(bolt.get());
  }

  btCollisionShape* Own(std::unique_ptr<btCollisionShape> shape) {
    shape->setMargin(spec.settings.collision_margin_m);
    shapes.push_back(std::move(shape));
    return shapes.back().get();
  }

  // Capsules keep their radius as Bullet's margin (their surface); spheres likewise.
  btCollisionShape* OwnRounded(std::unique_ptr<btCollisionShape> shape) {
    shapes.push_back(std::move(shape));
    return shapes.back().get();
  }

  btCollisionShape* PartShape(const PartCollision& c) {
    switch (c.kind) {
      case PartCollision::Kind::kBox:
        return Own(std::make_unique<btBoxShape>(ToBt(c.dimensions_m / 2.0)));
      case PartCollision::Kind::kCylinder: {
        const double r = c.dimensions_m.x();
        return Own(std::make_unique<btCylinderShapeZ>(btVector3(r, r, c.dimensions_m.y() / 2.0)));
      }
      case PartCollision::Kind::kSphere:
        return OwnRounded(std::make_unique<btSphereShape>(c.dimensions_m.x()));
    }
    return nullptr;
  }

  int AddInfo(Category category, const std::string& name, int finger = -1) {
    infos.push_back({category, name, finger});
    return static_cast<int>(infos.size()) - 1;
  }

  void AddCollider(btMultiBody* mb, int link, btCollisionShape* shape, const ColliderInfo& info, int group,
                   int mask) {
    auto col = std::make_unique<btMultiBodyLinkCollider>(mb, link);
    col->setCollisionShape(shape);
    col->setFriction(spec.settings.friction);
    col->setRestitution(spec.settings.restitution);
    col->setUserIndex(AddInfo(info.category, info.name, info.finger));
    world->addCollisionObject(col.get(), group, mask);
    if (link < 0) {
      mb->setBaseCollider(col.get());
    } else {
      mb->getLink(link).m_collider = col.get();
    }
    colliders.push_back(std::move(col));
  }

  // A compound of `parts` (each a shape and its pose in the link's joint frame J), expressed in the
  // link's principal frame C.
  btCollisionShape* Compound(const std::vector<std::pair<btCollisionShape*, Eigen::Isometry3d>>& parts,
                             const Eigen::Isometry3d& X_JC) {
    auto compound = std::make_unique<btCompoundShape>();
    for (const auto& [shape, X_JS] : parts) compound->addChildShape(ToBt(X_JC.inverse() * X_JS), shape);
    shapes.push_back(std::move(compound));
    return shapes.back().get();
  }

  // The arm body's collider from the scene's geometry (RobotGeometry), in the body frame.
  std::vector<std::pair<btCollisionShape*, Eigen::Isometry3d>> ArmShapes(int body) {
    std::vector<std::pair<btCollisionShape*, Eigen::Isometry3d>> out;
    const int li = spec.geometry->LinkOfBody(body);
    if (li < 0) return out;
    const LinkGeometry& g = spec.geometry->link(li);
    if (spec.settings.link_collider == LinkCollider::kCapsule) {
      const Eigen::Vector3d d = g.capsule.b_m - g.capsule.a_m;
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() = 0.5 * (g.capsule.a_m + g.capsule.b_m);
      if (d.norm() < 1e-9) {
        out.push_back({OwnRounded(std::make_unique<btSphereShape>(g.capsule.radius_m)), X});
      } else {
        X.linear() = RotationBetween(Eigen::Vector3d::UnitZ(), d);
        out.push_back({OwnRounded(std::make_unique<btCapsuleShapeZ>(g.capsule.radius_m, d.norm())), X});
      }
    } else {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const auto& v : g.hull.vertices) hull->addPoint(ToBt(v), false);
      hull->recalcLocalAabb();
      out.push_back({Own(std::move(hull)), Eigen::Isometry3d::Identity()});
    }
    return out;
  }

  // Links whose body has no geometry still get a collider (Bullet never solves a motor on a link
  // without one): a tiny sphere that collides with nothing.
  std::pair<btCollisionShape*, Eigen::Isometry3d> Placeholder() {
    return {OwnRounded(std::make_unique<btSphereShape>(1e-3)), Eigen::Isometry3d::Identity()};
  }

  void Configure(btMultiBody* mb) {
    mb->setMaxCoordinateVelocity(spec.settings.max_coordinate_velocity);
    mb->setHasSelfCollision(false);
    mb->setCanSleep(false);
    mb->setLinearDamping(0.0);
    mb->setAngularDamping(0.0);
  }

  btMultiBodyJointMotor* AddMotor(btMultiBody* mb, int link, double max_force) {
    auto motor = std::make_unique<btMultiBodyJointMotor>(mb, link, 0.0, max_force * spec.settings.time_step_s);
    btMultiBodyJointMotor* raw = motor.get();
    world->addMultiBodyConstraint(raw);
    constraints.push_back(std::move(motor));
    return raw;
  }

  void AddLimit(btMultiBody* mb, int link, double lower, double upper) {
    auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(mb, link, lower, upper);
    world->addMultiBodyConstraint(limit.get());
    constraints.push_back(std::move(limit));
  }

  btMultiBodyConstraint* AddGear(btMultiBody* mb, int link_a, int link_b, double ratio) {
    std::unique_ptr<btMultiBodyConstraint> gear;
    if (spec.settings.bullet_gear_constraint) {
      auto bullet = std::make_unique<btMultiBodyGearConstraint>(mb, link_a, mb, link_b, btVector3(0, 0, 0), btVector3(0, 0, 0),
                                                                btMatrix3x3::getIdentity(), btMatrix3x3::getIdentity());
      bullet->setGearRatio(ratio);
      bullet->setErp(spec.settings.gear_erp);
      gear = std::move(bullet);
    } else {
      gear = std::make_unique<JointCoupling>(mb, link_a, link_b, ratio, spec.settings.gear_erp);
    }
    gear->setMaxAppliedImpulse(kGearMaxImpulse);
    btMultiBodyConstraint* raw = gear.get();
    world->addMultiBodyConstraint(raw);
    constraints.push_back(std::move(gear));
    return raw;
  }

  void UpdateTransforms(btMultiBody* mb) {
    btAlignedObjectArray<btQuaternion> world_to_local;
    btAlignedObjectArray<btVector3> local_origin;
    mb->forwardKinematics(world_to_local, local_origin);
    mb->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
  }

  Eigen::Isometry3d LinkFrame(const btMultiBody* mb, int link, const Eigen::Isometry3d& X_JC) const {
    return ToBase(mb->getLinkCollider(link)->getWorldTransform()) * X_JC.inverse();
  }

  // The threaded bolt's state before a step: seat, thread friction, applied loads.
  void PrepareBolt(double dt);
  // After a step: the slide back on the helix (or on the seat).
  void ProjectBolt();
  void SetBoltJoints(double slide, double turn, double slide_vel, double turn_vel);

  std::string BuildRobot();
  std::string BuildBolt();
  std::string BuildFreeBolt();
  void BuildObstacles();
};

std::string PhysicsWorld::Impl::BuildRobot() {
  const RobotModel& model = *spec.robot;
  n = model.num_joints();
  const int num_gripper_links = spec.gripper ? 3 : 0;
  const double dt = spec.settings.time_step_s;
  robot = std::make_unique<btMultiBody>(n + num_gripper_links, 0.0, btVector3(0, 0, 0), true, false);
  robot->setBaseWorldTransform(ToS(Eigen::Isometry3d::Identity()));

  std::vector<Principal> principal;
  Eigen::Isometry3d X_prev_JC = Eigen::Isometry3d::Identity();  // the base frame is its own link frame
  for (int i = 0; i < n; ++i) {
    const Joint& joint = model.joint(i);
    const Principal p = PrincipalFrame(model.inertias()[static_cast<std::size_t>(i + 1)]);
    SetupLink(robot.get(), i, i - 1, X_prev_JC.inverse() * joint.X_PJ, LinkJoint::kRevolute, joint.axis, p);
    robot_X_JC.push_back(p.X_JC);
    principal.push_back(p);
    X_prev_JC = p.X_JC;
  }

  // Gripper: the palm fixed to the last body at X_JN,G = X_NT X_TG, fingers on prismatic joints.
  std::array<int, 2> finger_part{-1, -1};
  if (spec.gripper) {
    const PartModel& part = spec.gripper->part;
    const Principal palm = PrincipalFrame(part.links[0].inertia);
    palm_link = n;
    SetupLink(robot.get(), palm_link, n - 1, X_prev_JC.inverse() * model.X_NT() * spec.gripper->X_TG,
              LinkJoint::kFixed, Eigen::Vector3d::UnitZ(), palm);
    robot_X_JC.push_back(palm.X_JC);
    int k = 0;
    for (std::size_t li = 1; li < part.links.size(); ++li) {
      const PartLink& link = part.links[li];
      if (link.joint == PartJointKind::kFixed && link.name == spec.gripper->tcp_link) X_GT_tcp = link.X_PL;
      if (link.joint != PartJointKind::kPrismatic) continue;
      finger_part[static_cast<std::size_t>(k)] = static_cast<int>(li);
      const Principal pf = PrincipalFrame(link.inertia);
      finger_links[static_cast<std::size_t>(k)] = n + 1 + k;
      SetupLink(robot.get(), n + 1 + k, palm_link, palm.X_JC.inverse() * link.X_PL, LinkJoint::kPrismatic, link.axis,
                pf);
      robot_X_JC.push_back(pf.X_JC);
      ++k;
    }
  }
  robot->finalizeMultiDof();
  world->addMultiBody(robot.get());
  Configure(robot.get());

  const int arm_mask = kGroupObstacle | kGroupPlate | kGroupBolt;
  {
    auto base = ArmShapes(0);
    if (base.empty()) base.push_back(Placeholder());
    AddCollider(robot.get(), -1, Compound(base, Eigen::Isometry3d::Identity()),
                {Category::kArm, spec.geometry->body_names()[0]}, kGroupArm, arm_mask);
  }
  for (int i = 0; i < n; ++i) {
    auto parts = ArmShapes(i + 1);
    const bool placeholder = parts.empty();
    if (placeholder) parts.push_back(Placeholder());
    AddCollider(robot.get(), i, Compound(parts, robot_X_JC[static_cast<std::size_t>(i)]),
                {Category::kArm, spec.geometry->body_names()[static_cast<std::size_t>(i + 1)]},
                placeholder ? kGroupNone : kGroupArm, placeholder ? 0 : arm_mask);
    const Joint& joint = model.joint(i);
    if (joint.type == JointType::kRevolute) AddLimit(robot.get(), i, joint.lower_rad, joint.upper_rad);
    arm_motors.push_back(AddMotor(robot.get(), i, joint.effort_nm));
  }
  if (spec.gripper) {
    const PartModel& part = spec.gripper->part;
    auto part_shapes = [&](const PartLink& link) {
      std::vector<std::pair<btCollisionShape*, Eigen::Isometry3d>> out;
      for (const auto& c : link.collisions) out.push_back({PartShape(c), c.X_LS});
      if (out.empty()) out.push_back(Placeholder());
      return out;
    };
    AddCollider(robot.get(), palm_link, Compound(part_shapes(part.links[0]), robot_X_JC[static_cast<std::size_t>(n)]),
                {Category::kGripper, part.links[0].name}, kGroupGripper, arm_mask);
    for (int k = 0; k < 2; ++k) {
      const PartLink& link = part.links[static_cast<std::size_t>(finger_part[static_cast<std::size_t>(k)])];
      const int bl = finger_links[static_cast<std::size_t>(k)];
      AddCollider(robot.get(), bl, Compound(part_shapes(link), robot_X_JC[static_cast<std::size_t>(bl)]),
                  {Category::kFinger, link.name, k}, kGroupGripper, arm_mask);

      AddLimit(robot.get(), bl, link.lower, link.upper);
      finger_motors[static_cast<std::size_t>(k)] = AddMotor(robot.get(), bl, spec.gripper->grip_force_n);
      finger_mass += link.inertia.mass_kg;
    }
    const PartLink& second = part.links[static_cast<std::size_t>(finger_part[1])];
    AddGear(robot.get(), finger_links[0], finger_links[1], -second.mimic_multiplier);
    finger_lower = spec.gripper->open_position_m.value_or(part.links[static_cast<std::size_t>(finger_part[0])].lower);
    finger_upper = part.links[static_cast<std::size_t>(finger_part[0])].upper;
    finger_touch = finger_upper;
    if (spec.bolt && spec.bolt->part.links.size() >= 3) {
      const double opening = (part.links[static_cast<std::size_t>(finger_part[0])].X_PL.translation() -
                              part.links[static_cast<std::size_t>(finger_part[1])].X_PL.translation())
                                 .norm();
      finger_touch = 0.5 * (opening - WidestCylinderDiameter(spec.bolt->part.links[2], nullptr));
    }
  }
  (void)dt;
  return {};
}

std::string PhysicsWorld::Impl::BuildFreeBolt() {
  const BoltMount& mount = *spec.bolt;
  const PartModel& part = mount.part;
  // The plate: a static body at the hole frame.
  std::vector<std::pair<btCollisionShape*, Eigen::Isometry3d>> plate, body;
  for (const auto& c : part.links[0].collisions) plate.push_back({PartShape(c), c.X_LS});
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, Compound(plate, Eigen::Isometry3d::Identity()));
  info.m_startWorldTransform = ToS(mount.X_WH);
  info.m_friction = spec.settings.friction;
  info.m_restitution = spec.settings.restitution;
  auto plate_body = std::make_unique<btRigidBody>(info);
  plate_body->setUserIndex(AddInfo(Category::kPlate, part.links[0].name));
  world->addRigidBody(plate_body.get(), kGroupPlate, kGroupArm | kGroupGripper | kGroupBolt);
  statics.push_back(std::move(plate_body));
  // The bolt: a floating-base multibody without links, its base frame the principal frame.
  const PartLink& turn = part.links[2];
  const Principal pt = PrincipalFrame(turn.inertia);
  bolt = std::make_unique<btMultiBody>(0, pt.mass, ToBt(pt.moments), false, false);
  bolt_X_JC = {Eigen::Isometry3d::Identity(), pt.X_JC};
  bolt_X_WB0 = mount.X_WH * part.links[1].X_PL * turn.X_PL;
  WidestCylinderDiameter(turn, &bolt_head_B);
  bolt->setBaseWorldTransform(ToS(bolt_X_WB0 * pt.X_JC));
  bolt->finalizeMultiDof();
  world->addMultiBody(bolt.get());
  Configure(bolt.get());
  for (const auto& c : turn.collisions) body.push_back({PartShape(c), c.X_LS});
  AddCollider(bolt.get(), -1, Compound(body, pt.X_JC), {Category::kBolt, turn.name}, kGroupBolt,
              kGroupArm | kGroupGripper | kGroupObstacle | kGroupPlate);
  UpdateTransforms(bolt.get());
  return {};
}

std::string PhysicsWorld::Impl::BuildBolt() {
  const BoltMount& mount = *spec.bolt;
  if (mount.free) return BuildFreeBolt();
  const PartModel& part = mount.part;
  bolt = std::make_unique<btMultiBody>(2, 0.0, btVector3(0, 0, 0), true, false);
  bolt->setBaseWorldTransform(ToS(mount.X_WH));
  const PartLink& slide = part.links[1];
  const PartLink& turn = part.links[2];
  // Armature: weightless mass on the slide (its weight is cancelled in PrepareBolt), reflected inertia
  // about the turn axis (a rank-one term about the axis: for a link that only turns about it, exactly
  // the joint's armature).
  BodyInertia slide_inertia = slide.inertia;
  slide_inertia.mass_kg += mount.slide_armature_kg;
  BodyInertia turn_inertia_body = turn.inertia;
  turn_inertia_body.I_C += mount.turn_armature_kg_m2 * turn.axis * turn.axis.transpose();
  const Principal ps = PrincipalFrame(slide_inertia);
  const Principal pt = PrincipalFrame(turn_inertia_body);
  SetupLink(bolt.get(), 0, -1, slide.X_PL, LinkJoint::kPrismatic, slide.axis, ps);
  SetupLink(bolt.get(), 1, 0, ps.X_JC.inverse() * turn.X_PL, LinkJoint::kRevolute, turn.axis, pt);
  bolt_X_JC = {ps.X_JC, pt.X_JC};
  bolt->finalizeMultiDof();
  world->addMultiBody(bolt.get());
  Configure(bolt.get());

  std::vector<std::pair<btCollisionShape*, Eigen::Isometry3d>> plate, carrier, body;
  for (const auto& c : part.links[0].collisions) plate.push_back({PartShape(c), c.X_LS});
  for (const auto& c : slide.collisions) carrier.push_back({PartShape(c), c.X_LS});
  for (const auto& c : turn.collisions) body.push_back({PartShape(c), c.X_LS});
  if (carrier.empty()) carrier.push_back(Placeholder());
  AddCollider(bolt.get(), -1, Compound(plate, Eigen::Isometry3d::Identity()), {Category::kPlate, part.links[0].name},
              kGroupPlate, kGroupArm | kGroupGripper);
  AddCollider(bolt.get(), 0, Compound(carrier, ps.X_JC), {Category::kCarrier, slide.name}, kGroupNone, 0);
  AddCollider(bolt.get(), 1, Compound(body, pt.X_JC), {Category::kBolt, turn.name}, kGroupBolt,
              kGroupArm | kGroupGripper | kGroupObstacle);
  // The seat (the slide's lower limit) is kept by PrepareBolt/ProjectBolt; the upper limit (the bolt
  // unscrewed to the end of the thread) by Bullet.
  seat_slide = slide.lower;
  AddLimit(bolt.get(), 0, slide.lower - 1.0, slide.upper);
  // The helical joint: the gear enforces qdot_slide + ratio qdot_turn = 0, so ratio = -pitch / 2 pi
  // makes the slide advance by the pitch per turn (measured on Bullet 3.24, see issue 11).
  helix_k = mount.pitch_m / (2.0 * M_PI);
  bolt_gear = AddGear(bolt.get(), 0, 1, -helix_k);
  thread_motor = AddMotor(bolt.get(), 1, 0.0);
  seat_lock = AddMotor(bolt.get(), 0, 0.0);
  slide_mass = ps.mass + pt.mass;
  const Eigen::Vector3d c_perp = turn.inertia.p_BC - turn.inertia.p_BC.dot(turn.axis) * turn.axis;
  turn_inertia = turn.axis.dot(turn_inertia_body.I_C * turn.axis) + turn.inertia.mass_kg * c_perp.squaredNorm();
  UpdateTransforms(bolt.get());
  return {};
}

void PhysicsWorld::Impl::SetBoltJoints(double slide, double turn, double slide_vel, double turn_vel) {
  bolt->setJointPos(0, slide);
  bolt->setJointPos(1, turn);
  bolt->setJointVel(0, slide_vel);
  bolt->setJointVel(1, turn_vel);
  UpdateTransforms(bolt.get());
}

void PhysicsWorld::Impl::PrepareBolt(double dt) {
  const BoltMount& mount = *spec.bolt;
  const double turn = bolt->getJointPos(1);
  seated = helix_k * turn <= seat_slide + kSeatTolerance_m;
  const double bound = seated ? mount.seating_torque_nm : mount.friction_torque_nm;
  bolt_gear->setMaxAppliedImpulse(seated ? 0.0 : kGearMaxImpulse);
  seat_lock->setMaxAppliedImpulse(seated ? kGearMaxImpulse : 0.0);
  if (mount.thread_friction == ThreadFriction::kMotor) {
    thread_motor->setMaxAppliedImpulse(bound * dt);
  } else {
    thread_motor->setMaxAppliedImpulse(0.0);
    const double w = bolt->getJointVel(1);
    bolt->addJointTorque(1, -bound * std::clamp(w / mount.explicit_regularisation_rad_s, -1.0, 1.0));
  }
  if (mount.slide_armature_kg > 0.0) {
    // The armature has inertia, not weight.
    bolt->addLinkForce(0, -DirToS(spec.settings.gravity_m_s2) * mount.slide_armature_kg);
  }
  if (pending_bolt_torque != 0.0) bolt->addJointTorque(1, pending_bolt_torque);
  if (pending_bolt_force != 0.0) bolt->addJointTorque(0, pending_bolt_force);
}

void PhysicsWorld::Impl::ProjectBolt() {
  double s = bolt->getJointPos(0), t = bolt->getJointPos(1);
  double vs = bolt->getJointVel(0), vt = bolt->getJointVel(1);
  if (!spec.bolt->project_helix) return;
  if (!seated) {
    // The least change in kinetic-energy metric that puts (slide, turn) on slide = k turn: the impulse
    // of a rigid helix (the constraint's direction M^-1 J^T with J = [1, -k]).
    const double ws = 1.0 / slide_mass, wt = helix_k * helix_k / turn_inertia;
    const double e = s - helix_k * t, ev = vs - helix_k * vt;
    s -= e * ws / (ws + wt);
    t += e * (helix_k / turn_inertia) / (ws + wt);
    vs -= ev * ws / (ws + wt);
    vt += ev * (helix_k / turn_inertia) / (ws + wt);
  }
  if (helix_k * t <= seat_slide) {
    if (!seated) {
      // The head lands on the plate within this step: the turn stops where the helix meets the seat.
      t = seat_slide / helix_k;
      vt = 0.0;
    }
    s = seat_slide;
    vs = 0.0;
  } else if (seated) {
    s = helix_k * t;
    vs = helix_k * vt;
  }
  SetBoltJoints(s, t, vs, vt);
}

void PhysicsWorld::Impl::BuildObstacles() {
  for (const Obstacle& o : spec.obstacles) {
    btCollisionShape* shape = nullptr;
    switch (o.shape) {
      case ObstacleShape::kBox: shape = Own(std::make_unique<btBoxShape>(ToBt(o.size_m / 2.0))); break;
      case ObstacleShape::kSphere: shape = OwnRounded(std::make_unique<btSphereShape>(o.radius_m)); break;
      case ObstacleShape::kCylinder:
        shape = Own(std::make_unique<btCylinderShapeZ>(btVector3(o.radius_m, o.radius_m, o.length_m / 2.0)));
        break;
      case ObstacleShape::kCapsule:
        shape = OwnRounded(std::make_unique<btCapsuleShapeZ>(o.radius_m, o.length_m));
        break;
      case ObstacleShape::kPlane:
        shape = OwnRounded(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0));
        break;
      case ObstacleShape::kMesh: {
        auto mesh = std::make_unique<btTriangleMesh>();
        for (const auto& t : o.mesh.triangles) {
          mesh->addTriangle(ToBt(o.mesh.vertices[static_cast<std::size_t>(t[0])]),
                            ToBt(o.mesh.vertices[static_cast<std::size_t>(t[1])]),
                            ToBt(o.mesh.vertices[static_cast<std::size_t>(t[2])]));
        }
        shape = Own(std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true));
        triangle_meshes.push_back(std::move(mesh));
        break;
      }
    }
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
    info.m_startWorldTransform = ToS(o.X_BO);
    info.m_friction = spec.settings.friction;
    info.m_restitution = spec.settings.restitution;
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(AddInfo(Category::kObstacle, o.name));
    world->addRigidBody(body.get(), kGroupObstacle, kGroupArm | kGroupGripper | kGroupBolt);
    statics.push_back(std::move(body));
  }
}

namespace {

std::string ValidateSettings(const PhysicsSettings& s) {
  auto bad = [](const char* field, const std::string& expected, double got) {
    return std::string(field) + ": expected " + expected + ", got " + std::to_string(got);
  };
  if (!(s.time_step_s > 0.0) || !(s.time_step_s <= kMaxStableTimeStep_s)) {
    return bad("time_step_s", "a step in (0, " + std::to_string(kMaxStableTimeStep_s) + "] s (above it the gripped bolt is not stable)",
               s.time_step_s);
  }
  if (s.solver_iterations < 1) return bad("solver_iterations", "a positive count", s.solver_iterations);
  if (!(s.friction >= 0.0) || !std::isfinite(s.friction)) return bad("friction", "a non-negative number", s.friction);
  if (!(s.restitution >= 0.0 && s.restitution <= 1.0)) return bad("restitution", "a number in [0, 1]", s.restitution);
  if (!(s.collision_margin_m > 0.0 && s.collision_margin_m <= 1e-3)) {
    return bad("collision_margin_m", "a margin in (0, 0.001] m (smaller than the parts)", s.collision_margin_m);
  }
  if (!(s.max_coordinate_velocity > 0.0)) {
    return bad("max_coordinate_velocity", "a positive number", s.max_coordinate_velocity);
  }
  if (!(s.position_gain > 0.0 && s.position_gain <= 1.0)) return bad("position_gain", "a number in (0, 1]", s.position_gain);
  if (!(s.gear_erp >= 0.0 && s.gear_erp <= 1.0)) return bad("gear_erp", "a number in [0, 1]", s.gear_erp);
  if (!s.gravity_m_s2.allFinite()) return "gravity_m_s2: expected three finite numbers";
  if (!(s.residual_threshold >= 0.0)) return bad("residual_threshold", "a non-negative number", s.residual_threshold);
  return {};
}

std::string ValidateParts(const WorldSpec& spec) {
  if (spec.gripper) {
    const PartModel& g = spec.gripper->part;
    std::vector<const PartLink*> fingers;
    bool tcp = false;
    for (const auto& l : g.links) {
      if (l.joint == PartJointKind::kPrismatic) fingers.push_back(&l);
      if (l.joint == PartJointKind::kFixed && l.name == spec.gripper->tcp_link) tcp = true;
    }
    if (fingers.size() != 2 || fingers[0]->parent != 0 || fingers[1]->parent != 0) {
      return g.source + ": a gripper needs exactly two prismatic fingers on its root link";
    }
    if (fingers[1]->mimic_joint != fingers[0]->joint_name) {
      return g.source + ": joint '" + fingers[1]->joint_name + "': expected a <mimic> of '" + fingers[0]->joint_name + "'";
    }
    if (!tcp) return g.source + ": no fixed link '" + spec.gripper->tcp_link + "' (the tool centre point)";
    for (const PartLink* f : fingers) {
      if (!(f->inertia.mass_kg > 0.0)) return g.source + ": link '" + f->name + "': expected a positive mass";
      if (!(f->upper > f->lower)) return g.source + ": joint '" + f->joint_name + "': expected lower < upper";
    }
    if (!(g.links[0].inertia.mass_kg > 0.0)) return g.source + ": link '" + g.links[0].name + "': expected a positive mass";
    if (!(spec.gripper->grip_force_n > 0.0) || spec.gripper->grip_force_n > fingers[0]->effort) {
      return "grip_force_n: expected a force in (0, " + std::to_string(fingers[0]->effort) +
             "] N (the finger joint's effort), got " + std::to_string(spec.gripper->grip_force_n);
    }
    if (!(spec.gripper->finger_speed_m_s > 0.0) || spec.gripper->finger_speed_m_s > fingers[0]->velocity) {
      return "finger_speed_m_s: expected a speed in (0, " + std::to_string(fingers[0]->velocity) + "] m/s, got " +
             std::to_string(spec.gripper->finger_speed_m_s);
    }
    if (spec.bolt && spec.bolt->part.links.size() >= 3) {
      const double opening = (fingers[0]->X_PL.translation() - fingers[1]->X_PL.translation()).norm();
      const double head = WidestCylinderDiameter(spec.bolt->part.links[2], nullptr);
      if (!(head < opening)) {
        return "gripper_urdf: " + g.source + ": the open gripper (" + std::to_string(opening) +
               " m between the pads) is too narrow for the bolt head (" + std::to_string(head) + " m)";
      }
    }
  }
  if (spec.bolt) {
    const PartModel& b = spec.bolt->part;
    if (b.links.size() != 3 || b.links[1].joint != PartJointKind::kPrismatic || b.links[1].parent != 0 ||
        b.links[2].joint != PartJointKind::kRevolute || b.links[2].parent != 1 ||
        (b.links[1].axis - b.links[2].axis).norm() > 1e-9) {
      return b.source + ": a bolt needs the plate as its root, a prismatic link below it and a revolute link below "
                        "that, both about the same axis";
    }
    for (int i = 1; i <= 2; ++i) {
      if (!(b.links[static_cast<std::size_t>(i)].inertia.mass_kg > 0.0)) {
        return b.source + ": link '" + b.links[static_cast<std::size_t>(i)].name + "': expected a positive mass";
      }
    }
    if (WidestCylinderDiameter(b.links[2], nullptr) <= 0.0) {
      return b.source + ": link '" + b.links[2].name + "': expected a cylinder collision for the head";
    }
    if (!(spec.bolt->pitch_m > 0.0)) return "pitch_m: expected a positive pitch, got " + std::to_string(spec.bolt->pitch_m);
    if (!(spec.bolt->friction_torque_nm >= 0.0)) {
      return "thread_friction_torque_nm: expected a non-negative torque, got " + std::to_string(spec.bolt->friction_torque_nm);
    }
  }
  return {};
}

}  // namespace

PhysicsWorld::BuildResult PhysicsWorld::Build(const WorldSpec& spec) {
  BuildResult result;
  auto fail = [&](BuildStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    return std::move(result);
  };
  if (!spec.robot || !spec.geometry) return fail(BuildStatus::kInvalidSettings, "robot: no model or geometry given");
  if (std::string m = ValidateSettings(spec.settings); !m.empty()) return fail(BuildStatus::kInvalidSettings, m);
  const RobotModel& model = *spec.robot;
  if (static_cast<int>(model.inertias().size()) != model.num_joints() + 1) {
    return fail(BuildStatus::kMissingInertia, model.source_name() + ": the model carries no inertials");
  }
  for (int i = 0; i < model.num_joints(); ++i) {
    const Joint& j = model.joint(i);
    if (!(model.inertias()[static_cast<std::size_t>(i + 1)].mass_kg > 0.0)) {
      return fail(BuildStatus::kMissingInertia,
                  model.source_name() + ": link '" + j.child_link + "': expected an <inertial> with a positive mass");
    }
    if (!(j.effort_nm > 0.0)) {
      return fail(BuildStatus::kInvalidSettings,
                  model.source_name() + ": joint '" + j.name + "': expected a positive effort limit (the motor's bound)");
    }
  }
  if (std::string m = ValidateParts(spec); !m.empty()) return fail(BuildStatus::kInvalidPart, m);

  auto impl = std::make_unique<Impl>();
  impl->spec = spec;
  Impl& w = *impl;
  if (spec.bolt) {
    w.X_BS = spec.bolt->X_WH;
    w.X_SB = w.X_BS.inverse();
  }
  w.config = std::make_unique<btDefaultCollisionConfiguration>();
  w.dispatcher = std::make_unique<btCollisionDispatcher>(w.config.get());
  w.broadphase = std::make_unique<btDbvtBroadphase>();
  if (spec.settings.solver == SolverKind::kMlcpDantzig) {
    w.dantzig = std::make_unique<btDantzigSolver>();
    auto mlcp = std::make_unique<btMultiBodyMLCPConstraintSolver>(w.dantzig.get());
    w.mlcp = mlcp.get();
    w.solver = std::move(mlcp);
  } else {
    w.solver = std::make_unique<btMultiBodyConstraintSolver>();
  }
  w.world = std::make_unique<btMultiBodyDynamicsWorld>(w.dispatcher.get(), w.broadphase.get(), w.solver.get(),
                                                       w.config.get());
  w.world->setGravity(w.DirToS(spec.settings.gravity_m_s2));
  w.world->getSolverInfo().m_numIterations = spec.settings.solver_iterations;
  w.world->getSolverInfo().m_leastSquaresResidualThreshold = spec.settings.residual_threshold;
  btContactSolverInfo& info = w.world->getSolverInfo();
  if (spec.settings.articulated_warm_start) info.m_solverMode |= SOLVER_USE_ARTICULATED_WARMSTARTING;
  if (!spec.settings.cone_friction) info.m_solverMode &= ~SOLVER_USE_2_FRICTION_DIRECTIONS;
  info.m_globalCfm = spec.settings.global_cfm;
  info.m_numNonContactInnerIterations = spec.settings.non_contact_inner_iterations;
  info.m_splitImpulse = spec.settings.split_impulse ? 1 : 0;
  w.BuildRobot();
  if (spec.bolt) w.BuildBolt();

  w.BuildObstacles();
  result.world.reset(new PhysicsWorld(std::move(impl)));
  result.world->ResetRobot(Eigen::VectorXd::Zero(model.num_joints()));
  return result;
}

PhysicsWorld::PhysicsWorld(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PhysicsWorld::~PhysicsWorld() = default;

const PhysicsSettings& PhysicsWorld::settings() const { return impl_->spec.settings; }
double PhysicsWorld::time_s() const { return impl_->time; }

void PhysicsWorld::ResetRobot(const Eigen::VectorXd& q, double finger_m) {
  Impl& w = *impl_;
  for (int i = 0; i < w.n; ++i) {
    w.robot->setJointPos(i, q[i]);
    w.robot->setJointVel(i, 0.0);
  }
  for (int k = 0; k < 2; ++k) {
    if (w.finger_links[static_cast<std::size_t>(k)] < 0) continue;
    w.robot->setJointPos(w.finger_links[static_cast<std::size_t>(k)], finger_m);
    w.robot->setJointVel(w.finger_links[static_cast<std::size_t>(k)], 0.0);
  }
  SetJointTargets(q, Eigen::VectorXd::Zero(w.n));
  w.UpdateTransforms(w.robot.get());
}

void PhysicsWorld::SetJointTargets(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  Impl& w = *impl_;
  for (int i = 0; i < w.n; ++i) {
    w.arm_motors[static_cast<std::size_t>(i)]->setPositionTarget(q[i], w.spec.settings.position_gain);
    w.arm_motors[static_cast<std::size_t>(i)]->setVelocityTarget(qd[i], 1.0);
  }
}

Eigen::VectorXd PhysicsWorld::joint_positions() const {
  Eigen::VectorXd q(impl_->n);
  for (int i = 0; i < impl_->n; ++i) q[i] = impl_->robot->getJointPos(i);
  return q;
}

Eigen::VectorXd PhysicsWorld::joint_velocities() const {
  Eigen::VectorXd qd(impl_->n);
  for (int i = 0; i < impl_->n; ++i) qd[i] = impl_->robot->getJointVel(i);
  return qd;
}

std::vector<Eigen::Isometry3d> PhysicsWorld::BodyFrames() const {
  const Impl& w = *impl_;
  std::vector<Eigen::Isometry3d> out;
  out.push_back(w.ToBase(w.robot->getBaseWorldTransform()));
  for (int i = 0; i < w.n; ++i) out.push_back(w.LinkFrame(w.robot.get(), i, w.robot_X_JC[static_cast<std::size_t>(i)]));
  out.push_back(out.back() * w.spec.robot->X_NT());
  return out;
}

Eigen::Isometry3d PhysicsWorld::ToolFrame() const {
  const Impl& w = *impl_;
  if (w.palm_link < 0) return BodyFrames().back();
  return w.LinkFrame(w.robot.get(), w.palm_link, w.robot_X_JC[static_cast<std::size_t>(w.palm_link)]) * w.X_GT_tcp;
}

int PhysicsWorld::mlcp_fallbacks() const { return impl_->mlcp ? impl_->mlcp->getNumFallbacks() : 0; }

void PhysicsWorld::CommandGripper(GripperCommand command) { impl_->gripper_command = command; }

double PhysicsWorld::finger_position_m() const {
  return impl_->finger_links[0] < 0 ? 0.0 : impl_->robot->getJointPos(impl_->finger_links[0]);
}

double PhysicsWorld::finger_open_position_m() const { return impl_->finger_lower; }

bool PhysicsWorld::bolt_is_free() const { return impl_->spec.bolt && impl_->spec.bolt->free; }

double PhysicsWorld::bolt_slide_m() const {
  if (!impl_->bolt) return 0.0;
  if (bolt_is_free()) {
    const Eigen::Isometry3d X = BoltFrame();
    return (X.translation() - impl_->bolt_X_WB0.translation()).dot(impl_->spec.bolt->X_WH.linear().col(2));
  }
  return impl_->bolt->getJointPos(0);
}

double PhysicsWorld::bolt_turn_rad() const {
  return impl_->bolt && !bolt_is_free() ? impl_->bolt->getJointPos(1) : 0.0;
}

void PhysicsWorld::ApplyBoltTorque(double torque_nm) { impl_->pending_bolt_torque += torque_nm; }
void PhysicsWorld::ApplyBoltForce(double force_n) { impl_->pending_bolt_force += force_n; }

void PhysicsWorld::ApplyFreeBoltForce(const Eigen::Vector3d& force_n) { impl_->pending_free_bolt_force += force_n; }

void PhysicsWorld::ResetBolt(double turn_rad) {
  Impl& w = *impl_;
  if (!w.bolt || bolt_is_free()) return;
  w.SetBoltJoints(std::max(w.seat_slide, w.helix_k * turn_rad), turn_rad, 0.0, 0.0);
}

double PhysicsWorld::bolt_seat_slide_m() const { return impl_->seat_slide; }
bool PhysicsWorld::bolt_seated() const {
  return impl_->bolt && !bolt_is_free() &&
         impl_->helix_k * impl_->bolt->getJointPos(1) <= impl_->seat_slide + kSeatTolerance_m;
}

Eigen::Isometry3d PhysicsWorld::BoltFrame() const {
  const Impl& w = *impl_;
  if (!w.bolt) return Eigen::Isometry3d::Identity();
  if (bolt_is_free()) return w.ToBase(w.bolt->getBaseWorldTransform()) * w.bolt_X_JC[1].inverse();
  return w.LinkFrame(w.bolt.get(), 1, w.bolt_X_JC[1]);
}

StepContacts PhysicsWorld::Step() {
  Impl& w = *impl_;
  const double dt = w.spec.settings.time_step_s;
  if (w.finger_links[0] >= 0) {
    // Each finger runs at the commanded speed towards its closed (upper) or open (lower) limit, its
    // motor's force bounded by the grip force. Closing, the fingers slow down over the last millimetres
    // before the head (where a centred head is touched) to a touch speed whose momentum, m v, is a tenth
    // of the motor's impulse per step, so that the pads meet the head without a knock harder than the
    // grip force; a finger whose pad touched the head on the last step presses with the grip force itself
    // (force control: a velocity motor stalled on a rigid contact reaches its bound only if the solver's
    // iterations carry enough impulse, which at low speed they do not).
    const double grip = w.spec.gripper->grip_force_n;
    const double speed = w.spec.gripper->finger_speed_m_s;
    const double touch_speed = std::min(speed, kTouchImpulseFraction * grip * dt / w.finger_mass);
    const bool close = w.gripper_command == GripperCommand::kClose;
    const double target = close ? w.finger_upper : w.finger_lower;
    for (int k = 0; k < 2; ++k) {
      const std::size_t ks = static_cast<std::size_t>(k);
      const int link = w.finger_links[ks];
      const double q = w.robot->getJointPos(link);
      w.finger_force_control[ks] = close && w.pad_touching[ks];
      if (w.finger_force_control[ks]) {
        w.finger_motors[ks]->setMaxAppliedImpulse(0.0);
        w.robot->addJointTorque(link, grip);
        continue;
      }
      double v = std::clamp(w.spec.settings.position_gain * (target - q) / dt, -speed, speed);
      if (close) v = std::min(v, std::max(touch_speed, (w.finger_touch - q) / kFingerBrakeTime_s));
      w.finger_motors[ks]->setMaxAppliedImpulse(grip * dt);
      w.finger_motors[ks]->setVelocityTarget(v, 1.0);
    }
  }
  if (w.bolt && bolt_is_free()) {
    const Eigen::Vector3d z = w.spec.bolt->X_WH.linear().col(2);
    w.bolt->addBaseTorque(w.DirToS(z * w.pending_bolt_torque));
    w.bolt->addBaseForce(w.DirToS(z * w.pending_bolt_force + w.pending_free_bolt_force));
    // The side force acts at the head's centre, the grip point (its moment about the centre of mass).
    const Eigen::Vector3d r = w.BoltFrameNow().linear() * (w.bolt_head_B - w.bolt_X_JC[1].translation());
    w.bolt->addBaseTorque(w.DirToS(r.cross(w.pending_free_bolt_force)));
  } else if (w.bolt) {
    w.PrepareBolt(dt);
  }
  w.pending_bolt_torque = 0.0;
  w.pending_bolt_force = 0.0;
  w.pending_free_bolt_force.setZero();
  {
    btDispatcher* d = w.world->getDispatcher();
    for (int m = 0; m < d->getNumManifolds(); ++m) {
      btPersistentManifold* manifold = d->getManifoldByIndexInternal(m);
      if (w.spec.settings.fresh_contacts) manifold->clearManifold();
    }
  }
  w.world->stepSimulation(dt, 0, dt);
  if (w.bolt && !bolt_is_free()) w.ProjectBolt();
  w.time += dt;

  StepContacts out;
  btDispatcher* dispatcher = w.world->getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    if (manifold->getNumContacts() == 0) continue;
    const int ia = manifold->getBody0()->getUserIndex();
    const int ib = manifold->getBody1()->getUserIndex();
    if (ia < 0 || ib < 0) continue;
    const ColliderInfo* a = &w.infos[static_cast<std::size_t>(ia)];
    const ColliderInfo* b = &w.infos[static_cast<std::size_t>(ib)];
    double depth = 0.0;
    double impulse_sum = 0.0;
    double nearest = kFarGap_m;
    // The impulse the contact points apply to body 0 (Bullet applies the normal and friction impulses
    // to body 0 along the normal on body 1 and the friction directions, and their opposite to body 1).
    btVector3 impulse_on_0(0, 0, 0);
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      nearest = std::min(nearest, std::max(0.0, static_cast<double>(point.getDistance())));
      if (point.getDistance() >= 0.0 && point.getAppliedImpulse() <= 0.0) continue;
      depth = std::max(depth, -point.getDistance());
      impulse_sum += point.getAppliedImpulse();
      impulse_on_0 += point.m_normalWorldOnB * point.getAppliedImpulse() +
                      point.m_lateralFrictionDir1 * point.m_appliedImpulseLateral1 +
                      point.m_lateralFrictionDir2 * point.m_appliedImpulseLateral2;
      out.max_contact_force_n = std::max(out.max_contact_force_n, point.getAppliedImpulse() / dt);
    }
    const bool finger_is_0 = a->category == Category::kFinger;
    out.max_penetration_m = std::max(out.max_penetration_m, depth);
    if (b->category == Category::kFinger || b->category == Category::kObstacle) std::swap(a, b);
    if (a->category == Category::kFinger && b->category == Category::kBolt && a->finger >= 0) {
      const std::size_t fk = static_cast<std::size_t>(a->finger);
      out.pad_force_n[fk] += impulse_sum / dt;
      // The finger's closing direction: its prismatic joint's axis (q grows closing).
      const int link = w.finger_links[fk];
      const btVector3 closing = w.robot->localDirToWorld(link, w.robot->getLink(link).getAxisBottom(0));
      const btVector3 on_finger = finger_is_0 ? impulse_on_0 : -impulse_on_0;
      out.pad_axial_force_n[fk] += -on_finger.dot(closing) / dt;
      double& gap = out.pad_gap_m[static_cast<std::size_t>(a->finger)];
      gap = std::min(gap, impulse_sum > 0.0 ? 0.0 : nearest);
    }
    const bool robot_a = a->category == Category::kArm || a->category == Category::kGripper || a->category == Category::kFinger;
    const bool robot_b = b->category == Category::kArm || b->category == Category::kGripper || b->category == Category::kFinger;
    if ((robot_a && b->category == Category::kObstacle) || (robot_b && a->category == Category::kObstacle)) {
      const ColliderInfo* robot_side = robot_a ? a : b;
      const ColliderInfo* obstacle_side = robot_a ? b : a;
      if (depth > 0.0 || impulse_sum > 0.0) {
        out.robot_scene.push_back({robot_side->name, obstacle_side->name, depth, impulse_sum / dt});
      }
    }
  }
  if (w.finger_links[0] >= 0) {
    const double grip = w.spec.gripper->grip_force_n;
    double motors = 0.0;
    for (std::size_t k = 0; k < 2; ++k) {
      motors += w.finger_force_control[k] ? grip : std::abs(w.finger_motors[k]->getAppliedImpulse(0)) / dt;
    }
    out.grip_force_n = 0.5 * motors;
    out.pad_overload_n = std::max(0.0, std::max(out.pad_force_n[0], out.pad_force_n[1]) - grip);
  }
  for (std::size_t k = 0; k < 2; ++k) w.pad_touching[k] = out.pad_force_n[k] > 0.0;
  return out;
}

Eigen::Isometry3d HoleFrameUnderTool(const PartModel& bolt, const Eigen::Isometry3d& X_WT) {
  // Hole frame H: z = -z_T, x = x_T (a half turn about the tool's x axis), origin such that the head's
  // centre (in the bolt frame at q = 0: slide origin + bolt origin + cylinder centre) is at the tool.
  Eigen::Isometry3d X_WH = X_WT * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  Eigen::Vector3d head = Eigen::Vector3d::Zero();
  if (bolt.links.size() >= 3) {
    WidestCylinderDiameter(bolt.links[2], &head);
    const Eigen::Isometry3d X_HB = bolt.links[1].X_PL * bolt.links[2].X_PL;
    X_WH.translation() -= X_WH.linear() * (X_HB * head);
  }
  return X_WH;
}

}  // namespace srsplan::physics
