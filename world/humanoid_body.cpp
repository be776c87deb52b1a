#include "world/humanoid_body.h"

#include "world/world.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include <cmath>

namespace world {

namespace {

constexpr double kShapeMargin_m = 0.002;
// how much torque the coupling and limit rows may transmit
constexpr double kConstraintTorque_Nm = 400.0;
// a trunk faster than this has been shot out by the solver (bodies put inside each other)
constexpr double kRunawaySpeed_mps = 30.0;

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

btQuaternion bt_quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

Eigen::Isometry3d eig(const btTransform& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const btQuaternion q = t.getRotation();
  X.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  X.translation() = eig(t.getOrigin());
  return X;
}

btTransform bt(const Eigen::Isometry3d& X) {
  return btTransform(bt_quat(X.linear()), bt(X.translation()));
}

std::unique_ptr<btCollisionShape> make_shape(const robots::Shape& s) {
  std::unique_ptr<btConvexInternalShape> shape;
  switch (s.kind) {
    case robots::Shape::Kind::Box:
      shape = std::make_unique<btBoxShape>(bt(0.5 * s.size_m));
      break;
    case robots::Shape::Kind::Cylinder:
      shape = std::make_unique<btCylinderShapeZ>(btVector3(s.size_m.x(), s.size_m.x(), 0.5 * s.size_m.z()));
      break;
    case robots::Shape::Kind::Sphere:
      return std::make_unique<btSphereShape>(s.size_m.x());
  }
  shape->setMargin(kShapeMargin_m);
  return shape;
}

// A link's nearest ancestor that has collision shapes (walking through shapeless links).
int shaped_ancestor(const robots::RobotModel& m, int link) {
  int l = link;
  while (m.links()[l].parent_joint >= 0) {
    l = m.joints()[m.links()[l].parent_joint].parent_link;
    if (!m.links()[l].collision.empty()) return l;
  }
  return -1;
}

}  // namespace

HumanoidBody::HumanoidBody(std::shared_ptr<const robots::RobotModel> model, int index, int team, int player,
                           btMultiBodyDynamicsWorld* world, MaterialTable* materials, double step_s,
                           std::uint64_t seed)
    : model_(std::move(model)),
      index_(index),
      team_(team),
      player_(player),
      name_("team" + std::to_string(team + 1) + "_player" + std::to_string(player)),
      world_(world),
      commands_(model_->latency().joint_command_latency_us),
      joint_samples_(model_->latency().joint_sensor_latency_us),
      imu_(model_->imu(), model_->latency().imu_latency_us, robots::Random(seed, name_ + "/imu")) {
  const robots::RobotModel& m = *model_;
  const auto& links = m.links();
  const auto& joints = m.joints();
  left_foot_ = m.frames()[m.frame_index("l_sole")].link;
  right_foot_ = m.frames()[m.frame_index("r_sole")].link;
  X_TrunkImu_ = m.frames()[m.frame_index(m.imu().frame)].X_LinkFrame;
  if (m.frames()[m.frame_index(m.imu().frame)].link != 0)
    throw config::Error("robot '" + m.name() + "': the IMU frame must be on the root link");

  // armature (reflected rotor inertia) adds to the child link about its joint axis
  std::vector<double> armature(links.size(), 0.0);
  for (std::size_t a = 0; a < m.actuated_joints().size(); ++a)
    armature[joints[m.actuated_joints()[a]].child_link] = m.servos()[a].armature_kgm2;

  auto inertia_diag = [&](int link) {
    const robots::Link& l = links[link];
    const Eigen::Matrix3d& I = l.inertia_kgm2;
    if (std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2)) > 1e-12 * I.trace())
      throw config::Error("robot '" + m.name() + "': link '" + l.name +
                          "': inertia must be diagonal in the link frame for the Bullet model");
    Eigen::Vector3d d = I.diagonal();
    if (l.parent_joint >= 0) d += armature[link] * joints[l.parent_joint].axis.cwiseAbs2();
    return bt(d);
  };

  const int num_links = static_cast<int>(links.size()) - 1;
  body_ = std::make_unique<btMultiBody>(num_links, links[0].mass_kg, inertia_diag(0), false, false);
  for (int k = 1; k <= num_links; ++k) {
    const robots::Link& l = links[k];
    const robots::Joint& j = joints[l.parent_joint];
    const Eigen::Vector3d parent_com = links[j.parent_link].com_m;
    // Bullet wants the rotation taking parent-frame vectors into this frame at q = 0
    const btQuaternion rot_parent_to_this = bt_quat(j.X_ParentJoint.linear()).inverse();
    body_->setupRevolute(bullet_link(k), l.mass_kg, inertia_diag(k), bullet_link(j.parent_link), rot_parent_to_this,
                         bt(j.axis), bt(j.X_ParentJoint.translation() - parent_com), bt(l.com_m), true);
  }
  body_->finalizeMultiDof();
  body_->setLinearDamping(0.0);
  body_->setAngularDamping(0.0);
  body_->setCanSleep(false);
  body_->setHasSelfCollision(true);
  body_->setUseGyroTerm(true);
  body_->setMaxCoordinateVelocity(60.0);
  body_->setUserIndex(index_);
  body_->setUserPointer(this);
  world_->addMultiBody(body_.get());

  for (int k = 0; k <= num_links; ++k) {
    const robots::Link& l = links[k];
    if (l.collision.empty()) continue;
    auto compound = std::make_unique<btCompoundShape>(false, static_cast<int>(l.collision.size()));
    for (const auto& s : l.collision) {
      auto child = make_shape(s);
      Eigen::Isometry3d X_ComShape = s.X_LinkShape;
      X_ComShape.translation() -= l.com_m;
      compound->addChildShape(bt(X_ComShape), child.get());
      shapes_.push_back(std::move(child));
    }
    auto collider = std::make_unique<btMultiBodyLinkCollider>(body_.get(), bullet_link(k));
    collider->setCollisionShape(compound.get());
    shapes_.push_back(std::move(compound));
    const Material material = is_foot(k) ? Material::Foot : Material::Body;
    collider->setUserIndex(static_cast<int>(material));
    collider->setUserIndex2(index_);
    collider->setUserIndex3(k);
    collider->setUserPointer(materials);
    collider->setCollisionFlags(collider->getCollisionFlags() | btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
    collider->setActivationState(DISABLE_DEACTIVATION);
    collider->setFriction(1.0);
    collider->setRestitution(0.0);
    world_->addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    if (k == 0) body_->setBaseCollider(collider.get());
    else body_->getLink(bullet_link(k)).m_collider = collider.get();
    colliders_.push_back(std::move(collider));
  }

  constraints_ = std::make_unique<JointConstraints>(body_.get(), m, kConstraintTorque_Nm, step_s);
  world_->addMultiBodyConstraint(constraints_.get());

  servo_states_.assign(m.actuated_joints().size(), ServoState{});
  torque_Nm_.assign(m.actuated_joints().size(), 0.0);
}

