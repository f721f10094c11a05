// Holonomic constraints of Cassie's domains: J against central finite differences of Γ along
// q ⊕ v t, J̇ v against finite differences of J v, the constraint values against MuJoCo's sites on
// the generated reduced model (toe, heel, achilles anchors), Γ_f = 0 at qpos0, and the statuses.
#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <random>

#include "algorithms/dynamics/cassie_constraints.hpp"
#include "algorithms/dynamics/cassie_models.hpp"
#include "algorithms/dynamics/configuration_integration.hpp"
#include "algorithms/dynamics/tree_kinematics.hpp"
#include "host_sim/model/cassie_mjcf.hpp"
#include "tests/algorithms/dynamics/cassie_test_states.hpp"
#include "tests/algorithms/dynamics/mujoco_reference.hpp"

#include "CppUTest/TestHarness.h"

using namespace dynamics;

namespace {

template <CassieModelKind kKind, CassieDomain kDomain>
struct Eval {
  static constexpr int kNq = CassieModelTraits<kKind>::kNq;
  static constexpr int kNv = CassieModelTraits<kKind>::kNv;
  static constexpr int kNc = cassie_domain_rows(kDomain);
  using Q = Eigen::Matrix<double, kNq, 1>;
  using V = Eigen::Matrix<double, kNv, 1>;
  const CassieModel<kKind>& model;
  const CassieConstraintGeometry& geometry;
  TreeKinematics<double, CassieModelTraits<kKind>::kBodies> kin;
  HolonomicConstraints<double, kNc, kNv> c;

  ConstraintStatus at(const Q& q, const V& v) {
    if (compute_kinematics(model, q, v, kin) != KinematicsStatus::kOk) return ConstraintStatus::kAchillesRodDegenerate;
    return cassie_domain_constraints<double, kKind, kDomain>(model, geometry, q, kin, c);
  }
};

// Worst relative errors of J v and J̇ v against finite differences over `trials` random states.
template <CassieModelKind kKind, CassieDomain kDomain>
void finite_difference_errors(const CassieModel<kKind>& model, int trials, double& worst_J, double& worst_Jdot) {
  const CassieConstraintGeometry geometry = make_cassie_constraint_geometry();
  using E = Eval<kKind, kDomain>;
  E eval{model, geometry, {}, {}};
  std::mt19937 rng(77);
  const double eps = 1e-6;
  worst_J = 0.0;
  worst_Jdot = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    typename E::Q q;
    typename E::V v;
    dynamics_test::random_cassie_state<kKind>(rng, q, v);
    CHECK(eval.at(q, v) == ConstraintStatus::kOk);
    const Eigen::Matrix<double, E::kNc, 1> Jv = eval.c.J * v;
    const Eigen::Matrix<double, E::kNc, 1> Jdot_v = eval.c.Jdot_v;
    const typename E::Q q_plus = integrate_configuration(model, q, v, eps);
    const typename E::Q q_minus = integrate_configuration(model, q, v, -eps);
    CHECK(eval.at(q_plus, v) == ConstraintStatus::kOk);
    const Eigen::Matrix<double, E::kNc, 1> gamma_plus = eval.c.gamma;
    const Eigen::Matrix<double, E::kNc, 1> Jv_plus = eval.c.J * v;
    CHECK(eval.at(q_minus, v) == ConstraintStatus::kOk);
    const Eigen::Matrix<double, E::kNc, 1> gamma_minus = eval.c.gamma;
    const Eigen::Matrix<double, E::kNc, 1> Jv_minus = eval.c.J * v;
    const Eigen::Matrix<double, E::kNc, 1> fd_J = (gamma_plus - gamma_minus) / (2 * eps);
    const Eigen::Matrix<double, E::kNc, 1> fd_Jdot = (Jv_plus - Jv_minus) / (2 * eps);
    worst_J = std::fmax(worst_J, (fd_J - Jv).cwiseAbs().maxCoeff() / std::fmax(1.0, Jv.cwiseAbs().maxCoeff()));
    worst_Jdot = std::fmax(worst_Jdot, (fd_Jdot - Jdot_v).cwiseAbs().maxCoeff() /
                                           std::fmax(1.0, Jdot_v.cwiseAbs().maxCoeff()));
  }
}

