// The walking controller's per-tick measurement (measure_stance: outputs, rates, motor Jacobians,
// feet, sole pitch, centre of mass) and its leg solve (solve_hip_knee) against reference
// computations that take the general path: the whole tree's kinematics with bias accelerations
// (dynamics::compute_kinematics), each foot's full 3 × nv point Jacobian (dynamics::point_jacobian)
// and a pivoted LU of the 4 × 4 leg matrix. The controller's path is the 2 kHz one, cut to what a
// tick needs (no bias accelerations, only the leg columns of the Jacobians, the 4 × 4 solve
// reduced to 3 × 3 by its hip-yaw row); the torques are a function of the measurement and the leg
// solves, so they are unchanged if both agree to rounding. Inputs: every stored node of the baked
// full-model stepping table (the poses and rates the controller tracks), perturbed by random motor angles
// rates, pelvis orientations, angular velocities and spring/tarsus encoders.
#include <Eigen/LU>
#include <cmath>
#include <cstdio>

#include "algorithms/control/walking_controller.hpp"
#include "gaits/gait_tables.hpp"
#include "gaits/optimizer/gait_model.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using control::StanceMeasurement;
using control::WalkingInput;
using dynamics::CassieModelKind;
constexpr CassieModelKind kFull = CassieModelKind::kFull;
using FullQ = Eigen::Matrix<double, cassie::kFullNq, 1>;
using FullV = Eigen::Matrix<double, cassie::kFullNv, 1>;

struct Setup {
  dynamics::CassieFullModel model;
  dynamics::CassieConstraintGeometry geometry;
  control::WalkingConfig config;
  Setup() {
    dynamics::make_cassie_full_model(model);
    geometry = dynamics::make_cassie_constraint_geometry();
    config = control::make_walking_config();
    config.model = &model;
    config.geometry = &geometry;
  }
};
const Setup& fixture() {
  static const Setup s;
  return s;
}

struct Rng {
  uint32_t seed;
  double operator()() {  // uniform in [−1, 1)
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) * (1.0 / 16777216.0) * 2.0 - 1.0;
  }
};

// A left-stance input from a node of a baked table (full-model coordinates), perturbed.
WalkingInput perturbed_input(const gaits::GaitTable& table, const gaits::GaitNode& node, Rng& rnd, double amp) {
  constexpr int kMotorJoints[5] = {cassie::kHipRoll, cassie::kHipYaw, cassie::kHipPitch, cassie::kKnee, cassie::kFoot};
  WalkingInput in{};
  const double roll = node.x[3] + 0.05 * amp * rnd(), pitch = node.x[4] + 0.05 * amp * rnd(), yaw = 3.0 * rnd();
  gaits::opt::euler_to_quaternion(roll, pitch, yaw, in.q_WB_wxyz);
  for (int i = 0; i < 3; ++i) in.w_WB_B_rad_s[i] = node.xd[3 + i] + amp * rnd();
  const int per_leg = (table.num_coordinates - 6) / 2;
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < 5; ++k) {
      const int i = 6 + side * per_leg + kMotorJoints[k];
      in.motor_q_rad[side * 5 + k] = node.x[i] + 0.2 * amp * rnd();
      in.motor_qd_rad_s[side * 5 + k] = node.xd[i] + 3.0 * amp * rnd();
    }
    in.shin_rad[side] = 0.03 * rnd();
    in.tarsus_rad[side] = 1.4 + 0.1 * rnd();
    in.shin_rad_s[side] = rnd();
    in.tarsus_rad_s[side] = 2.0 * rnd();
  }
  return in;
}

