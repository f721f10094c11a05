// Parameter table: the mirrored right leg against every right-leg row of the facts file (typed
// here from cassie_model_facts.md, an independent transcription), the total mass, the derived
// loop-closure points against MuJoCo's compiled eq_data, and the lumped reduced trees.
#include <cmath>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "algorithms/cassie/loop_closure_points.hpp"
#include "algorithms/cassie/reduced_model_tree.hpp"

#include "CppUTest/TestHarness.h"

using namespace cassie;

namespace {

struct FactsRow {
  int body;
  Vec3 pos;
  Quat quat;  // compiled (6 digits)
  Vec3 com;
  SymInertia inertia;
};

// Right-leg rows: facts "Bodies as written" (pos, COM, fullinertia) and "Compiled bodies" (quat).
const FactsRow kFactsRight[kNumLegBodies] = {
    {kBodyHipRoll, {0.021, -0.135, 0}, {0.707107, 0, 0.707107, 0}, {-0.01793, 0.0001, -0.04428},
     {0.003431, 0.003793, 0.002135, 6.65e-07, -0.00084, -3.99e-06}},
    {kBodyHipYaw, {0, 0, -0.07}, {0.707107, 0, -0.707107, 0}, {0, 1e-05, -0.034277},
     {0.002443, 0.002803, 0.000842, 4e-08, 2.462e-07, 2.71e-08}},
    {kBodyHipPitch, {0, 0, -0.09}, {-0.5, -0.5, -0.5, 0.5}, {0.05946, 5e-05, 0.03581},
     {0.010898, 0.029714, 0.030257, -0.0002669, 5.721e-05, -9.17e-06}},
    {kBodyAchillesRod, {0, 0, -0.045}, {0.946514, 0.014507, -0.042981, -0.319458}, {0.24719, 0, 0},
     {3.754e-06, 0.004487, 0.004488, -3.74e-08, 1.61e-08, 0}},
    {kBodyKnee, {0.12, 0, -0.0045}, {0.923880, 0, 0, -0.382683}, {0.023, 0.03207, 0.002181},
     {0.001376, 0.0010335, 0.0021637, -0.00039744, 4.085e-05, 5.374e-05}},
    {kBodyKneeSpring, {0.06068, 0.08241, 0}, {1, 0, 0, 0}, {0.0836, 0.0034, 0},
     {5.215e-05, 0.00041205, 0.0003669, 6.87e-06, 0, 0}},
    {kBodyShin, {0.06068, 0.04741, 0}, {1, 0, 0, 0}, {0.18338, 0.001169, -0.0002123},
     {0.00035939, 0.014728, 0.014707, -0.00020981, -2.266e-05, 1.2e-07}},
    {kBodyTarsus, {0.43476, 0.02, 0}, {0.874620, 0, 0, 0.484810}, {0.11046, -0.03058, 0.00131},
     {0.00039238, 0.013595, 0.013674, 0.00023651, 4.987e-05, 4.82e-06}},
    {kBodyHeelSpring, {-0.01269, -0.03059, -0.00092}, {0.209355, -0.010861, 0.037556, 0.977058},
     {0.081, 0.0022, 0}, {2.959e-05, 0.00022231, 0.0002007, 7.15e-06, 6e-07, -1e-07}},
    {kBodyFootCrank, {0.058, -0.034, -0.02275}, {1, 0, 0, 0}, {0.00493, 2e-05, 0.00215},
     {2.6941e-05, 4.9621e-05, 6.3362e-05, -2.1e-09, 3.9623e-06, 1.09e-08}},
    {kBodyPlantarRod, {0.055, 0, 0.00791}, {1, 0, 0, 0}, {0.17792, 0, 0},
     {2.779e-06, 0.001774, 0.001775, -2.34e-08, 8.1e-09, 0}},
    {kBodyFoot, {0.408, -0.04, 0}, {1, 0, 0, 0}, {0.00474, 0.02748, 0.00014},
     {0.00017388, 0.00016793, 0.00033261, 0.00011814, -1.36e-06, 4e-07}},
};

void check_vec(const Vec3& expected, const Vec3& actual, double tol) {
  DOUBLES_EQUAL(expected.x, actual.x, tol);
  DOUBLES_EQUAL(expected.y, actual.y, tol);
  DOUBLES_EQUAL(expected.z, actual.z, tol);
}

double total_tree_mass_full() {
  double m = kPelvisInertial.mass_kg;
  for (LegSide s : {LegSide::kLeft, LegSide::kRight}) {
    const FullLegTree t = full_model_leg(s);
    for (const TreeBody& b : t.body) m += b.inertial.mass_kg;
  }
  return m;
}

}  // namespace