Eigen::Vector3d site_W(const mjModel* m, const mjData* d, const char* name) {
  const int id = mj_name2id(m, mjOBJ_SITE, name);
  return Eigen::Vector3d(d->site_xpos[3 * id], d->site_xpos[3 * id + 1], d->site_xpos[3 * id + 2]);
}

}  // namespace

TEST_GROUP(CassieConstraints){};

TEST(CassieConstraints, JacobianAndDriftMatchFiniteDifferencesFullModel) {
  CassieFullModel model;
  CHECK(make_cassie_full_model(model) == ModelStatus::kOk);
  double wJ = 0, wJd = 0;
  finite_difference_errors<CassieModelKind::kFull, CassieDomain::kDoubleSupport>(model, 40, wJ, wJd);
  std::printf("\n[full DS] worst relative FD error J v %.3g, Jdot v %.3g\n", wJ, wJd);
  CHECK(wJ < 1e-7);
  CHECK(wJd < 1e-6);
  finite_difference_errors<CassieModelKind::kFull, CassieDomain::kSingleSupportRight>(model, 20, wJ, wJd);
  CHECK(wJ < 1e-7);
  CHECK(wJd < 1e-6);
}

TEST(CassieConstraints, JacobianAndDriftMatchFiniteDifferencesSimpleModel) {
  CassieSimpleModel model;
  CHECK(make_cassie_simple_model(model) == ModelStatus::kOk);
  double wJ = 0, wJd = 0;
  finite_difference_errors<CassieModelKind::kSimple, CassieDomain::kDoubleSupport>(model, 40, wJ, wJd);
  std::printf("\n[simple DS] worst relative FD error J v %.3g, Jdot v %.3g\n", wJ, wJd);
  CHECK(wJ < 1e-7);
  CHECK(wJd < 1e-6);
  finite_difference_errors<CassieModelKind::kSimple, CassieDomain::kSingleSupportLeft>(model, 20, wJ, wJd);
  CHECK(wJ < 1e-7);
  CHECK(wJd < 1e-6);
}

TEST(CassieConstraints, ValuesMatchMujocoSitesOfTheReducedModel) {
  CassieFullModel model;
  CHECK(make_cassie_full_model(model) == ModelStatus::kOk);
  const CassieConstraintGeometry geometry = make_cassie_constraint_geometry();
  Eval<CassieModelKind::kFull, CassieDomain::kDoubleSupport> eval{model, geometry, {}, {}};
  dynamics_test::MujocoReference mj(host_sim::cassie_full_reduced_mjcf());
  CHECK_TEXT(mj.ok(), mj.error().c_str());
  std::mt19937 rng(5);
  double worst = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::Matrix<double, 23, 1> q;
    Eigen::Matrix<double, 22, 1> v;
    dynamics_test::random_cassie_state<CassieModelKind::kFull>(rng, q, v);
    CHECK(eval.at(q, v) == ConstraintStatus::kOk);
    mj.evaluate(q.data(), v.data());
    const char* toe[2] = {"left-toe", "right-toe"};
    const char* heel[2] = {"left-heel", "right-heel"};
    const char* ball[2] = {"left-achilles-ball", "right-achilles-ball"};
    const char* heel_point[2] = {"left-achilles-heel-point", "right-achilles-heel-point"};
    for (int s = 0; s < 2; ++s) {
      const Eigen::Vector3d t = site_W(mj.model(), mj.data(), toe[s]);
      const Eigen::Vector3d h = site_W(mj.model(), mj.data(), heel[s]);
      const Eigen::Vector3d d = (h - t).normalized();
      const int row = 5 * s;
      worst = std::fmax(worst, (eval.c.gamma.segment<3>(row) - 0.5 * (t + h)).cwiseAbs().maxCoeff());
      worst = std::fmax(worst, std::fabs(eval.c.gamma(row + 3) - d.z()));
      worst = std::fmax(worst, std::fabs(eval.c.gamma(row + 4) - std::atan2(d.y(), d.x())));
      const double gamma_f = (site_W(mj.model(), mj.data(), heel_point[s]) - site_W(mj.model(), mj.data(), ball[s])).norm() -
                             cassie::kAchillesRodLength_m;
      worst = std::fmax(worst, std::fabs(eval.c.gamma(10 + s) - gamma_f));
    }
  }
  CHECK(worst < 1e-12);
}