// The measurement of a left-stance input by the general path (what measure_stance computed before
// it was cut to the tick's needs): heading-frame pelvis from the quaternion's roll and pitch, the
// undeflected legs, compute_kinematics, the shared output functions, full point Jacobians.
void reference_measurement(const WalkingInput& in, StanceMeasurement& m) {
  const Setup& s = fixture();
  const dynamics::CassieFullModel& model = s.model;
  const dynamics::CassieConstraintGeometry& geometry = s.geometry;
  Eigen::Quaterniond qn(in.q_WB_wxyz[0], in.q_WB_wxyz[1], in.q_WB_wxyz[2], in.q_WB_wxyz[3]);
  qn.normalize();
  double roll, pitch, yaw;
  control::euler_zyx(qn.toRotationMatrix(), &roll, &pitch, &yaw);
  const Eigen::Quaterniond q_heading(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  FullQ q = FullQ::Zero();
  FullV v = FullV::Zero();
  q(3) = q_heading.w();
  q(4) = q_heading.x();
  q(5) = q_heading.y();
  q(6) = q_heading.z();
  for (int i = 0; i < 3; ++i) v(3 + i) = in.w_WB_B_rad_s[i];
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < control::kMotorsPerLeg; ++k) {
      const int iv = control::leg_v_index<kFull>(side, control::kMotorJoint[k]);
      q(iv + 1) = in.motor_q_rad[side * 5 + k];
      v(iv) = in.motor_qd_rad_s[side * 5 + k];
    }
  }
  control::undeflect_legs<double, kFull>(geometry, q, v, static_cast<FullV*>(nullptr));
  dynamics::TreeKinematics<double, dynamics::CassieModelTraits<kFull>::kBodies> kin;
  m.ok = dynamics::compute_kinematics(model, q, v, kin) == dynamics::KinematicsStatus::kOk;
  double rates[3];
  control::euler_zyx_rates(roll, pitch, in.w_WB_B_rad_s, rates);
  const double rp[2] = {roll, pitch}, rp_d[2] = {rates[0], rates[1]}, rp_dd[2] = {0.0, 0.0};
  m.rp_rate[0] = rates[0];
  m.rp_rate[1] = rates[1];
  double unused[gaits::kSsOutputs];
  control::gait_outputs_from_kinematics<double, kFull, false>(model, geometry, kin, q, v, nullptr, rp, rp_d, rp_dd,
                                                              m.y_ds, m.yd_ds, unused);
  control::gait_outputs_from_kinematics<double, kFull, true>(model, geometry, kin, q, v, nullptr, rp, rp_d, rp_dd,
                                                             m.y_ss, m.yd_ss, unused);
  Eigen::Matrix<double, 3, cassie::kFullNv> Jl, Ja;
  for (int side = 0; side < 2; ++side) {
    const int fb = control::foot_body<kFull>(side);
    dynamics::point_jacobian(model, kin, fb, Eigen::Vector3d::Zero().eval(), Jl, Ja);
    const Eigen::Vector3d d = kin.R_WB[fb] * geometry.sole_axis_foot[side];
    const int it = control::leg_v_index<kFull>(side, cassie::kTarsus);
    m.J.pitch_per_tarsus[side] = Eigen::Vector3d(Ja.col(it)).cross(d)(2);
    m.J.foot_per_tarsus[side] = Jl.col(it);
    m.J.foot_per_shin[side] = Jl.col(control::leg_v_index<kFull>(side, cassie::kShin));
    for (int k = 0; k < control::kMotorsPerLeg; ++k) {
      const int iv = control::leg_v_index<kFull>(side, control::kMotorJoint[k]);
      Eigen::Vector3d lin = Jl.col(iv), ang = Ja.col(iv);
      if (control::kMotorJoint[k] == cassie::kKnee) {
        lin -= Jl.col(it);
        ang -= Ja.col(it);
      }
      m.J.J_foot[side].col(k) = lin;
      m.J.J_pitch[side](0, k) = ang.cross(d)(2);
    }
  }
  const Eigen::Vector3d com = kin.p_WB[0] + kin.R_WB[0] * Eigen::Vector3d(0.0, 0.0, control::kAverageComOffsetZ_m);
  double mass = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int b = 0; b < model.num_bodies; ++b) {
    mass += model.bodies[b].inertia.mass_kg;
    moment += model.bodies[b].inertia.mass_kg * kin.p_WB[b] + kin.R_WB[b] * model.bodies[b].inertia.h;
  }
  m.com_offset = moment / mass - com;
  for (int side = 0; side < 2; ++side) {
    const int fb = control::foot_body<kFull>(side);
    m.r_foot[side] = kin.p_WB[fb] - com;
    m.sole_axis[side] = kin.R_WB[fb] * geometry.sole_axis_foot[side];
    const int ik = control::leg_v_index<kFull>(side, cassie::kKnee);
    const double deflection = in.shin_rad[side] + in.tarsus_rad[side] - (geometry.knee_plus_tarsus_rad[side] - q(ik + 1));
    const double deflection_rate = in.shin_rad_s[side] + in.tarsus_rad_s[side] + v(ik);
    m.deflection_foot[side] = m.J.foot_per_tarsus[side] * (deflection - in.shin_rad[side]) +
                              m.J.foot_per_shin[side] * in.shin_rad[side];
    m.deflection_foot_rate[side] = m.J.foot_per_tarsus[side] * (deflection_rate - in.shin_rad_s[side]) +
                                   m.J.foot_per_shin[side] * in.shin_rad_s[side];
    m.sole_pitch[side] = m.sole_axis[side](2) + m.J.pitch_per_tarsus[side] * deflection;
    m.sole_pitch_rate[side] = dynamics::angular_velocity_W(kin, fb).cross(m.sole_axis[side])(2);
    m.toe_axis_y[side] = (kin.R_WB[fb] * model.bodies[fb].axis)(1);
  }
}

