// Leg kinematics against MuJoCo 2.2.2 forward kinematics of the generated models (reduced 22-DOF
// model: every body and site; simulation model: the 22-DOF bodies, which it contains unchanged),
// point Jacobians against central finite differences and against mj_jacSite.
#include <Eigen/Core>
#include <cmath>

#include "algorithms/cassie/leg_kinematics.hpp"
#include "tests/algorithms/cassie/cassie_mujoco_models.hpp"

#include "CppUTest/TestHarness.h"

using namespace cassie;
using cassie_test::Model;

namespace {

using QFull = Eigen::Matrix<double, kFullNq, 1>;

QFull random_q(cassie_test::Rng& rng) {
  QFull q;
  q[0] = rng.uniform(-1, 1);
  q[1] = rng.uniform(-1, 1);
  q[2] = rng.uniform(0.5, 1.2);
  Eigen::Vector4d quat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  quat.normalize();
  q.segment<4>(3) = quat;
  for (LegSide s : {LegSide::kLeft, LegSide::kRight}) {
    double leg[kNumLegJoints];
    cassie_test::random_leg(rng, s, leg);
    for (int j = 0; j < kNumLegJoints; ++j) q[q_index(s, static_cast<LegJoint>(j))] = leg[j];
  }
  return q;
}

// Writes the firmware q into a MuJoCo qpos (base + the 22-DOF joints by name; other joints at qpos0).
void set_qpos(const mjModel* m, mjData* d, const QFull& q) {
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i];
  d->qpos[0] = q[0];
  d->qpos[1] = q[1];
  d->qpos[2] = q[2];
  for (int i = 0; i < 4; ++i) d->qpos[3 + i] = q[3 + i];
  for (LegSide s : {LegSide::kLeft, LegSide::kRight}) {
    for (int j = 0; j < kNumLegJoints; ++j) {
      d->qpos[cassie_test::joint_qpos(m, s, static_cast<LegJoint>(j))] = q[q_index(s, static_cast<LegJoint>(j))];
    }
  }
}

double max_pose_error(const mjModel* m, const mjData* d, const QFull& q, const LegGeometry* geo) {
  const BasePose base = base_pose_from_q(q);
  double err = 0.0;
  for (LegSide s : {LegSide::kLeft, LegSide::kRight}) {
    const LegGeometry& g = geo[static_cast<int>(s)];
    LegPoses poses;
    leg_forward_kinematics(g, leg_angles_from_q(q, s), &poses);
    for (int j = 0; j < kNumLegJoints; ++j) {
      Eigen::Matrix3d R;
      Eigen::Vector3d p;
      body_pose_world(base, poses, static_cast<LegJoint>(j), &R, &p);
      const int b = cassie_test::body_id(m, s, static_cast<LegJoint>(j));
      for (int r = 0; r < 3; ++r) {
        err = std::fmax(err, std::fabs(p[r] - d->xpos[3 * b + r]));
        for (int c = 0; c < 3; ++c) err = std::fmax(err, std::fabs(R(r, c) - d->xmat[9 * b + 3 * r + c]));
      }
    }
  }
  return err;
}

}  // namespace

TEST_GROUP(LegKinematics) {
  LegGeometry geo[2] = {make_leg_geometry(LegSide::kLeft), make_leg_geometry(LegSide::kRight)};
};

TEST(LegKinematics, BodyPosesMatchMujocoReducedModelOn1000RandomConfigurations) {
  const mjModel* m = cassie_test::model(Model::kFullReduced);
  CHECK(m != nullptr);
  mjData* d = mj_makeData(m);
  cassie_test::Rng rng(1);
  double worst = 0.0;
  for (int n = 0; n < 1000; ++n) {
    const QFull q = random_q(rng);
    // The reduced model's qpos IS the firmware q (same layout).
    for (int i = 0; i < kFullNq; ++i) d->qpos[i] = q[i];
    mj_kinematics(m, d);
    worst = std::fmax(worst, max_pose_error(m, d, q, geo));
  }
  mj_deleteData(d);
  CHECK_TRUE(worst < 1e-9);
}

