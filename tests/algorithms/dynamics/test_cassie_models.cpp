// Cassie full (22-DOF) and simple (18-DOF) models built from the parameter table, against MuJoCo
// on the reduced models generated from the same table by host_sim/model/cassie_mjcf.cpp: mass
// matrix (mj_fullM) and bias forces (qfrc_bias) on 200 random states each, and the total mass.
//
// Two checks per model: (1) the algorithm, with the model's inertias taken from MuJoCo's compiled
// body_mass/ipos/iquat/inertia; (2) the table-built model as is. Both to < 1e-9 relative. (2) holds
// because the generator writes principal moments and axes computed in double (diaginertia + quat):
// MuJoCo's own diagonalisation of `fullinertia` goes through single precision and perturbed the
// lumped simple-model knee inertia by 3e-7 relative.
#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <random>

#include "algorithms/dynamics/cassie_models.hpp"
#include "algorithms/dynamics/inverse_dynamics.hpp"
#include "algorithms/dynamics/mass_matrix.hpp"
#include "algorithms/dynamics/tree_kinematics.hpp"
#include "host_sim/model/cassie_mjcf.hpp"
#include "tests/algorithms/dynamics/mujoco_reference.hpp"
#include "tests/algorithms/dynamics/random_tree.hpp"

#include "CppUTest/TestHarness.h"

using namespace dynamics;

namespace {

// Random state: pelvis anywhere with any orientation, leg joints within ±1 rad of their qpos0.
template <int Nq, int Nv, int B>
void random_state(const RigidBodyModel<B, Nq, Nv>& model, std::mt19937& rng, Eigen::Matrix<double, Nq, 1>& q,
                  Eigen::Matrix<double, Nv, 1>& v) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  q.setZero();
  for (int k = 0; k < 3; ++k) q(k) = u(rng);
  const Eigen::Quaterniond quat = dynamics_test::random_unit_quaternion(rng);
  q(3) = quat.w();
  q(4) = quat.x();
  q(5) = quat.y();
  q(6) = quat.z();
  for (int i = 1; i < model.num_bodies; ++i) q(model.bodies[i].q_index) = model.bodies[i].q_offset + u(rng);
  for (int i = 0; i < Nv; ++i) v(i) = 3.0 * u(rng);
}

// Replaces every body inertia by what MuJoCo compiled (body b of the model is MuJoCo body b + 1).
template <CassieModelKind kKind>
void use_mujoco_compiled_inertia(const mjModel* m, CassieModel<kKind>& model) {
  for (int i = 0; i < model.num_bodies; ++i) {
    const int b = i + 1;
    const Eigen::Quaterniond iquat(m->body_iquat[4 * b], m->body_iquat[4 * b + 1], m->body_iquat[4 * b + 2],
                                   m->body_iquat[4 * b + 3]);
    const Eigen::Matrix3d R = iquat.normalized().toRotationMatrix();
    const Eigen::Vector3d principal(m->body_inertia[3 * b], m->body_inertia[3 * b + 1], m->body_inertia[3 * b + 2]);
    const Eigen::Vector3d com(m->body_ipos[3 * b], m->body_ipos[3 * b + 1], m->body_ipos[3 * b + 2]);
    model.bodies[i].inertia =
        spatial_inertia_from_com(m->body_mass[b], com, R * principal.asDiagonal() * R.transpose());
  }
}

template <CassieModelKind kKind>
void check_against_mujoco(CassieModel<kKind> model, bool mujoco_inertia, const std::string& xml, int trials,
                          double& worst_D, double& worst_h) {
  constexpr int nq = CassieModelTraits<kKind>::kNq;
  constexpr int nv = CassieModelTraits<kKind>::kNv;
  constexpr int nb = CassieModelTraits<kKind>::kBodies;
  dynamics_test::MujocoReference mj(xml);
  CHECK_TEXT(mj.ok(), mj.error().c_str());
  LONGS_EQUAL(nq, mj.model()->nq);
  LONGS_EQUAL(nv, mj.model()->nv);
  if (mujoco_inertia) use_mujoco_compiled_inertia<kKind>(mj.model(), model);
  std::mt19937 rng(2024);
  TreeKinematics<double, nb> kin;
  CrbaWorkspace<double, nb> crba_ws;
  RneaWorkspace<double, nb> rnea_ws;
  worst_D = 0.0;
  worst_h = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    Eigen::Matrix<double, nq, 1> q;
    Eigen::Matrix<double, nv, 1> v, h;
    random_state(model, rng, q, v);
    mj.evaluate(q.data(), v.data());
    Eigen::Matrix<double, nv, nv, Eigen::RowMajor> D_mj;
    mj.full_mass_matrix(D_mj.data());
    const Eigen::Map<const Eigen::Matrix<double, nv, 1>> h_mj(mj.bias());
    CHECK(compute_kinematics(model, q, v, kin) == KinematicsStatus::kOk);
    Eigen::Matrix<double, nv, nv> D;
    mass_matrix(model, kin, D, crba_ws);
    bias_forces(model, kin, h, rnea_ws);
    worst_D = std::fmax(worst_D, (D - D_mj).cwiseAbs().maxCoeff() / D_mj.cwiseAbs().maxCoeff());
    worst_h = std::fmax(worst_h, (h - h_mj).cwiseAbs().maxCoeff() / h_mj.cwiseAbs().maxCoeff());
  }
}

}  // namespace