// Largest absolute difference over every field of the two measurements (SI units, all O(1)).
double measurement_difference(const StanceMeasurement& a, const StanceMeasurement& b) {
  double worst = 0.0;
  auto take = [&](double x, double y) { worst = std::fmax(worst, std::isfinite(x - y) ? std::fabs(x - y) : 1e300); };
  auto take3 = [&](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
    for (int i = 0; i < 3; ++i) take(x(i), y(i));
  };
  for (int i = 0; i < gaits::kDsOutputs; ++i) {
    take(a.y_ds[i], b.y_ds[i]);
    take(a.yd_ds[i], b.yd_ds[i]);
  }
  for (int i = 0; i < gaits::kSsOutputs; ++i) {
    take(a.y_ss[i], b.y_ss[i]);
    take(a.yd_ss[i], b.yd_ss[i]);
  }
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < control::kMotorsPerLeg; ++k) {
      take3(a.J.J_foot[side].col(k), b.J.J_foot[side].col(k));
      take(a.J.J_pitch[side](0, k), b.J.J_pitch[side](0, k));
    }
    take(a.J.pitch_per_tarsus[side], b.J.pitch_per_tarsus[side]);
    take3(a.J.foot_per_tarsus[side], b.J.foot_per_tarsus[side]);
    take3(a.J.foot_per_shin[side], b.J.foot_per_shin[side]);
    take3(a.r_foot[side], b.r_foot[side]);
    take3(a.sole_axis[side], b.sole_axis[side]);
    take(a.sole_pitch[side], b.sole_pitch[side]);
    take(a.sole_pitch_rate[side], b.sole_pitch_rate[side]);
    take(a.rp_rate[side], b.rp_rate[side]);
    take3(a.deflection_foot[side], b.deflection_foot[side]);
    take3(a.deflection_foot_rate[side], b.deflection_foot_rate[side]);
    take(a.toe_axis_y[side], b.toe_axis_y[side]);
  }
  take3(a.com_offset, b.com_offset);
  return worst;
}

// The 4 × 4 leg system by a pivoted LU (the reference of solve_hip_knee).
bool lu_solve(const Eigen::Matrix<double, 3, 5>& J, const Eigen::Vector4d& t, Eigen::Vector4d& u) {
  Eigen::Matrix4d A;
  A.topRows<3>() = J.leftCols<4>();
  A.row(3) << 0.0, 1.0, 0.0, 0.0;
  const Eigen::PartialPivLU<Eigen::Matrix4d> lu(A);
  if (!(std::fabs(lu.determinant()) > 1e-6)) return false;
  u = lu.solve(t);
  return true;
}

}  // namespace

TEST_GROUP(WalkingMeasurement){};