TEST(LegKinematics, BodyPosesMatchMujocoSimulationModel) {
  const mjModel* m = cassie_test::model(Model::kSimulation);
  mjData* d = mj_makeData(m);
  cassie_test::Rng rng(2);
  double worst = 0.0;
  for (int n = 0; n < 1000; ++n) {
    const QFull q = random_q(rng);
    set_qpos(m, d, q);
    // The sim model's z slide has ref 1.01 with the body at 1.01: qpos[2] is the height too.
    mj_kinematics(m, d);
    worst = std::fmax(worst, max_pose_error(m, d, q, geo));
  }
  mj_deleteData(d);
  CHECK_TRUE(worst < 1e-9);
}

TEST(LegKinematics, NamedPointsMatchMujocoSites) {
  const mjModel* m = cassie_test::model(Model::kFullReduced);
  mjData* d = mj_makeData(m);
  cassie_test::Rng rng(3);
  double worst = 0.0;
  for (int n = 0; n < 1000; ++n) {
    const QFull q = random_q(rng);
    for (int i = 0; i < kFullNq; ++i) d->qpos[i] = q[i];
    mj_kinematics(m, d);
    const BasePose base = base_pose_from_q(q);
    for (LegSide s : {LegSide::kLeft, LegSide::kRight}) {
      const LegGeometry& g = geo[static_cast<int>(s)];
      LegPoses poses;
      leg_forward_kinematics(g, leg_angles_from_q(q, s), &poses);
      const Eigen::Vector3d pts[5] = {ankle_pivot_P(g, poses), toe_P(g, poses), heel_P(g, poses),
                                      achilles_ball_P(g, poses), achilles_heel_point_P(g, poses)};
      const char* names[5] = {"ankle", "toe", "heel", "achilles-ball", "achilles-heel-point"};
      for (int k = 0; k < 5; ++k) {
        const Eigen::Vector3d p_W = base.p_WB_m + base.R_WB * pts[k];
        const int sid = cassie_test::site_id(m, s, names[k]);
        CHECK(sid >= 0);
        for (int r = 0; r < 3; ++r) worst = std::fmax(worst, std::fabs(p_W[r] - d->site_xpos[3 * sid + r]));
      }
    }
  }
  mj_deleteData(d);
  CHECK_TRUE(worst < 1e-9);
}

TEST(LegKinematics, PointJacobiansMatchCentralFiniteDifferences) {
  cassie_test::Rng rng(4);
  const double h = 1e-6;
  double worst = 0.0;
  for (int n = 0; n < 1000; ++n) {
    const LegSide s = n % 2 == 0 ? LegSide::kLeft : LegSide::kRight;
    const LegGeometry& g = geo[static_cast<int>(s)];
    double leg[kNumLegJoints];
    cassie_test::random_leg(rng, s, leg);
    const LegVector q = Eigen::Map<const LegVector>(leg);
    LegPoses poses;
    leg_forward_kinematics(g, q, &poses);
    LegJacobian J[4];
    point_jacobian_P(g, poses, kTarsus, ankle_pivot_P(g, poses), &J[0]);
    point_jacobian_P(g, poses, kFoot, toe_P(g, poses), &J[1]);
    point_jacobian_P(g, poses, kFoot, heel_P(g, poses), &J[2]);
    point_jacobian_P(g, poses, kHeelSpring, achilles_heel_point_P(g, poses), &J[3]);
    for (int j = 0; j < kNumLegJoints; ++j) {
      LegVector qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      LegPoses pp, pm;
      leg_forward_kinematics(g, qp, &pp);
      leg_forward_kinematics(g, qm, &pm);
      const Eigen::Vector3d fd[4] = {(ankle_pivot_P(g, pp) - ankle_pivot_P(g, pm)) / (2 * h),
                                     (toe_P(g, pp) - toe_P(g, pm)) / (2 * h),
                                     (heel_P(g, pp) - heel_P(g, pm)) / (2 * h),
                                     (achilles_heel_point_P(g, pp) - achilles_heel_point_P(g, pm)) / (2 * h)};
      for (int k = 0; k < 4; ++k) worst = std::fmax(worst, (J[k].col(j) - fd[k]).cwiseAbs().maxCoeff());
    }
  }
  CHECK_TRUE(worst < 1e-6);
}