TEST_GROUP(CassieModels){};

TEST(CassieModels, BuildFromTheTableWithTheFirmwareLayout) {
  CassieFullModel full;
  CassieSimpleModel simple;
  CHECK(make_cassie_full_model(full) == ModelStatus::kOk);
  CHECK(make_cassie_simple_model(simple) == ModelStatus::kOk);
  LONGS_EQUAL(cassie::q_index(cassie::LegSide::kRight, cassie::kFoot),
              full.bodies[cassie_body<CassieModelKind::kFull>(cassie::LegSide::kRight, cassie::kFoot)].q_index);
  LONGS_EQUAL(cassie::v_index(cassie::LegSide::kLeft, cassie::kTarsus),
              full.bodies[cassie_body<CassieModelKind::kFull>(cassie::LegSide::kLeft, cassie::kTarsus)].v_index);
  double m_full = 0.0, m_simple = 0.0;
  for (int i = 0; i < full.num_bodies; ++i) m_full += full.bodies[i].inertia.mass_kg;
  for (int i = 0; i < simple.num_bodies; ++i) m_simple += simple.bodies[i].inertia.mass_kg;
  DOUBLES_EQUAL(33.312, m_full, 1e-9);  // facts: total mass 33.312 kg
  DOUBLES_EQUAL(33.312, m_simple, 1e-9);
}

TEST(CassieModels, FullModelMassMatrixAndBiasMatchMujocoReducedModel) {
  CassieFullModel model;
  CHECK(make_cassie_full_model(model) == ModelStatus::kOk);
  double worst_D = 0.0, worst_h = 0.0;
  check_against_mujoco<CassieModelKind::kFull>(model, true, host_sim::cassie_full_reduced_mjcf(), 200, worst_D,
                                               worst_h);
  std::printf("\n[full, MuJoCo-compiled inertia] worst relative D %.3g, h %.3g\n", worst_D, worst_h);
  CHECK_TEXT(worst_D < 1e-9, "D(q) differs from mj_fullM");
  CHECK_TEXT(worst_h < 1e-9, "h(q, v) differs from qfrc_bias");
  check_against_mujoco<CassieModelKind::kFull>(model, false, host_sim::cassie_full_reduced_mjcf(), 200, worst_D,
                                               worst_h);
  std::printf("[full, table inertia] worst relative D %.3g, h %.3g\n", worst_D, worst_h);
  CHECK_TEXT(worst_D < 1e-9, "D(q) of the table model differs from mj_fullM");
  CHECK_TEXT(worst_h < 1e-9, "h(q, v) of the table model differs from qfrc_bias");
}

TEST(CassieModels, SimpleModelMassMatrixAndBiasMatchMujocoReducedModel) {
  CassieSimpleModel model;
  CHECK(make_cassie_simple_model(model) == ModelStatus::kOk);
  double worst_D = 0.0, worst_h = 0.0;
  check_against_mujoco<CassieModelKind::kSimple>(model, true, host_sim::cassie_simple_reduced_mjcf(), 200, worst_D,
                                                 worst_h);
  std::printf("\n[simple, MuJoCo-compiled inertia] worst relative D %.3g, h %.3g\n", worst_D, worst_h);
  CHECK_TEXT(worst_D < 1e-9, "D(q) differs from mj_fullM");
  CHECK_TEXT(worst_h < 1e-9, "h(q, v) differs from qfrc_bias");
  check_against_mujoco<CassieModelKind::kSimple>(model, false, host_sim::cassie_simple_reduced_mjcf(), 200, worst_D,
                                                 worst_h);
  std::printf("[simple, table inertia] worst relative D %.3g, h %.3g\n", worst_D, worst_h);
  CHECK_TEXT(worst_D < 1e-9, "D(q) of the table model differs from mj_fullM");
  CHECK_TEXT(worst_h < 1e-9, "h(q, v) of the table model differs from qfrc_bias");
}
