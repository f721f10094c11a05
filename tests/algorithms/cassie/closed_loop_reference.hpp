#pragma once
// Independent closed-loop references built only from MuJoCo on the generated models:
//  - close_loop_tarsus: the tarsus angle that closes the achilles loop, by bracketing + bisection
//    on the MuJoCo site distance (reduced 22-DOF model, sites achilles-ball / achilles-heel-point);
//  - mujoco_constrained_ankle_jacobian: J̄ and the tarsus rate per active rate from the
//    constrained SIMULATION model: the achilles rod's ball joint is oriented along the ball → heel
//    point direction (loop closed), then for each unit active rate the tarsus and ball rates are
//    solved from the connect constraint's Jacobian (mj_jac of both connect points), and the ankle
//    velocity is mj_jacSite(ankle) q̇.
// The pelvis is at the world origin with identity orientation, so world = pelvis frame.
#include <Eigen/Dense>
#include <cmath>

#include "tests/algorithms/cassie/cassie_mujoco_models.hpp"
#include "tests/support/test_harness_plugins.hpp"

namespace cassie_test {

inline void set_base_identity(const mjModel* m, mjData* d) {
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i];
  d->qpos[0] = 0.0;
  d->qpos[1] = 0.0;
  d->qpos[2] = 0.0;
  d->qpos[3] = 1.0;
  d->qpos[4] = d->qpos[5] = d->qpos[6] = 0.0;
}

inline void set_leg(const mjModel* m, mjData* d, cassie::LegSide side, const double* leg) {
  for (int j = 0; j < cassie::kNumLegJoints; ++j) d->qpos[joint_qpos(m, side, static_cast<cassie::LegJoint>(j))] = leg[j];
}

// Achilles distance minus rod length, MuJoCo reduced model.
inline double mujoco_gamma(cassie::LegSide side, const double* leg) {
  const mjModel* m = model(Model::kFullReduced);
  mjData* d = scratch_data(Model::kFullReduced);
  static int adr[2][cassie::kNumLegJoints];
  static int sites[2][2];
  static bool cached = false;
  if (!cached) {
    for (cassie::LegSide s : {cassie::LegSide::kLeft, cassie::LegSide::kRight}) {
      const int k = static_cast<int>(s);
      for (int j = 0; j < cassie::kNumLegJoints; ++j) adr[k][j] = joint_qpos(m, s, static_cast<cassie::LegJoint>(j));
      sites[k][0] = site_id(m, s, "achilles-ball");
      sites[k][1] = site_id(m, s, "achilles-heel-point");
    }
    cached = true;
  }
  const int k = static_cast<int>(side);
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i];
  for (int j = 0; j < cassie::kNumLegJoints; ++j) d->qpos[adr[k][j]] = leg[j];
  mj_kinematics(m, d);
  const int a = sites[k][0];
  const int b = sites[k][1];
  double s = 0.0;
  for (int r = 0; r < 3; ++r) {
    const double e = d->site_xpos[3 * b + r] - d->site_xpos[3 * a + r];
    s += e * e;
  }
  return std::sqrt(s) - cassie::kAchillesRodLength_m;
}

// Sets leg[kTarsus] so the loop closes; false if no root in the tarsus range.
inline bool close_loop_tarsus(cassie::LegSide side, double* leg) {
  const cassie::BodyParams& t = cassie::leg_table(side).body[cassie::kBodyTarsus];
  const int n = 30;
  double best_lo = 0.0, best_hi = 0.0, best_dist = 1e9;
  double prev_x = t.range_lo_rad;
  leg[cassie::kTarsus] = prev_x;
  double prev_f = mujoco_gamma(side, leg);
  for (int i = 1; i <= n; ++i) {
    const double x = t.range_lo_rad + (t.range_hi_rad - t.range_lo_rad) * i / n;
    leg[cassie::kTarsus] = x;
    const double f = mujoco_gamma(side, leg);
    if ((f > 0) != (prev_f > 0)) {
      const double dist = std::fabs(0.5 * (x + prev_x) - 1.4267);  // nearest to the standing tarsus
      if (dist < best_dist) {
        best_dist = dist;
        best_lo = prev_x;
        best_hi = x;
      }
    }
    prev_x = x;
    prev_f = f;
  }
  if (best_dist > 1e8) return false;
  leg[cassie::kTarsus] = best_lo;
  const double f_lo = mujoco_gamma(side, leg);
  for (int it = 0; it < 200 && best_hi - best_lo > 1e-15; ++it) {
    const double mid = 0.5 * (best_lo + best_hi);
    leg[cassie::kTarsus] = mid;
    const double f = mujoco_gamma(side, leg);
    if ((f > 0) == (f_lo > 0)) {
      best_lo = mid;
    } else {
      best_hi = mid;
    }
  }
  leg[cassie::kTarsus] = 0.5 * (best_lo + best_hi);
  return true;
}