HumanoidBody::~HumanoidBody() {
  world_->removeMultiBodyConstraint(constraints_.get());
  for (auto& c : colliders_) world_->removeCollisionObject(c.get());
  world_->removeMultiBody(body_.get());
}

bool allowed_self_collision(const robots::RobotModel& m, int link_a, int link_b) {
  if (link_a == link_b) return false;
  return shaped_ancestor(m, link_a) != link_b && shaped_ancestor(m, link_b) != link_a;
}

void HumanoidBody::set_state(const Eigen::Isometry3d& X_FieldTrunk, const std::vector<double>& q_actuated_rad,
                             robots::TimeUs now_us) {
  const robots::RobotModel& m = *model_;
  const std::vector<double> q = m.expand(q_actuated_rad);
  Eigen::Isometry3d X_FieldBaseCom = X_FieldTrunk;
  X_FieldBaseCom.translation() = X_FieldTrunk * m.links()[0].com_m;
  body_->setBaseWorldTransform(bt(X_FieldBaseCom));
  body_->setBaseVel(btVector3(0, 0, 0));
  body_->setBaseOmega(btVector3(0, 0, 0));
  for (std::size_t j = 0; j < m.joints().size(); ++j) {
    const int link = bullet_link(m.joints()[j].child_link);
    body_->setJointPos(link, q[j]);
    body_->setJointVel(link, 0.0);
  }
  update_link_transforms();
  body_->updateCollisionObjectWorldTransforms(scratch_world_to_local_, scratch_local_origin_);
  for (auto& c : colliders_) world_->updateSingleAabb(c.get());

  servo_states_.assign(m.actuated_joints().size(), ServoState{});
  active_request_.position_rad = q_actuated_rad;
  active_request_.stiffness.assign(q_actuated_rad.size(), 1.0);
  commands_.clear();
  joint_samples_.clear();
  pending_forces_.clear();
  com_m_ = compute_com();
  com_velocity_mps_.setZero();
  last_imu_velocity_mps_.setZero();
  imu_.restart();
  post_step(now_us, 0.0);
}