TEST(CassieConstraints, AchillesLoopClosesAtTheModelReferencePose) {
  CassieFullModel model;
  CHECK(make_cassie_full_model(model) == ModelStatus::kOk);
  const CassieConstraintGeometry geometry = make_cassie_constraint_geometry();
  Eval<CassieModelKind::kFull, CassieDomain::kSingleSupportLeft> eval{model, geometry, {}, {}};
  Eigen::Matrix<double, 23, 1> q = Eigen::Matrix<double, 23, 1>::Zero();
  q(3) = 1.0;
  for (int i = 1; i < model.num_bodies; ++i) q(model.bodies[i].q_index) = model.bodies[i].q_offset;
  CHECK(eval.at(q, Eigen::Matrix<double, 22, 1>::Zero()) == ConstraintStatus::kOk);
  DOUBLES_EQUAL(0.0, eval.c.gamma(5), 1e-12);
  DOUBLES_EQUAL(0.0, eval.c.gamma(6), 1e-12);
}

TEST(CassieConstraints, SimpleModelKneeTarsusRelationIsThirteenDegreesAtTheInitialPose) {
  const CassieConstraintGeometry geometry = make_cassie_constraint_geometry();
  DOUBLES_EQUAL(13.0, geometry.knee_plus_tarsus_rad[0] * 180.0 / M_PI, 0.05);  // paper Γ_s: 13°
  DOUBLES_EQUAL(geometry.knee_plus_tarsus_rad[0], geometry.knee_plus_tarsus_rad[1], 1e-15);
}

TEST(CassieConstraints, VerticalSoleLineIsReported) {
  CassieFullModel model;
  CHECK(make_cassie_full_model(model) == ModelStatus::kOk);
  const CassieConstraintGeometry geometry = make_cassie_constraint_geometry();
  Eval<CassieModelKind::kFull, CassieDomain::kSingleSupportLeft> eval{model, geometry, {}, {}};
  std::mt19937 rng(1);
  Eigen::Matrix<double, 23, 1> q;
  Eigen::Matrix<double, 22, 1> v;
  dynamics_test::random_cassie_state<CassieModelKind::kFull>(rng, q, v);
  CHECK(eval.at(q, v) == ConstraintStatus::kOk);
  // Rotate the whole robot so that the left sole line points straight up.
  const int foot = cassie_body<CassieModelKind::kFull>(cassie::LegSide::kLeft, cassie::kFoot);
  const Eigen::Vector3d d = eval.kin.R_WB[foot] * geometry.sole_axis_foot[0];
  const Eigen::Quaterniond align = Eigen::Quaterniond::FromTwoVectors(d, Eigen::Vector3d::UnitZ());
  const Eigen::Quaterniond base = align * Eigen::Quaterniond(q(3), q(4), q(5), q(6));
  q(3) = base.w();
  q(4) = base.x();
  q(5) = base.y();
  q(6) = base.z();
  CHECK(eval.at(q, v) == ConstraintStatus::kSoleLineVertical);
}

TEST(CassieConstraints, CoincidentAchillesAnchorsAreReported) {
  CassieFullModel model;
  CHECK(make_cassie_full_model(model) == ModelStatus::kOk);
  const CassieConstraintGeometry geometry = make_cassie_constraint_geometry();
  Eval<CassieModelKind::kFull, CassieDomain::kSingleSupportLeft> eval{model, geometry, {}, {}};
  std::mt19937 rng(2);
  Eigen::Matrix<double, 23, 1> q;
  Eigen::Matrix<double, 22, 1> v;
  dynamics_test::random_cassie_state<CassieModelKind::kFull>(rng, q, v);
  CHECK(eval.at(q, v) == ConstraintStatus::kOk);
  const int hp = cassie_body<CassieModelKind::kFull>(cassie::LegSide::kLeft, cassie::kHipPitch);
  const int hs = cassie_body<CassieModelKind::kFull>(cassie::LegSide::kLeft, cassie::kHeelSpring);
  const Eigen::Vector3d p_heel = point_position_W(eval.kin, hs, Eigen::Vector3d(geometry.achilles_point_heel_spring_m[0]));
  const Eigen::Vector3d ball_at_heel = eval.kin.R_WB[hp].transpose() * (p_heel - eval.kin.p_WB[hp]);
  CHECK(achilles_row(model, eval.kin, hp, hs, ball_at_heel, geometry.achilles_point_heel_spring_m[0], 0.5, 0, eval.c) ==
        ConstraintStatus::kAchillesRodDegenerate);
}
