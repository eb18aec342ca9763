#include "vehicle_sim/dynamics.h"

#include <stdexcept>

#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>

#include "common/terrain/bullet_heightfield.h"

namespace terrlab::vehicle {
namespace {

btVector3 to_bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d to_eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btMatrix3x3 to_bt(const Eigen::Matrix3d& R) {
  return {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)};
}
Eigen::Matrix3d to_eigen(const btMatrix3x3& m) {
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R(i, j) = m[i][j];
  }
  return R;
}

/// Contact closer than this counts as touching [m].
constexpr double kContactDistanceM = 0.005;

}  // namespace

Vector6d VehicleState::nu() const {
  Vector6d nu;
  nu << v_B_mps(), w_B_rps;
  return nu;
}

struct VehicleDynamics::Bullet {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  std::unique_ptr<btCapsuleShapeX> capsule;
  std::unique_ptr<btCompoundShape> hull;
  std::unique_ptr<btRigidBody> body;
  terrain::BulletHeightfield heights;
  std::unique_ptr<btHeightfieldTerrainShape> seabed_shape;
  std::unique_ptr<btRigidBody> seabed;

  ~Bullet() {
    if (seabed) world.removeRigidBody(seabed.get());
    if (body) world.removeRigidBody(body.get());
  }
};

VehicleDynamics::VehicleDynamics(const VehicleParams& params, std::shared_ptr<const terrain::Grid> seabed,
                                 OceanCurrent current, double dt_s)
    : model_(params), current_(std::move(current)), dt_s_(dt_s), bullet_(std::make_unique<Bullet>()) {
  if (!(dt_s > 0)) throw std::invalid_argument("VehicleDynamics: dt_s must be > 0");
  Bullet& b = *bullet_;
  b.world.setGravity(btVector3(0, 0, params.gravity_mps2));  // z down
  const double radius = 0.5 * params.hull.diameter_m;
  b.capsule = std::make_unique<btCapsuleShapeX>(radius, params.hull.length_m - 2 * radius);
  // The capsule is centred on CO; the body's origin is CG, so it sits at -r_g in the body.
  b.hull = std::make_unique<btCompoundShape>(false, 1);
  btTransform offset;
  offset.setIdentity();
  offset.setOrigin(to_bt(Eigen::Vector3d(-params.r_B_G_m)));
  b.hull->addChildShape(offset, b.capsule.get());
  const Eigen::Vector3d& I = params.inertia_G_kgm2;
  btRigidBody::btRigidBodyConstructionInfo info(params.mass_kg, nullptr, b.hull.get(), to_bt(I));
  info.m_friction = 0.6;
  info.m_restitution = 0.0;
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  b.body = std::make_unique<btRigidBody>(info);
  b.body->setActivationState(DISABLE_DEACTIVATION);
  b.body->setSleepingThresholds(0, 0);
  b.world.addRigidBody(b.body.get());
  if (seabed) {
    b.heights = terrain::build_bullet_heightfield(*seabed);
    b.seabed_shape = std::make_unique<btHeightfieldTerrainShape>(b.heights.width, b.heights.length,
                                                                 b.heights.heights.data(), b.heights.min_height,
                                                                 b.heights.max_height, 2, b.heights.flip_quad_edges);
    b.seabed_shape->setLocalScaling(btVector3(b.heights.scale_x, b.heights.scale_y, 1.0));
    btRigidBody::btRigidBodyConstructionInfo sinfo(0.0, nullptr, b.seabed_shape.get());
    sinfo.m_friction = 0.6;
    sinfo.m_restitution = 0.0;
    b.seabed = std::make_unique<btRigidBody>(sinfo);
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(b.heights.centre_ned[0], b.heights.centre_ned[1], b.heights.centre_ned[2]));
    b.seabed->setWorldTransform(t);
    b.world.addRigidBody(b.seabed.get());
  }
  reset(Eigen::Vector3d::Zero(), Euler{}, Vector6d::Zero());
}

VehicleDynamics::~VehicleDynamics() = default;