void HumanoidBody::command(robots::TimeUs now_us, const robots::JointRequest& request) {
  const std::size_t n = model_->actuated_joints().size();
  if (request.position_rad.size() != n || request.stiffness.size() != n)
    throw std::invalid_argument(name_ + ": joint request must have " + std::to_string(n) + " positions and stiffnesses");
  for (std::size_t a = 0; a < n; ++a)
    if (!std::isfinite(request.position_rad[a]) || !std::isfinite(request.stiffness[a]))
      throw std::invalid_argument(name_ + ": joint request with a non-finite value for joint '" +
                                  model_->joints()[model_->actuated_joints()[a]].name + "'");
  commands_.push(now_us, request);
}

void HumanoidBody::add_force(int link, const Eigen::Vector3d& force_N, const Eigen::Vector3d& point_link_m) {
  pending_forces_.push_back({link, force_N, point_link_m});
}

void HumanoidBody::pre_step(robots::TimeUs now_us, double dt_s) {
  if (const robots::JointRequest* arrived = commands_.latest(now_us)) active_request_ = *arrived;
  const robots::RobotModel& m = *model_;
  for (std::size_t a = 0; a < m.actuated_joints().size(); ++a) {
    const robots::Joint& joint = m.joints()[m.actuated_joints()[a]];
    const int link = bullet_link(joint.child_link);
    ServoInputs in;
    // the servo firmware clamps targets to the joint's range
    in.target_rad = std::clamp(active_request_.position_rad[a], joint.lower_rad, joint.upper_rad);
    in.stiffness = std::clamp(active_request_.stiffness[a], 0.0, 1.0);
    in.position_rad = body_->getJointPos(link);
    in.velocity_radps = body_->getJointVel(link);
    torque_Nm_[a] = servo_torque(m.servos()[a], in, dt_s, &servo_states_[a]);
    body_->addJointTorque(link, torque_Nm_[a]);
  }
  for (const auto& f : pending_forces_) {
    const Eigen::Isometry3d X_FieldLink = link_poses()[f.link];
    const Eigen::Vector3d p_field = X_FieldLink * f.point_link_m;
    const Eigen::Vector3d com_field = X_FieldLink * m.links()[f.link].com_m;
    const Eigen::Vector3d torque = (p_field - com_field).cross(f.force_N);
    if (f.link == 0) {
      body_->addBaseForce(bt(f.force_N));
      body_->addBaseTorque(bt(torque));
    } else {
      body_->addLinkForce(bullet_link(f.link), bt(f.force_N));
      body_->addLinkTorque(bullet_link(f.link), bt(torque));
    }
  }
  pending_forces_.clear();
}

Eigen::Vector3d HumanoidBody::imu_point_velocity() const {
  const Eigen::Isometry3d X_FieldTrunk = trunk_pose();
  const Eigen::Vector3d p_imu = X_FieldTrunk * X_TrunkImu_.translation();
  const Eigen::Vector3d p_com = eig(body_->getBasePos());
  return eig(body_->getBaseVel()) + eig(body_->getBaseOmega()).cross(p_imu - p_com);
}

void HumanoidBody::update_link_transforms() {
  body_->forwardKinematics(scratch_world_to_local_, scratch_local_origin_);
}