TEST_GROUP(CassieParameters){};

TEST(CassieParameters, MirroredRightLegMatchesEveryFactsRow) {
  const LegTable right = leg_table(LegSide::kRight);
  for (const FactsRow& row : kFactsRight) {
    const BodyParams& b = right.body[row.body];
    check_vec(row.pos, b.pos_m, 1e-15);
    DOUBLES_EQUAL(row.quat.w, b.quat.w, 1e-6);
    DOUBLES_EQUAL(row.quat.x, b.quat.x, 1e-6);
    DOUBLES_EQUAL(row.quat.y, b.quat.y, 1e-6);
    DOUBLES_EQUAL(row.quat.z, b.quat.z, 1e-6);
    // Known source deviation: right-hip-roll COM y is +0.0001 in the XML (mirror gives −0.0001).
    Vec3 com = row.com;
    if (row.body == kBodyHipRoll) com.y = -com.y;
    check_vec(com, b.inertial.com_m, 1e-15);
    DOUBLES_EQUAL(row.inertia.xx, b.inertial.inertia.xx, 1e-15);
    DOUBLES_EQUAL(row.inertia.yy, b.inertial.inertia.yy, 1e-15);
    DOUBLES_EQUAL(row.inertia.zz, b.inertial.inertia.zz, 1e-15);
    DOUBLES_EQUAL(row.inertia.xy, b.inertial.inertia.xy, 1e-15);
    DOUBLES_EQUAL(row.inertia.xz, b.inertial.inertia.xz, 1e-15);
    DOUBLES_EQUAL(row.inertia.yz, b.inertial.inertia.yz, 1e-15);
  }
}

TEST(CassieParameters, MirroredRightJointRangesMatchFacts) {
  const LegTable right = leg_table(LegSide::kRight);
  // facts "Compiled joints", right leg, radians
  DOUBLES_EQUAL(-0.39270, right.body[kBodyHipRoll].range_lo_rad, 1e-5);
  DOUBLES_EQUAL(0.26180, right.body[kBodyHipRoll].range_hi_rad, 1e-5);
  DOUBLES_EQUAL(-0.39270, right.body[kBodyHipYaw].range_lo_rad, 1e-5);
  DOUBLES_EQUAL(0.39270, right.body[kBodyHipYaw].range_hi_rad, 1e-5);
  DOUBLES_EQUAL(-0.87266, right.body[kBodyHipPitch].range_lo_rad, 1e-5);
  DOUBLES_EQUAL(1.39626, right.body[kBodyHipPitch].range_hi_rad, 1e-5);
  DOUBLES_EQUAL(-2.86234, right.body[kBodyKnee].range_lo_rad, 1e-5);
  DOUBLES_EQUAL(-0.64577, right.body[kBodyKnee].range_hi_rad, 1e-5);
  DOUBLES_EQUAL(-0.78540, right.body[kBodyKnee].ref_rad, 1e-5);
  DOUBLES_EQUAL(1.01229, right.body[kBodyTarsus].ref_rad, 1e-5);
  DOUBLES_EQUAL(0.87266, right.body[kBodyTarsus].range_lo_rad, 1e-5);
  DOUBLES_EQUAL(2.96706, right.body[kBodyTarsus].range_hi_rad, 1e-5);
  DOUBLES_EQUAL(-2.44346, right.body[kBodyFoot].range_lo_rad, 1e-5);
  DOUBLES_EQUAL(-0.52360, right.body[kBodyFoot].range_hi_rad, 1e-5);
  CHECK_FALSE(right.body[kBodyHeelSpring].limited);
  DOUBLES_EQUAL(-0.0045, initial_leg_angle(LegSide::kRight, kHipRoll), 1e-15);
}