TEST(WalkingMeasurement, EqualsTheGeneralTreePathOnEveryStoredNodePerturbed) {
  const gaits::GaitTable& table = gaits::kGaitSteppingFull;  // node coordinates of the full model
  Rng rnd{2026};
  double worst = 0.0;
  int cases = 0;
  for (int i = 0; i < table.num_ds_nodes + table.num_ss_nodes; ++i) {
    for (int rep = 0; rep < 4; ++rep) {
      const WalkingInput in = perturbed_input(table, table.nodes[i], rnd, rep == 0 ? 0.0 : 1.0);
      StanceMeasurement fast, ref;
      CHECK(control::measure_stance(fixture().config, in, 0, fast));
      reference_measurement(in, ref);
      CHECK(ref.ok);
      worst = std::fmax(worst, measurement_difference(fast, ref));
      ++cases;
    }
  }
  std::printf("\n[walking measurement] %d inputs, worst difference from the general path %.3g\n", cases, worst);
  CHECK(cases > 100);
  DOUBLES_EQUAL(0.0, worst, 1e-12);
}

TEST(WalkingMeasurement, LegSolveEqualsAPivotedLu) {
  Rng rnd{99};
  const gaits::GaitTable& table = gaits::kGaitSteppingFull;
  double worst = 0.0;
  int solved = 0;
  for (int i = 0; i < table.num_ds_nodes + table.num_ss_nodes; ++i) {
    StanceMeasurement m;
    CHECK(control::measure_stance(fixture().config, perturbed_input(table, table.nodes[i], rnd, 1.0), 0, m));
    for (int side = 0; side < 2; ++side) {
      // The measured leg Jacobians, and random matrices of the same scale (some badly conditioned).
      Eigen::Matrix<double, 3, 5> J = m.J.J_foot[side];
      if (i % 2 == 1) {
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 5; ++c) J(r, c) = 0.5 * rnd();
        }
        if (i % 6 == 1) J.col(3) = J.col(0) + 1e-4 * J.col(2);  // near singular, above the 1e-6 floor
      }
      const Eigen::Vector4d t(100.0 * rnd(), 100.0 * rnd(), 100.0 * rnd(), 10.0 * rnd());
      Eigen::Vector4d u, u_ref;
      const bool ok = control::solve_hip_knee(J, t, u);
      const bool ok_ref = lu_solve(J, t, u_ref);
      CHECK_EQUAL(ok_ref, ok);
      if (!ok) continue;
      ++solved;
      // Relative to the solution's size times the matrix's condition (both solvers are accurate to
      // cond · ε; the measured Jacobians are well conditioned).
      Eigen::Matrix4d A;
      A.topRows<3>() = J.leftCols<4>();
      A.row(3) << 0.0, 1.0, 0.0, 0.0;
      const double cond = A.norm() * A.inverse().norm();
      worst = std::fmax(worst, (u - u_ref).cwiseAbs().maxCoeff() / (u_ref.cwiseAbs().maxCoeff() * cond));
    }
  }
  std::printf("\n[leg solve] %d systems, worst |u − u_LU| / (|u_LU| cond) %.3g\n", solved, worst);
  CHECK(solved > 50);
  DOUBLES_EQUAL(0.0, worst, 1e-14);
}

TEST(WalkingMeasurement, LegSolveRejectsAStraightKneeAndNonFiniteInput) {
  Eigen::Matrix<double, 3, 5> J = Eigen::Matrix<double, 3, 5>::Zero();
  J.col(0) << 0.0, 0.8, 0.1;
  J.col(1) << 0.1, 0.0, 0.0;
  J.col(2) << 0.8, 0.0, 0.2;
  J.col(3) = J.col(2);  // knee column parallel to the hip pitch's: the straight leg
  const Eigen::Vector4d t(1.0, 2.0, 3.0, 4.0);
  Eigen::Vector4d u(9.0, 9.0, 9.0, 9.0);
  CHECK_FALSE(control::solve_hip_knee(J, t, u));
  CHECK(u.isZero(0.0));
  J.col(3) << 0.3, 0.0, 0.5;
  CHECK(control::solve_hip_knee(J, t, u));
  const Eigen::Vector4d bad(std::nan(""), 0.0, 0.0, 0.0);
  CHECK_FALSE(control::solve_hip_knee(J, bad, u));
  CHECK(u.isZero(0.0));
}