void HumanoidBody::post_step(robots::TimeUs now_us, double dt_s) {
  const robots::RobotModel& m = *model_;
  update_link_transforms();
  const btVector3 base = body_->getBasePos();
  if (!std::isfinite(base.x()) || !std::isfinite(base.y()) || !std::isfinite(base.z()) || base.length() > 1e3)
    throw PhysicsError("physics blow-up: " + name_ + " trunk at a non-finite or runaway position at t = " +
                       std::to_string(robots::to_seconds(now_us)) + " s");
  // no fall or kick moves a trunk this fast: interpenetrating bodies pushed apart do
  if (body_->getBaseVel().length() > kRunawaySpeed_mps)
    throw PhysicsError("physics blow-up: " + name_ + " trunk at " + std::to_string(body_->getBaseVel().length()) +
                       " m/s at t = " + std::to_string(robots::to_seconds(now_us)) + " s");

  robots::JointSensorData sample;
  sample.stamp_us = now_us;
  const std::size_t n = m.actuated_joints().size();
  sample.position_rad.resize(n);
  sample.velocity_radps.resize(n);
  sample.effort_Nm.resize(n);
  for (std::size_t a = 0; a < n; ++a) {
    const int link = bullet_link(m.joints()[m.actuated_joints()[a]].child_link);
    const double q = body_->getJointPos(link);
    const double qd = body_->getJointVel(link);
    if (!std::isfinite(q) || !std::isfinite(qd))
      throw PhysicsError("physics blow-up: " + name_ + " joint '" + m.joints()[m.actuated_joints()[a]].name +
                         "' non-finite at t = " + std::to_string(robots::to_seconds(now_us)) + " s");
    sample.position_rad[a] = encoder_reading(m.servos()[a], q);
    sample.velocity_radps[a] = qd;
    sample.effort_Nm[a] = torque_Nm_[a];
  }
  joint_samples_.push(now_us, std::move(sample));

  const Eigen::Vector3d com = compute_com();
  const Eigen::Vector3d v_imu = imu_point_velocity();
  if (dt_s > 0.0) {
    com_velocity_mps_ = (com - com_m_) / dt_s;
    const Eigen::Vector3d accel = (v_imu - last_imu_velocity_mps_) / dt_s;
    const Eigen::Matrix3d R_FieldImu = trunk_pose().linear() * X_TrunkImu_.linear();
    const Eigen::Vector3d specific_force = accel + Eigen::Vector3d(0, 0, -world_->getGravity().z());
    imu_.update(now_us, R_FieldImu.transpose() * eig(body_->getBaseOmega()), R_FieldImu.transpose() * specific_force);
  } else {
    // at rest after a placement: the sensor reads gravity only
    const Eigen::Matrix3d R_FieldImu = trunk_pose().linear() * X_TrunkImu_.linear();
    imu_.update(now_us, Eigen::Vector3d::Zero(), R_FieldImu.transpose() * Eigen::Vector3d(0, 0, -world_->getGravity().z()));
  }
  com_m_ = com;
  last_imu_velocity_mps_ = v_imu;
}

robots::JointSensorData HumanoidBody::joint_sensors(robots::TimeUs now_us) {
  if (const robots::JointSensorData* s = joint_samples_.latest(now_us)) return *s;
  // before the first sample has crossed the bus: the oldest one
  return robots::JointSensorData{};
}

std::optional<robots::ImuData> HumanoidBody::imu(robots::TimeUs now_us) {
  if (const robots::ImuData* s = imu_.read(now_us)) return *s;
  return std::nullopt;
}

Eigen::Isometry3d HumanoidBody::trunk_pose() const {
  Eigen::Isometry3d X = eig(body_->getBaseWorldTransform());
  X.translation() -= X.linear() * model_->links()[0].com_m;
  return X;
}

std::vector<Eigen::Isometry3d> HumanoidBody::link_poses() const {
  const auto& links = model_->links();
  std::vector<Eigen::Isometry3d> X(links.size());
  X[0] = trunk_pose();
  for (std::size_t k = 1; k < links.size(); ++k) {
    const btMultibodyLink& bl = body_->getLink(bullet_link(static_cast<int>(k)));
    // the cached transform is the link's CoM frame; move back to the joint frame
    Eigen::Isometry3d Xk = eig(bl.m_cachedWorldTransform);
    Xk.translation() -= Xk.linear() * links[k].com_m;
    X[k] = Xk;
  }
  return X;
}

std::vector<double> HumanoidBody::joint_positions() const {
  std::vector<double> q(model_->joints().size());
  for (std::size_t j = 0; j < q.size(); ++j) q[j] = body_->getJointPos(bullet_link(model_->joints()[j].child_link));
  return q;
}

Eigen::Vector3d HumanoidBody::compute_com() const {
  Eigen::Vector3d weighted = eig(body_->getBasePos()) * model_->links()[0].mass_kg;
  double mass = model_->links()[0].mass_kg;
  for (int k = 1; k < static_cast<int>(model_->links().size()); ++k) {
    const double mk = model_->links()[k].mass_kg;
    weighted += mk * eig(body_->getLink(bullet_link(k)).m_cachedWorldTransform.getOrigin());
    mass += mk;
  }
  return weighted / mass;
}

}  // namespace world