TEST(CassieParameters, TotalMassIs33312Grams) {
  double m = kPelvisInertial.mass_kg;
  for (LegSide s : {LegSide::kLeft, LegSide::kRight}) {
    const LegTable t = leg_table(s);
    for (const BodyParams& b : t.body) m += b.inertial.mass_kg;
  }
  DOUBLES_EQUAL(33.312, m, 1e-12);
  DOUBLES_EQUAL(kTotalMass_kg, m, 1e-12);
}

TEST(CassieParameters, LoopPointsMatchMujocoCompiledConnectData) {
  // facts "Closed kinematic loops" (compiled eq_data, 6 digits)
  check_vec({0.119434, -0.008663, -0.001568}, achilles_point_in_heel_spring(LegSide::kLeft), 1e-6);
  check_vec({0.119434, -0.008663, 0.001568}, achilles_point_in_heel_spring(LegSide::kRight), 1e-6);
  check_vec({0.055120, 0.006000, 0.014840}, plantar_point_in_foot(LegSide::kLeft), 1e-6);
  check_vec({0.055120, 0.006000, -0.014840}, plantar_point_in_foot(LegSide::kRight), 1e-6);
}

TEST(CassieParameters, CollisionCapsulesMirrorToFactsRightRows) {
  // Right rows of facts "Contact / collision geometry": pos/quat/size → segment, computed here.
  struct Row {
    Vec3 pos;
    Quat quat;
    double half;
  };
  const Row right[kNumLegCollisionGeoms] = {
      {{0.06, 0, 0.03775}, {0.720234, 0, -0.693731, 0}, 0.0600422},
      {{0.21738, 0.01, 0}, {0.707107, 0.032494, -0.706360, 0}, 0.21761},
      {{0.197655, -0.035295, -0.00046}, {0.706333, -0.015830, -0.707702, 0}, 0.210398},
      {{0.0084625, 0.041199, 0}, {0.707107, -0.454520, -0.541675, 0}, 0.08},
  };
  for (int g = 0; g < kNumLegCollisionGeoms; ++g) {
    const Segment s = capsule_segment(kLeftLegCollisionGeoms[g], LegSide::kRight);
    const Quat q = right[g].quat;
    const Vec3 axis = {2 * (q.x * q.z + q.w * q.y), 2 * (q.y * q.z - q.w * q.x),
                       1 - 2 * (q.x * q.x + q.y * q.y)};
    const Vec3 a = right[g].pos - right[g].half * axis;
    const Vec3 b = right[g].pos + right[g].half * axis;
    // A capsule is symmetric: the end points may come in either order.
    const Vec3 d1 = s.from - a;
    const Vec3 d2 = s.from - b;
    const Vec3& other = dot(d1, d1) < dot(d2, d2) ? b : a;
    const Vec3& same = dot(d1, d1) < dot(d2, d2) ? a : b;
    check_vec(same, s.from, 2e-6);
    check_vec(other, s.to, 2e-6);
  }
  // Foot capsule end points = the heel/toe sites of the facts (pos − h z is the heel end).
  const Segment foot = capsule_segment(kLeftLegCollisionGeoms[3]);
  check_vec(kFootHeel_foot_m, foot.from, 2e-6);
  check_vec(kFootToe_foot_m, foot.to, 2e-6);
}

TEST(CassieParameters, ReducedTreesKeepTotalMass) {
  DOUBLES_EQUAL(33.312, total_tree_mass_full(), 1e-12);
  double m = kPelvisInertial.mass_kg;
  for (LegSide s : {LegSide::kLeft, LegSide::kRight}) {
    const SimpleLegTree t = simple_model_leg(s);
    for (const TreeBody& b : t.body) m += b.inertial.mass_kg;
  }
  DOUBLES_EQUAL(33.312, m, 1e-12);
}

