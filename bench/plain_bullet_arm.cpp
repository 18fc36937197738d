// The plain Bullet reference of the physics benchmark: Bullet types stay in this file.
#include "bench/plain_bullet_arm.h"

#include <memory>

#include <time.h>

#include <btBulletCollisionCommon.h>
#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "ik/kinematics.h"

namespace srsplan::bench {
namespace {

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

btVector3 Bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
btQuaternion BtQuat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}
btTransform Bt(const Eigen::Isometry3d& X) { return btTransform(BtQuat(X.linear()), Bt(X.translation())); }

// Everything the world owns, removed from it before it goes.
struct World {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;

  ~World() {
    for (auto& c : constraints) world.removeMultiBodyConstraint(c.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    if (body) world.removeMultiBody(body.get());
  }

  template <typename C>
  C* Add(std::unique_ptr<C> c) {
    C* raw = c.get();
    world.addMultiBodyConstraint(raw);
    constraints.push_back(std::move(c));
    return raw;
  }

  // A compound collider of `parts` (shape, pose in the link's joint frame) on link `link`, whose Bullet
  // frame sits at the centre of mass p_JC with the joint frame's axes.
  void Collider(int link, const std::vector<std::pair<btCollisionShape*, Eigen::Isometry3d>>& parts,
                const Eigen::Vector3d& p_JC) {
    auto compound = std::make_unique<btCompoundShape>();
    for (const auto& [shape, X_JS] : parts) {
      Eigen::Isometry3d X_CS = X_JS;
      X_CS.translation() -= p_JC;
      compound->addChildShape(Bt(X_CS), shape);
    }
    auto col = std::make_unique<btMultiBodyLinkCollider>(body.get(), link);
    col->setCollisionShape(compound.get());
    shapes.push_back(std::move(compound));
    world.addCollisionObject(col.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    if (link < 0) {
      body->setBaseCollider(col.get());
    } else {
      body->getLink(link).m_collider = col.get();
    }
    colliders.push_back(std::move(col));
  }

  btCollisionShape* Own(std::unique_ptr<btCollisionShape> s) {
    shapes.push_back(std::move(s));
    return shapes.back().get();
  }
};

}  // namespace

PlainBulletRun RunPlainBulletArm(const RobotModel& model, const RobotGeometry& geometry, const physics::PartModel& gripper,
                                 const std::vector<Eigen::VectorXd>& q, int steps_per_point, double time_step_s,
                                 int iterations) {
  World w;
  w.world.setGravity(btVector3(0, 0, -9.81));
  w.world.getSolverInfo().m_numIterations = iterations;
  const int n = model.num_joints();
  std::vector<int> fingers;
  for (std::size_t i = 1; i < gripper.links.size(); ++i) {
    if (gripper.links[i].joint == physics::PartJointKind::kPrismatic) fingers.push_back(static_cast<int>(i));
  }
  w.body = std::make_unique<btMultiBody>(n + 1 + static_cast<int>(fingers.size()), 0.0, btVector3(0, 0, 0), true, false);
  w.body->setBaseWorldTransform(btTransform::getIdentity());
  auto diag = [](const BodyInertia& b) { return Bt(b.I_C.diagonal()); };
  Eigen::Vector3d parent_com = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const BodyInertia& b = model.inertias()[static_cast<std::size_t>(i + 1)];
    const Joint& j = model.joint(i);
    w.body->setupRevolute(i, b.mass_kg, diag(b), i - 1, BtQuat(j.X_PJ.linear().transpose()), Bt(j.axis),
                          Bt(j.X_PJ.translation() - parent_com), Bt(b.p_BC), true);
    parent_com = b.p_BC;
  }
  const Eigen::Isometry3d X_NG = model.X_NT();
  const BodyInertia& palm = gripper.links[0].inertia;
  w.body->setupFixed(n, palm.mass_kg, diag(palm), n - 1, BtQuat(X_NG.linear().transpose()),
                     Bt(X_NG.translation() - parent_com), Bt(palm.p_BC), true);
  for (std::size_t k = 0; k < fingers.size(); ++k) {
    const physics::PartLink& f = gripper.links[static_cast<std::size_t>(fingers[k])];
    w.body->setupPrismatic(n + 1 + static_cast<int>(k), f.inertia.mass_kg, diag(f.inertia), n,
                           BtQuat(f.X_PL.linear().transpose()), Bt(f.axis), Bt(f.X_PL.translation() - palm.p_BC),
                           Bt(f.inertia.p_BC), true);
  }
  w.body->finalizeMultiDof();
  w.body->setHasSelfCollision(false);  // neighbouring links' colliders overlap at their joints
  w.world.addMultiBody(w.body.get());