TEST(LegKinematics, AngularJacobianMatchesFiniteDifferenceOfRotation) {
  cassie_test::Rng rng(5);
  const LegGeometry& g = geo[0];
  const double h = 1e-6;
  double worst = 0.0;
  for (int n = 0; n < 200; ++n) {
    double leg[kNumLegJoints];
    cassie_test::random_leg(rng, LegSide::kLeft, leg);
    const LegVector q = Eigen::Map<const LegVector>(leg);
    LegPoses poses;
    leg_forward_kinematics(g, q, &poses);
    LegJacobian J;
    body_angular_jacobian_P(g, poses, kFoot, &J);
    for (int j = 0; j < kNumLegJoints; ++j) {
      LegVector qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      LegPoses pp, pm;
      leg_forward_kinematics(g, qp, &pp);
      leg_forward_kinematics(g, qm, &pm);
      // [ω]× = Ṙ Rᵀ
      const Eigen::Matrix3d W = (pp.R_PB[kFoot] - pm.R_PB[kFoot]) / (2 * h) * poses.R_PB[kFoot].transpose();
      const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
      worst = std::fmax(worst, (J.col(j) - w).cwiseAbs().maxCoeff());
    }
  }
  CHECK_TRUE(worst < 1e-6);
}

TEST(LegKinematics, WorldJacobianMatchesMujocoJacSite) {
  const mjModel* m = cassie_test::model(Model::kFullReduced);
  mjData* d = mj_makeData(m);
  cassie_test::Rng rng(6);
  double worst = 0.0;
  mjtNum jacp[3 * kFullNv];
  for (int n = 0; n < 300; ++n) {
    const QFull q = random_q(rng);
    for (int i = 0; i < kFullNq; ++i) d->qpos[i] = q[i];
    mj_kinematics(m, d);
    mj_comPos(m, d);
    const BasePose base = base_pose_from_q(q);
    for (LegSide s : {LegSide::kLeft, LegSide::kRight}) {
      const LegGeometry& g = geo[static_cast<int>(s)];
      LegPoses poses;
      leg_forward_kinematics(g, leg_angles_from_q(q, s), &poses);
      const Eigen::Vector3d p = toe_P(g, poses);
      LegJacobian J_P;
      point_jacobian_P(g, poses, kFoot, p, &J_P);
      FullJacobian J_W;
      point_jacobian_W(base, p, J_P, s, &J_W);
      mj_jacSite(m, d, jacp, nullptr, cassie_test::site_id(m, s, "toe"));
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < kFullNv; ++c) worst = std::fmax(worst, std::fabs(J_W(r, c) - jacp[r * kFullNv + c]));
      }
    }
  }
  mj_deleteData(d);
  CHECK_TRUE(worst < 1e-9);
}

TEST(LegKinematics, RightLegIsTheMirrorImageOfTheLeftLeg) {
  // With mirrored joint angles (hip roll/yaw negated), every right-leg body origin is the left one
  // reflected in the pelvis x-z plane, and R_right = M_y R_left M_body.
  cassie_test::Rng rng(7);
  double worst = 0.0;
  const Eigen::Matrix3d My = Eigen::Vector3d(1, -1, 1).asDiagonal();
  for (int n = 0; n < 200; ++n) {
    double left[kNumLegJoints];
    cassie_test::random_leg(rng, LegSide::kLeft, left);
    LegVector ql = Eigen::Map<const LegVector>(left), qr;
    for (int j = 0; j < kNumLegJoints; ++j) qr[j] = mirror_joint_angle(LegSide::kRight, static_cast<LegJoint>(j), ql[j]);
    LegPoses pl, pr;
    leg_forward_kinematics(geo[0], ql, &pl);
    leg_forward_kinematics(geo[1], qr, &pr);
    for (int j = 0; j < kNumLegJoints; ++j) {
      const MirrorAxis k = kLeftLeg[kJointBody[j]].mirror;
      Eigen::Vector3d flip(1, 1, 1);
      flip[static_cast<int>(k)] = -1;
      const Eigen::Matrix3d Mb = flip.asDiagonal();
      worst = std::fmax(worst, (pr.p_PB_m[j] - My * pl.p_PB_m[j]).cwiseAbs().maxCoeff());
      worst = std::fmax(worst, (pr.R_PB[j] - My * pl.R_PB[j] * Mb).cwiseAbs().maxCoeff());
    }
  }
  CHECK_TRUE(worst < 1e-14);
}