// Puts the sim model at the leg configuration with the achilles rod pointing at the heel point.
// Returns the residual distance of the achilles connect (rod end to heel-spring point) [m].
inline double set_sim_closed(const mjModel* m, mjData* d, cassie::LegSide side, const double* leg) {
  set_base_identity(m, d);
  set_leg(m, d, side, leg);
  mj_kinematics(m, d);
  const int hp = body_id(m, side, cassie::kHipPitch);
  const int rod = mj_name2id(m, mjOBJ_BODY, leg_name(side, "achilles-rod").c_str());
  const int heel_site = site_id(m, side, "achilles-heel-point");
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_hp(d->xmat + 9 * hp);
  const Eigen::Map<const Eigen::Vector3d> p_ball(d->xpos + 3 * rod);  // ball joint = rod origin
  const Eigen::Map<const Eigen::Vector3d> p_heel(d->site_xpos + 3 * heel_site);
  const Eigen::Vector3d u_hp = R_hp.transpose() * (p_heel - p_ball).normalized();
  Eigen::Quaterniond q0(m->body_quat[4 * rod], m->body_quat[4 * rod + 1], m->body_quat[4 * rod + 2],
                        m->body_quat[4 * rod + 3]);
  const Eigen::Vector3d w = q0.toRotationMatrix().transpose() * u_hp;
  const Eigen::Quaterniond qb = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), w);
  const int jball = mj_name2id(m, mjOBJ_JOINT, leg_name(side, "achilles-rod").c_str());
  const int a = m->jnt_qposadr[jball];
  d->qpos[a] = qb.w();
  d->qpos[a + 1] = qb.x();
  d->qpos[a + 2] = qb.y();
  d->qpos[a + 3] = qb.z();
  mj_kinematics(m, d);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_rod(d->xmat + 9 * rod);
  const Eigen::Vector3d end = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * rod) +
                              R_rod * Eigen::Vector3d(cassie::kAchillesRodLength_m, 0, 0);
  return (end - Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * heel_site)).norm();
}

struct MujocoClosedLoop {
  double residual_m;
  Eigen::Matrix<double, 3, cassie::kNumActive> J_bar;
  Eigen::Matrix<double, 1, cassie::kNumActive> tarsus_per_active;
};

inline MujocoClosedLoop mujoco_constrained_ankle_jacobian(cassie::LegSide side, const double* leg) {
  test_support::ScopedAllowEigenHeap allow;
  const mjModel* m = model(Model::kSimulation);
  mjData* d = mj_makeData(m);
  MujocoClosedLoop out;
  out.residual_m = set_sim_closed(m, d, side, leg);
  mj_comPos(m, d);
  const int nv = m->nv;
  const int rod = mj_name2id(m, mjOBJ_BODY, leg_name(side, "achilles-rod").c_str());
  const int heel = body_id(m, side, cassie::kHeelSpring);
  const int heel_site = site_id(m, side, "achilles-heel-point");
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J_rod(3, nv), J_heel(3, nv), J_ank(3, nv);
  mj_jac(m, d, J_rod.data(), nullptr, d->site_xpos + 3 * heel_site, rod);
  mj_jac(m, d, J_heel.data(), nullptr, d->site_xpos + 3 * heel_site, heel);
  mj_jacSite(m, d, J_ank.data(), nullptr, site_id(m, side, "ankle"));
  const Eigen::MatrixXd Jd = J_rod - J_heel;  // connect: relative velocity of the two points = 0
  const int jball = mj_name2id(m, mjOBJ_JOINT, leg_name(side, "achilles-rod").c_str());
  const int ball_dof = m->jnt_dofadr[jball];
  const int tarsus_dof = joint_dof(m, side, cassie::kTarsus);
  Eigen::MatrixXd A(3, 4);
  A.col(0) = Jd.col(tarsus_dof);
  A.block(0, 1, 3, 3) = Jd.block(0, ball_dof, 3, 3);
  for (int i = 0; i < cassie::kNumActive; ++i) {
    Eigen::VectorXd qd = Eigen::VectorXd::Zero(nv);
    qd[joint_dof(m, side, cassie::kActiveJoints[i])] = 1.0;
    const Eigen::Vector3d rhs = -Jd * qd;
    const Eigen::VectorXd x = A.completeOrthogonalDecomposition().solve(rhs);
    qd[tarsus_dof] = x[0];
    qd.segment(ball_dof, 3) = x.tail(3);
    out.tarsus_per_active[i] = x[0];
    out.J_bar.col(i) = J_ank * qd;
  }
  mj_deleteData(d);
  return out;
}

}  // namespace cassie_test