void VehicleDynamics::reset(const Eigen::Vector3d& p_N_m, const Euler& attitude, const Vector6d& nu) {
  const Eigen::Matrix3d R = R_N_B_from_euler(attitude);
  const Eigen::Vector3d& r_g = model_.params().r_B_G_m;
  const Eigen::Vector3d w_B = nu.tail<3>();
  // CG = CO + R r_g; v_G = v_CO + ω × r_g.
  const Eigen::Vector3d p_G = p_N_m + R * r_g;
  const Eigen::Vector3d v_G = R * (nu.head<3>() + w_B.cross(r_g));
  btTransform t;
  t.setBasis(to_bt(R));
  t.setOrigin(to_bt(p_G));
  btRigidBody& body = *bullet_->body;
  body.setCenterOfMassTransform(t);
  body.setLinearVelocity(to_bt(v_G));
  body.setAngularVelocity(to_bt(Eigen::Vector3d(R * w_B)));
  body.clearForces();
  nu_dot_.setZero();
  read_state(false);
  state_.a_N_mps2.setZero();
}

void VehicleDynamics::read_state(bool contact) {
  const btRigidBody& body = *bullet_->body;
  const btTransform& t = body.getCenterOfMassTransform();
  const Eigen::Matrix3d R = to_eigen(t.getBasis());
  const Eigen::Vector3d& r_g = model_.params().r_B_G_m;
  const Eigen::Vector3d w_N = to_eigen(body.getAngularVelocity());
  state_.R_N_B = R;
  state_.w_B_rps = R.transpose() * w_N;
  state_.p_N_m = to_eigen(t.getOrigin()) - R * r_g;
  state_.v_N_mps = to_eigen(body.getLinearVelocity()) - w_N.cross(R * r_g);
  state_.seabed_contact = contact;
}

void VehicleDynamics::step(const Actuators& act) {
  const VehicleState before = state_;
  const Eigen::Matrix3d& R = before.R_N_B;
  const Vector6d nu = before.nu();
  const Eigen::Vector3d w_B = before.w_B_rps;
  // Current in B and the rate of its body components: d/dt(Rᵀ v_c) = -ω × Rᵀ v_c + Rᵀ (dv_c/dz) ż.
  const double depth = before.p_N_m.z();
  const Eigen::Vector3d v_c_B = R.transpose() * current_.v_N_mps(depth);
  const Eigen::Vector3d vdot_c_B =
      -w_B.cross(v_c_B) + R.transpose() * (current_.dv_N_ddepth(depth) * before.v_N_mps.z());
  Vector6d nu_r = nu;
  nu_r.head<3>() -= v_c_B;

  const Vector6d tau_h = model_.hydro_wrench(nu_r, act);
  const Vector6d tau_b = model_.buoyancy_wrench(R);
  const Vector6d tau_w = model_.weight_wrench(R);
  nu_dot_ = model_.predict_acceleration(nu, tau_h + tau_b + tau_w, vdot_c_B);
  const Vector6d tau_A = model_.added_mass_wrench(nu_dot_, vdot_c_B);
  // Everything but the weight (Bullet's gravity), moved from CO to CG: M_G = M_O - r_g × F.
  const Vector6d tau = tau_h + tau_b + tau_A;
  const Eigen::Vector3d F_B = tau.head<3>();
  const Eigen::Vector3d M_G_B = tau.tail<3>() - model_.params().r_B_G_m.cross(F_B);
  btRigidBody& body = *bullet_->body;
  body.applyCentralForce(to_bt(Eigen::Vector3d(R * F_B)));
  body.applyTorque(to_bt(Eigen::Vector3d(R * M_G_B)));

  bullet_->world.stepSimulation(dt_s_, 0);

  bool contact = false;
  if (bullet_->seabed) {
    btDispatcher& d = *bullet_->world.getDispatcher();
    for (int i = 0; i < d.getNumManifolds() && !contact; ++i) {
      const btPersistentManifold* m = d.getManifoldByIndexInternal(i);
      for (int j = 0; j < m->getNumContacts(); ++j) {
        if (m->getContactPoint(j).getDistance() < kContactDistanceM) {
          contact = true;
          break;
        }
      }
    }
  }
  read_state(contact);
  state_.a_N_mps2 = (state_.v_N_mps - before.v_N_mps) / dt_s_;
}

}  // namespace terrlab::vehicle