TEST(CassieParameters, LumpingPreservesFirstAndSecondMomentAboutParentOrigin) {
  // Hip-pitch + achilles rod, checked against the moments computed independently: total mass
  // moment Σ m c and the inertia about the body origin Σ (I_c + m S(c)).
  const LegTable t = leg_table(LegSide::kLeft);
  const Inertial lumped = hip_pitch_with_achilles(LegSide::kLeft);
  const BodyParams& hp = t.body[kBodyHipPitch];
  const BodyParams& rod = t.body[kBodyAchillesRod];
  const Mat3 r = to_matrix(rod.quat);
  const Vec3 c_rod = rod.pos_m + r * rod.inertial.com_m;
  const Vec3 first = hp.inertial.mass_kg * hp.inertial.com_m + rod.inertial.mass_kg * c_rod;
  check_vec(first, lumped.mass_kg * lumped.com_m, 1e-15);
  const SymInertia about_origin_expected =
      hp.inertial.inertia + point_mass_inertia(hp.inertial.mass_kg, hp.inertial.com_m) +
      rotate_inertia(r, rod.inertial.inertia) + point_mass_inertia(rod.inertial.mass_kg, c_rod);
  const SymInertia about_origin =
      lumped.inertia + point_mass_inertia(lumped.mass_kg, lumped.com_m);
  DOUBLES_EQUAL(about_origin_expected.xx, about_origin.xx, 1e-15);
  DOUBLES_EQUAL(about_origin_expected.yy, about_origin.yy, 1e-15);
  DOUBLES_EQUAL(about_origin_expected.zz, about_origin.zz, 1e-15);
  DOUBLES_EQUAL(about_origin_expected.xy, about_origin.xy, 1e-15);
  DOUBLES_EQUAL(about_origin_expected.xz, about_origin.xz, 1e-15);
  DOUBLES_EQUAL(about_origin_expected.yz, about_origin.yz, 1e-15);
}

TEST(CassieParameters, ActuatorDerivedLimitsMatchFacts) {
  DOUBLES_EQUAL(112.5, joint_torque_limit_Nm(kLegActuators[0]), 1e-12);
  DOUBLES_EQUAL(195.2, joint_torque_limit_Nm(kLegActuators[2]), 1e-12);
  DOUBLES_EQUAL(45.0, joint_torque_limit_Nm(kLegActuators[4]), 1e-12);
  DOUBLES_EQUAL(6.1e-5, rotor_inertia_kgm2(kLegActuators[0]), 1e-12);
  DOUBLES_EQUAL(3.65e-4, rotor_inertia_kgm2(kLegActuators[3]), 1e-12);
  DOUBLES_EQUAL(4.9e-6, rotor_inertia_kgm2(kLegActuators[4]), 1e-12);
  DOUBLES_EQUAL(6.07, joint_speed_full_torque_rad_s(kLegActuators[0]), 0.005);
  DOUBLES_EQUAL(8.51, joint_speed_zero_torque_rad_s(kLegActuators[3]), 0.005);
  DOUBLES_EQUAL(5.76, joint_speed_full_torque_rad_s(kLegActuators[4]), 0.005);
}

TEST(CassieParameters, CompileTimeSinCosAreAccurate) {
  for (double x = -3.1; x <= 3.1; x += 0.01) {
    DOUBLES_EQUAL(std::sin(x), ct_sin(x), 1e-15);
    DOUBLES_EQUAL(std::cos(x), ct_cos(x), 1e-15);
  }
}

// Compile-time use (the table is usable in constant expressions).
static_assert(leg_table(LegSide::kRight).body[kBodyHipRoll].pos_m.y == -0.135, "mirror");
static_assert(q_index(LegSide::kRight, kFoot) == 22 && v_index(LegSide::kRight, kFoot) == 21, "layout");