  // Colliders: the scene's capsules on the arm, the part's boxes on the gripper.
  for (int body = 0; body <= n; ++body) {
    const int li = geometry.LinkOfBody(body);
    std::vector<std::pair<btCollisionShape*, Eigen::Isometry3d>> parts;
    if (li >= 0) {
      const Capsule& c = geometry.link(li).capsule;
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() = 0.5 * (c.a_m + c.b_m);
      const Eigen::Vector3d d = c.b_m - c.a_m;
      if (d.norm() > 1e-9) X.linear() = RotationBetween(Eigen::Vector3d::UnitZ(), d);
      parts.push_back({w.Own(std::make_unique<btCapsuleShapeZ>(c.radius_m, d.norm())), X});
    } else {
      parts.push_back({w.Own(std::make_unique<btSphereShape>(1e-3)), Eigen::Isometry3d::Identity()});
    }
    const Eigen::Vector3d com = body == 0 ? Eigen::Vector3d::Zero() : model.inertias()[static_cast<std::size_t>(body)].p_BC;
    w.Collider(body - 1, parts, com);
  }
  auto boxes = [&](const physics::PartLink& link) {
    std::vector<std::pair<btCollisionShape*, Eigen::Isometry3d>> parts;
    for (const auto& c : link.collisions) {
      if (c.kind == physics::PartCollision::Kind::kBox) {
        parts.push_back({w.Own(std::make_unique<btBoxShape>(Bt(c.dimensions_m / 2.0))), c.X_LS});
      }
    }
    if (parts.empty()) parts.push_back({w.Own(std::make_unique<btSphereShape>(1e-3)), Eigen::Isometry3d::Identity()});
    return parts;
  };
  w.Collider(n, boxes(gripper.links[0]), palm.p_BC);
  for (std::size_t k = 0; k < fingers.size(); ++k) {
    const physics::PartLink& f = gripper.links[static_cast<std::size_t>(fingers[k])];
    w.Collider(n + 1 + static_cast<int>(k), boxes(f), f.inertia.p_BC);
  }

  // Limits, motors, the fingers' gear.
  std::vector<btMultiBodyJointMotor*> motors;
  for (int i = 0; i < n; ++i) {
    const Joint& j = model.joint(i);
    w.Add(std::make_unique<btMultiBodyJointLimitConstraint>(w.body.get(), i, j.lower_rad, j.upper_rad));
    motors.push_back(w.Add(std::make_unique<btMultiBodyJointMotor>(w.body.get(), i, 0.0, j.effort_nm * time_step_s)));
  }
  for (std::size_t k = 0; k < fingers.size(); ++k) {
    const physics::PartLink& f = gripper.links[static_cast<std::size_t>(fingers[k])];
    const int link = n + 1 + static_cast<int>(k);
    w.Add(std::make_unique<btMultiBodyJointLimitConstraint>(w.body.get(), link, f.lower, f.upper));
    w.Add(std::make_unique<btMultiBodyJointMotor>(w.body.get(), link, 0.0, 40.0 * time_step_s));
  }
  if (fingers.size() == 2) {
    auto gear = std::make_unique<btMultiBodyGearConstraint>(w.body.get(), n + 1, w.body.get(), n + 2, btVector3(0, 0, 0),
                                                            btVector3(0, 0, 0), btMatrix3x3::getIdentity(),
                                                            btMatrix3x3::getIdentity());
    gear->setGearRatio(-gripper.links[static_cast<std::size_t>(fingers[1])].mimic_multiplier);
    gear->setErp(0.2);
    gear->setMaxAppliedImpulse(1e4);
    w.Add(std::move(gear));
  }
  for (int i = 0; i < n; ++i) w.body->setJointPos(i, q.front()[i]);

  PlainBulletRun out;
  double cpu = 0.0;
  for (std::size_t p = 0; p + 1 < q.size(); ++p) {
    const Eigen::VectorXd qd = (q[p + 1] - q[p]) / (steps_per_point * time_step_s);
    for (int s = 1; s <= steps_per_point; ++s) {
      const Eigen::VectorXd ref = q[p] + (static_cast<double>(s) / steps_per_point) * (q[p + 1] - q[p]);
      for (int i = 0; i < n; ++i) {
        motors[static_cast<std::size_t>(i)]->setPositionTarget(ref[i], 0.2);
        motors[static_cast<std::size_t>(i)]->setVelocityTarget(qd[i], 1.0);
      }
      const double start = ThreadCpuSeconds();
      w.world.stepSimulation(time_step_s, 0, time_step_s);
      cpu += ThreadCpuSeconds() - start;
      ++out.steps;
      for (int i = 0; i < n; ++i) {
        out.max_tracking_error_rad = std::max(out.max_tracking_error_rad, std::abs(w.body->getJointPos(i) - ref[i]));
      }
    }
  }
  out.us_per_step = out.steps > 0 ? 1e6 * cpu / out.steps : 0.0;
  return out;
}

}  // namespace srsplan::bench
