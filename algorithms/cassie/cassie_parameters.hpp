#pragma once
// The one parameter table of the Cassie model (paper Sec. II-A; numbers from
// shared/reference/cassie_model_facts.md, which transcribes Agility's cassie-mujoco-sim
// `model/cassie.xml` and what MuJoCo 2.2.2 compiles from it). Nothing else in the project restates
// these numbers: kinematics, dynamics, the generated MJCF and the firmware all read them from here.
//
// Conventions
//  - SI units, radians. Every body frame is given in its parent: position p_PB [m] and unit
//    quaternion q_PB (w x y z). Hinge joints rotate about the body's local z axis through the body
//    origin; at joint angle θ the body sits at q_PB ⊗ Rz(θ − ref) (MuJoCo's `ref` convention).
//  - Inertia: mass [kg], COM in body axes [m], full inertia about the COM in body axes [kg m^2].
//  - Only the LEFT leg is typed. The right leg is its mirror image about the pelvis x-z plane,
//    produced by mirror_body() below (constexpr); tests/algorithms/cassie/test_cassie_parameters.cpp
//    checks every right-leg row of the facts file against it.
//
// Mirroring rule. Each body b has a local mirror axis k_b: y for the pelvis, hip-roll and hip-yaw,
// z for hip-pitch and every body below it. With M_b = diag(±1) flipping that axis,
//     p'_PB = M_P p_PB,   R'_PB = M_P R_PB M_B,   c' = M_B c,   I' = M_B I M_B.
// In quaternions, M R M for one reflection M_k keeps the k component of (x, y, z) and negates the
// other two; when M_P ≠ M_B, M_P M_B is a half turn about the third axis e, so
// q' = mirror_k_P(q) ⊗ (0, e). A hinge about z in a y-mirrored body has θ' = −θ (range [lo, hi]
// becomes [−hi, −lo]); in a z-mirrored body the angle is unchanged. A ball joint in a z-mirrored
// body maps (w, x, y, z) → (w, −x, −y, z).
//
// Deviations of the source from an exact mirror (the generated models use the mirrored value):
//  - right-hip-roll COM y: the XML has +0.0001 on both sides; mirrored right value is −0.0001.
//  - right initial achilles-rod quaternion: the sim's init qpos is (0.9786, 0.00386, −0.01524,
//    −0.2051); the mirror of the left (0.9785, −0.0164, 0.01787, −0.2049) is
//    (0.9785, 0.0164, −0.01787, −0.2049). Both close the loop only to a few mm (facts file).
//  Everything else (positions, quaternions, COMs, inertias, ranges, connect points, collision
//  geoms) agrees with the facts' right-leg rows to their printed precision.
#include "algorithms/cassie/constexpr_spatial.hpp"

namespace cassie {

constexpr double kPi = 3.14159265358979323846;
constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }

enum class LegSide : int { kLeft = 0, kRight = 1 };

// ---------------------------------------------------------------------------------------------
// Generalized coordinates of the paper's 22-DOF full model (Sec. II-A-1), shared by all code.
//
// q ∈ R^23 (nq), v ∈ R^22 (nv, = the 22 DOF):
//   q[0..2]  p_WB: pelvis origin in world [m]
//   q[3..6]  q_WB: pelvis orientation, unit quaternion w x y z (world-from-pelvis)
//   q[7..14] left leg, q[15..22] right leg, each in LegJoint order below [rad]
//   v[0..2]  ṗ_WB in world axes [m/s]  (v_WB_W)
//   v[3..5]  ω_WB expressed in pelvis axes [rad/s]  (w_WB_B), so q̇_WB = ½ q_WB ⊗ (0, ω)
//   v[6..13] left leg joint rates, v[14..21] right leg joint rates [rad/s]
// This is exactly MuJoCo's layout for three world slide joints + a ball joint (or a free joint)
// followed by the leg hinges, which is how host_sim/model/ writes the reduced models.
//
// Per-leg order: hip roll, hip yaw, hip pitch, knee, shin (knee spring), tarsus, heel spring, foot.
// (The paper's list (eq. q^i) prints θ_hp before θ_hy; we use the kinematic-tree order, which is
// also the order of the MuJoCo model.) Signs are those of the MuJoCo model (facts file).
// ---------------------------------------------------------------------------------------------
enum LegJoint : int {
  kHipRoll = 0,
  kHipYaw = 1,
  kHipPitch = 2,
  kKnee = 3,
  kShin = 4,
  kTarsus = 5,
  kHeelSpring = 6,
  kFoot = 7,
  kNumLegJoints = 8
};

constexpr int kFullNq = 23;
constexpr int kFullNv = 22;
constexpr int kQBasePos = 0;
constexpr int kQBaseQuat = 3;
constexpr int kVBaseLin = 0;
constexpr int kVBaseAng = 3;
constexpr int kQLegStart[2] = {7, 15};
constexpr int kVLegStart[2] = {6, 14};
constexpr int q_index(LegSide side, LegJoint j) { return kQLegStart[static_cast<int>(side)] + j; }
constexpr int v_index(LegSide side, LegJoint j) { return kVLegStart[static_cast<int>(side)] + j; }

// Active/passive split of paper eq. (activeJacobian): 7 active coordinates per leg (joints that
// carry a torque: 5 motors and 2 springs) and the passive tarsus.
constexpr int kNumActive = 7;
constexpr LegJoint kActiveJoints[kNumActive] = {kHipRoll, kHipYaw, kHipPitch, kKnee,
                                                kShin,    kHeelSpring, kFoot};
constexpr LegJoint kPassiveJoint = kTarsus;

// Simple model (paper Sec. II-A-3, "simple model"): shin and heel spring rigid (welded at 0).
// q ∈ R^19, v ∈ R^18; per leg hip roll, hip yaw, hip pitch, knee, tarsus, foot.
enum SimpleLegJoint : int {
  kSimpleHipRoll = 0,
  kSimpleHipYaw = 1,
  kSimpleHipPitch = 2,
  kSimpleKnee = 3,
  kSimpleTarsus = 4,
  kSimpleFoot = 5,
  kNumSimpleLegJoints = 6
};
constexpr int kSimpleNq = 19;
constexpr int kSimpleNv = 18;
constexpr int kSimpleQLegStart[2] = {7, 13};
constexpr int kSimpleVLegStart[2] = {6, 12};
// Full-model joint of each simple-model joint.
constexpr LegJoint kSimpleToFull[kNumSimpleLegJoints] = {kHipRoll, kHipYaw, kHipPitch,
                                                         kKnee,    kTarsus, kFoot};

// ---------------------------------------------------------------------------------------------
// Body table
// ---------------------------------------------------------------------------------------------
enum class JointKind : int { kNone, kHinge, kBall };
enum class MirrorAxis : int { kX = 0, kY = 1, kZ = 2 };

// The 12 bodies of one leg of the simulation model (facts "Bodies as written"), in XML order.
enum LegBody : int {
  kBodyHipRoll = 0,
  kBodyHipYaw = 1,
  kBodyHipPitch = 2,
  kBodyAchillesRod = 3,
  kBodyKnee = 4,
  kBodyKneeSpring = 5,
  kBodyShin = 6,
  kBodyTarsus = 7,
  kBodyHeelSpring = 8,
  kBodyFootCrank = 9,
  kBodyPlantarRod = 10,
  kBodyFoot = 11,
  kNumLegBodies = 12
};
constexpr int kParentPelvis = -1;

struct Inertial {
  double mass_kg;
  Vec3 com_m;           // body frame
  SymInertia inertia;   // about the COM, body axes [kg m^2]
};

struct BodyParams {
  const char* name;     // MuJoCo name without the "left-"/"right-" prefix
  int parent;           // LegBody index, or kParentPelvis
  Vec3 pos_m;           // origin in the parent frame
  Quat quat;            // orientation in the parent (w x y z), normalised
  MirrorAxis mirror;    // local mirror axis (see the rule above)
  JointKind joint;
  double ref_rad;       // joint value at which the body sits at pos/quat (MuJoCo ref)
  bool limited;
  double range_lo_rad;
  double range_hi_rad;
  double stiffness_Nm_per_rad;  // as in the MuJoCo model; springs: use SpringConfig instead
  double damping_Nms_per_rad;   // as in the MuJoCo model
  double armature_kgm2;         // reflected rotor inertia (gear² × rotor inertia), joint side
  Inertial inertial;
};

// Pelvis (facts "Bodies as written" row cassie-pelvis). Its joint is the floating base.
constexpr double kPelvisInitialHeight_m = 1.01;  // facts: body pos 0 0 1.01, slide-z ref 1.01
constexpr Inertial kPelvisInertial = {
    10.33, {0.05066, 0.000346, 0.02841},  // facts: mass, COM
    {0.085821, 0.049222, 0.08626, 1.276e-05, -0.00016022, -0.000414}};  // facts: fullinertia
constexpr MirrorAxis kPelvisMirror = MirrorAxis::kY;

// Left leg. Positions, masses, COMs, inertias: facts "Bodies as written". Quaternions: the facts'
// `xyaxes` normalised exactly as MuJoCo does (x normalised, y orthogonalised to x and normalised,
// z = x × y), evaluated in double precision; they agree with the facts' compiled quaternions to
// their 6 printed digits. Joints: facts "Joints as written" (degrees in the XML → rad here).
constexpr BodyParams kLeftLeg[kNumLegBodies] = {
    // hip-roll: xyaxes 0 0 -1 0 1 0 → (0.707107, 0, 0.707107, 0); range -15..22.5 deg,
    // damping 1, armature 0.038125
    {"hip-roll", kParentPelvis, {0.021, 0.135, 0.0},
     {0.70710678118654757, 0.0, 0.70710678118654746, 0.0}, MirrorAxis::kY, JointKind::kHinge, 0.0,
     true, deg_to_rad(-15.0), deg_to_rad(22.5), 0.0, 1.0, 0.038125,
     {1.82, {-0.01793, 0.0001, -0.04428},
      {0.003431, 0.003793, 0.002135, -6.65e-07, -0.00084, 3.99e-06}}},
    // hip-yaw: xyaxes 0 0 1 0 1 0; range ±22.5 deg, damping 1, armature 0.038125
    {"hip-yaw", kBodyHipRoll, {0.0, 0.0, -0.07},
     {0.70710678118654757, 0.0, -0.70710678118654746, 0.0}, MirrorAxis::kY, JointKind::kHinge, 0.0,
     true, deg_to_rad(-22.5), deg_to_rad(22.5), 0.0, 1.0, 0.038125,
     {1.171, {0.0, -1e-05, -0.034277},
      {0.002443, 0.002803, 0.000842, -4e-08, 2.462e-07, -2.71e-08}}},
    // hip-pitch: xyaxes 0 0 -1 1 0 0 → (-0.5, -0.5, -0.5, 0.5); range -50..80 deg, damping 1,
    // armature 0.09344
    {"hip-pitch", kBodyHipYaw, {0.0, 0.0, -0.09}, {-0.5, -0.5, -0.5, 0.5}, MirrorAxis::kZ,
     JointKind::kHinge, 0.0, true, deg_to_rad(-50.0), deg_to_rad(80.0), 0.0, 1.0, 0.09344,
     {5.52, {0.05946, 5e-05, -0.03581},
      {0.010898, 0.029714, 0.030257, -0.0002669, -5.721e-05, 9.17e-06}}},
    // achilles-rod: xyaxes 0.7922 -0.60599 -0.072096 0.60349 0.79547 -0.054922; ball joint,
    // damping 0.01, unlimited
    {"achilles-rod", kBodyHipPitch, {0.0, 0.0, 0.045},
     {0.94651416021870705, -0.014506509649475819, 0.042981045533731256, -0.31945756433068345},
     MirrorAxis::kZ, JointKind::kBall, 0.0, false, 0.0, 0.0, 0.0, 0.01, 0.0,
     {0.1567, {0.24719, 0.0, 0.0}, {3.754e-06, 0.004487, 0.004488, -3.74e-08, -1.61e-08, 0.0}}},
    // knee: xyaxes 0.70711 -0.70711 0 0.70711 0.70711 0 (−45° about z); range -164..-37 deg,
    // ref -45 deg, damping 1, armature 0.09344
    {"knee", kBodyHipPitch, {0.12, 0.0, 0.0045}, {0.92387953251128685, 0.0, 0.0, -0.38268343236508978},
     MirrorAxis::kZ, JointKind::kHinge, deg_to_rad(-45.0), true, deg_to_rad(-164.0),
     deg_to_rad(-37.0), 0.0, 1.0, 0.09344,
     {0.7578, {0.023, 0.03207, -0.002181},
      {0.001376, 0.0010335, 0.0021637, -0.00039744, -4.085e-05, -5.374e-05}}},
    // knee-spring: no joint (rigid on the knee)
    {"knee-spring", kBodyKnee, {0.06068, 0.08241, 0.0}, {1.0, 0.0, 0.0, 0.0}, MirrorAxis::kZ,
     JointKind::kNone, 0.0, false, 0.0, 0.0, 0.0, 0.0, 0.0,
     {0.186, {0.0836, 0.0034, 0.0}, {5.215e-05, 0.00041205, 0.0003669, 6.87e-06, 0.0, 0.0}}},
    // shin (= knee leaf spring deflection): range ±20 deg, stiffness 1500, damping 0.1
    {"shin", kBodyKnee, {0.06068, 0.04741, 0.0}, {1.0, 0.0, 0.0, 0.0}, MirrorAxis::kZ,
     JointKind::kHinge, 0.0, true, deg_to_rad(-20.0), deg_to_rad(20.0), 1500.0, 0.1, 0.0,
     {0.577, {0.18338, 0.001169, 0.0002123},
      {0.00035939, 0.014728, 0.014707, -0.00020981, 2.266e-05, -1.2e-07}}},
    // tarsus: xyaxes 0.52992 0.84805 0 -0.84805 0.52992 0 (58° about z); range 50..170 deg,
    // ref 58 deg, damping 0.1 (passive)
    {"tarsus", kBodyShin, {0.43476, 0.02, 0.0}, {0.87461961383365094, 0.0, 0.0, 0.48480978857431828},
     MirrorAxis::kZ, JointKind::kHinge, deg_to_rad(58.0), true, deg_to_rad(50.0), deg_to_rad(170.0),
     0.0, 0.1, 0.0,
     {0.782, {0.11046, -0.03058, -0.00131},
      {0.00039238, 0.013595, 0.013674, 0.00023651, -4.987e-05, -4.82e-06}}},
    // heel-spring: xyaxes -0.91211 0.40829 0.036948 -0.40992 -0.90952 -0.068841; unlimited,
    // stiffness 1250, damping 0
    {"heel-spring", kBodyTarsus, {-0.01269, -0.03059, 0.00092},
     {0.20935484064816959, 0.010860571528486592, -0.037555832916006997, 0.97705790928544201},
     MirrorAxis::kZ, JointKind::kHinge, 0.0, false, 0.0, 0.0, 1250.0, 0.0, 0.0,
     {0.126, {0.081, 0.0022, 0.0}, {2.959e-05, 0.00022231, 0.0002007, 7.15e-06, -6e-07, 1e-07}}},
    // foot-crank: range -140..-30 deg, damping 1, passive in the model
    {"foot-crank", kBodyTarsus, {0.058, -0.034, 0.02275}, {1.0, 0.0, 0.0, 0.0}, MirrorAxis::kZ,
     JointKind::kHinge, 0.0, true, deg_to_rad(-140.0), deg_to_rad(-30.0), 0.0, 1.0, 0.0,
     {0.1261, {0.00493, 2e-05, -0.00215},
      {2.6941e-05, 4.9621e-05, 6.3362e-05, -2.1e-09, -3.9623e-06, -1.09e-08}}},
    // plantar-rod: unlimited, no damping
    {"plantar-rod", kBodyFootCrank, {0.055, 0.0, -0.00791}, {1.0, 0.0, 0.0, 0.0}, MirrorAxis::kZ,
     JointKind::kHinge, 0.0, false, 0.0, 0.0, 0.0, 0.0, 0.0,
     {0.1186, {0.17792, 0.0, 0.0}, {2.779e-06, 0.001774, 0.001775, -2.34e-08, -8.1e-09, 0.0}}},
    // foot: range -140..-30 deg, damping 1, armature 0.01225 (foot motor acts here)
    {"foot", kBodyTarsus, {0.408, -0.04, 0.0}, {1.0, 0.0, 0.0, 0.0}, MirrorAxis::kZ,
     JointKind::kHinge, 0.0, true, deg_to_rad(-140.0), deg_to_rad(-30.0), 0.0, 1.0, 0.01225,
     {0.1498, {0.00474, 0.02748, -0.00014},
      {0.00017388, 0.00016793, 0.00033261, 0.00011814, 1.36e-06, -4e-07}}},
};

// Sim-model body of each 22-DOF coordinate (each leg joint's moving body).
constexpr LegBody kJointBody[kNumLegJoints] = {kBodyHipRoll, kBodyHipYaw, kBodyHipPitch,
                                               kBodyKnee,    kBodyShin,   kBodyTarsus,
                                               kBodyHeelSpring, kBodyFoot};

// ---------------------------------------------------------------------------------------------
// Mirroring (constexpr)
// ---------------------------------------------------------------------------------------------
constexpr Vec3 mirror_vec(const Vec3& v, MirrorAxis k) {
  return {k == MirrorAxis::kX ? -v.x : v.x, k == MirrorAxis::kY ? -v.y : v.y,
          k == MirrorAxis::kZ ? -v.z : v.z};
}

// M_k R M_k for one reflection: keep the k component of the vector part, negate the other two.
constexpr Quat mirror_quat_same(const Quat& q, MirrorAxis k) {
  return {q.w, k == MirrorAxis::kX ? q.x : -q.x, k == MirrorAxis::kY ? q.y : -q.y,
          k == MirrorAxis::kZ ? q.z : -q.z};
}

// M_P R M_B (see the rule at the top).
constexpr Quat mirror_quat(const Quat& q, MirrorAxis parent, MirrorAxis body) {
  if (parent == body) return mirror_quat_same(q, parent);
  const int third = 3 - static_cast<int>(parent) - static_cast<int>(body);
  const Quat half_turn = {0.0, third == 0 ? 1.0 : 0.0, third == 1 ? 1.0 : 0.0, third == 2 ? 1.0 : 0.0};
  return mirror_quat_same(q, parent) * half_turn;
}

constexpr SymInertia mirror_inertia(const SymInertia& i, MirrorAxis k) {
  return {i.xx, i.yy, i.zz, k == MirrorAxis::kZ ? i.xy : -i.xy, k == MirrorAxis::kY ? i.xz : -i.xz,
          k == MirrorAxis::kX ? i.yz : -i.yz};
}

constexpr Inertial mirror_inertial(const Inertial& in, MirrorAxis k) {
  return {in.mass_kg, mirror_vec(in.com_m, k), mirror_inertia(in.inertia, k)};
}

constexpr MirrorAxis parent_mirror_axis(const BodyParams* leg, int parent) {
  return parent == kParentPelvis ? kPelvisMirror : leg[parent].mirror;
}

// A hinge about local z in a body mirrored about x or y changes sign; about z it does not.
constexpr bool hinge_angle_flips(MirrorAxis body_axis) { return body_axis != MirrorAxis::kZ; }

// Mirror a hinge angle of a body with the given mirror axis (also right ↔ left, it is an involution).
constexpr double mirror_hinge_angle(double angle_rad, MirrorAxis body_axis) {
  return hinge_angle_flips(body_axis) ? -angle_rad : angle_rad;
}

// Right-leg body from the left-leg description.
constexpr BodyParams mirror_body(const BodyParams& left, MirrorAxis parent_axis) {
  BodyParams r = left;
  r.pos_m = mirror_vec(left.pos_m, parent_axis);
  r.quat = mirror_quat(left.quat, parent_axis, left.mirror);
  r.inertial = mirror_inertial(left.inertial, left.mirror);
  if (left.joint == JointKind::kHinge && hinge_angle_flips(left.mirror)) {
    r.ref_rad = -left.ref_rad;
    r.range_lo_rad = -left.range_hi_rad;
    r.range_hi_rad = -left.range_lo_rad;
  }
  return r;
}

struct LegTable {
  BodyParams body[kNumLegBodies];
};

constexpr LegTable leg_table(LegSide side) {
  LegTable t{};
  for (int b = 0; b < kNumLegBodies; ++b) {
    t.body[b] = side == LegSide::kLeft ? kLeftLeg[b]
                                       : mirror_body(kLeftLeg[b], parent_mirror_axis(kLeftLeg, kLeftLeg[b].parent));
  }
  return t;
}

// Left-leg joint angle → the angle of the same physical pose mirrored onto `side` (identity for
// the left leg). Only hip roll and hip yaw change sign.
constexpr double mirror_joint_angle(LegSide side, LegJoint j, double left_angle_rad) {
  return side == LegSide::kLeft ? left_angle_rad
                                : mirror_hinge_angle(left_angle_rad, kLeftLeg[kJointBody[j]].mirror);
}

constexpr const char* side_prefix(LegSide side) { return side == LegSide::kLeft ? "left-" : "right-"; }

// ---------------------------------------------------------------------------------------------
// Springs: configuration values (stiffness differs between labs; issue 3)
// ---------------------------------------------------------------------------------------------
struct SpringConfig {
  double shin_stiffness_Nm_per_rad;  // knee leaf spring (the `shin` joint)
  double heel_stiffness_Nm_per_rad;  // heel leaf spring
  double shin_damping_Nms_per_rad;
  double heel_damping_Nms_per_rad;
};
// MuJoCo model (facts): shin 1500 / damping 0.1, heel 1250 / damping 0. The default.
constexpr SpringConfig kSpringsMujoco = {1500.0, 1250.0, 0.1, 0.0};
// Reher's hardware code (issue 3): 2300 / 2000 Nm/rad; damping not given, MuJoCo values kept.
constexpr SpringConfig kSpringsReherHardware = {2300.0, 2000.0, 0.1, 0.0};
// UMich (issue 3): 1800 / 1600 Nm/rad; damping not given, MuJoCo values kept.
constexpr SpringConfig kSpringsUmich = {1800.0, 1600.0, 0.1, 0.0};
// Spring rest positions: springref never set → 0 for shin and heel-spring (facts).
constexpr double kShinSpringRest_rad = 0.0;
constexpr double kHeelSpringRest_rad = 0.0;

// ---------------------------------------------------------------------------------------------
// Actuators (facts "Actuators"): motors on hip roll, hip yaw, hip pitch, knee, foot per leg;
// MuJoCo actuator order left 0..4, right 5..9.
// ---------------------------------------------------------------------------------------------
constexpr int kNumMotorsPerLeg = 5;
constexpr int kNumMotors = 10;

struct ActuatorParams {
  const char* name;               // without side prefix; same as the joint name
  LegJoint joint;
  double gear;                    // joint torque = gear × motor torque
  double ctrl_limit_Nm;           // motor-side |ctrl| limit (ctrlrange)
  double no_load_speed_rpm;       // motor side (actuator `user`)
  double agility_torque_limit_Nm; // joint side, Agility core clamp (cassie_out_t torqueLimit)
  double armature_kgm2;           // reflected rotor inertia on the joint (= gear² × rotor inertia)
};
constexpr ActuatorParams kLegActuators[kNumMotorsPerLeg] = {
    {"hip-roll", kHipRoll, 25.0, 4.5, 2900.0, 140.63, 0.038125},
    {"hip-yaw", kHipYaw, 25.0, 4.5, 2900.0, 140.63, 0.038125},
    {"hip-pitch", kHipPitch, 16.0, 12.2, 1300.0, 216.16, 0.09344},
    {"knee", kKnee, 16.0, 12.2, 1300.0, 216.16, 0.09344},
    {"foot", kFoot, 50.0, 0.9, 5500.0, 45.14, 0.01225},
};
// Joint-side torque limit of the sim = gear × ctrl (112.5 / 112.5 / 195.2 / 195.2 / 45 Nm).
constexpr double joint_torque_limit_Nm(const ActuatorParams& a) { return a.gear * a.ctrl_limit_Nm; }
// Rotor inertia on the motor side (facts "Derived": 6.1e-5 / 3.65e-4 / 4.9e-6 kg m^2).
constexpr double rotor_inertia_kgm2(const ActuatorParams& a) { return a.armature_kgm2 / (a.gear * a.gear); }
// Motor no-load speed [rad/s], motor side (303.7 / 136.1 / 575.96).
constexpr double motor_no_load_speed_rad_s(const ActuatorParams& a) {
  return a.no_load_speed_rpm * 2.0 * kPi / 60.0;
}
// Sim motor model τ_lim = clamp(2 ctrlmax (1 − |ω|/ωmax), 0, ctrlmax) (facts): full torque up
// to ωmax/2, zero at ωmax. Joint-side speeds [rad/s]:
constexpr double joint_speed_full_torque_rad_s(const ActuatorParams& a) {
  return 0.5 * motor_no_load_speed_rad_s(a) / a.gear;
}
constexpr double joint_speed_zero_torque_rad_s(const ActuatorParams& a) {
  return motor_no_load_speed_rad_s(a) / a.gear;
}
constexpr int kMotorTorqueDelaySamples = 6;  // facts: 6-sample (3 ms) delay line in the sim
// The same motor model as a torque–speed envelope, joint side: the line through the stall torque
// τ_stall = 2 gear ctrlmax (zero speed) and the no-load speed ω_0 = ωmax / gear (zero torque),
// capped at the peak torque gear ctrlmax:
//     |τ| ≤ min(τ_peak, τ_stall (1 − |ω| / ω_0))
// (facts "Actuators": cassiemujoco.c's clamp(2 ctrlmax (1 − |ω|/ωmax), 0, ctrlmax), written on the
// joint side, where ω_motor = gear ω_joint). Stall 225 / 225 / 390.4 / 390.4 / 90 N·m, no-load
// 12.15 / 8.51 / 11.52 rad/s; the gait optimizer and the gait checker both use it.
constexpr double joint_stall_torque_Nm(const ActuatorParams& a) { return 2.0 * joint_torque_limit_Nm(a); }
constexpr double joint_no_load_speed_rad_s(const ActuatorParams& a) { return joint_speed_zero_torque_rad_s(a); }
// The torque available at joint speed ω [rad/s] (0 beyond the no-load speed).
constexpr double available_joint_torque_Nm(const ActuatorParams& a, double omega_rad_s) {
  const double w = omega_rad_s < 0.0 ? -omega_rad_s : omega_rad_s;
  const double line = joint_stall_torque_Nm(a) * (1.0 - w / joint_no_load_speed_rad_s(a));
  const double peak = joint_torque_limit_Nm(a);
  return line < 0.0 ? 0.0 : (line < peak ? line : peak);
}

// Passive joint damping the reduced models do not carry as joints: the foot crank (damping 1, a
// passive joint of the simulation model, facts) turns with the foot through the plantar rod, at
// θ̇_crank = r θ̇_foot, so it damps the foot by r² b_crank on top of the foot joint's own b. r is
// the plantar four-bar's ratio from the loop geometry (crank hinge on the tarsus, rod hinge on the
// crank, rod length, rod end on the foot: facts "Closed kinematic loops"), 1.0081 at the initial
// foot angle −1.5968 rad and 1.0081–1.0098 over −2.0 … −1.2 rad (tests/gaits/optimizer checks it
// against the geometry). The achilles rod's ball joint (damping 0.01) is left out: at the leg's
// joint rates (≤ 10 rad/s) it is below 0.1 N·m.
constexpr double kFootCrankRateRatio = 1.0081;
// Viscous damping [N·m·s/rad] on leg joint j of the reduced (22- and 18-DOF) models, generalized
// force −b θ̇_j, other than the leaf springs' (SpringConfig, in dynamics::cassie_spring_forces):
// the joint's own from the table (1 on the motor joints, 0.1 on the tarsus) and, on the foot, the
// crank's reflected through the plantar rod (≈ 2.02 in all).
constexpr double reduced_joint_damping_Nms_per_rad(LegJoint j) {
  if (j == kShin || j == kHeelSpring) return 0.0;
  const double b = kLeftLeg[kJointBody[j]].damping_Nms_per_rad;
  if (j != kFoot) return b;
  return b + kFootCrankRateRatio * kFootCrankRateRatio * kLeftLeg[kBodyFootCrank].damping_Nms_per_rad;
}

// ---------------------------------------------------------------------------------------------
// Closed loops (facts "Closed kinematic loops")
// ---------------------------------------------------------------------------------------------
constexpr double kAchillesRodLength_m = 0.5012;  // paper eq. Γ_f; MuJoCo connect anchor
constexpr double kPlantarRodLength_m = 0.35012;  // MuJoCo connect anchor
// Rod ball joint on the hip-pitch body = achilles-rod body origin (left: 0 0 0.045).
// Rod end in the rod frame: (0.5012, 0, 0). Plantar rod end in its frame: (0.35012, 0, 0).
constexpr Vec3 kAchillesRodEnd_rod = {kAchillesRodLength_m, 0.0, 0.0};
constexpr Vec3 kPlantarRodEnd_rod = {kPlantarRodLength_m, 0.0, 0.0};
constexpr double kEqualitySolref[2] = {0.005, 1.0};  // facts: equality solref 0.005 1

// ---------------------------------------------------------------------------------------------
// Initial configuration used by cassie_sim_init() (facts), left leg, in sim-model coordinates.
// Right leg = mirror (see the deviation note at the top).
// ---------------------------------------------------------------------------------------------
struct SimLegConfiguration {
  double hip_roll_rad, hip_yaw_rad, hip_pitch_rad;
  Quat achilles;
  double knee_rad, shin_rad, tarsus_rad, heel_spring_rad, foot_crank_rad, plantar_rod_rad, foot_rad;
};
constexpr SimLegConfiguration kLeftInitialConfiguration = {
    0.0045, 0.0, 0.4973, {0.9785, -0.0164, 0.01787, -0.2049}, -1.1997, 0.0, 1.4267, 0.0,
    -1.5244, 1.5244, -1.5968};
constexpr SimLegConfiguration initial_configuration(LegSide side) {
  SimLegConfiguration c = kLeftInitialConfiguration;
  if (side == LegSide::kRight) {
    c.hip_roll_rad = mirror_hinge_angle(c.hip_roll_rad, kLeftLeg[kBodyHipRoll].mirror);
    c.hip_yaw_rad = mirror_hinge_angle(c.hip_yaw_rad, kLeftLeg[kBodyHipYaw].mirror);
    c.achilles = mirror_quat_same(c.achilles, kLeftLeg[kBodyAchillesRod].mirror);
  }
  return c;
}
// 22-DOF leg coordinates of the initial configuration (LegJoint order).
constexpr double initial_leg_angle(LegSide side, LegJoint j) {
  const SimLegConfiguration c = initial_configuration(side);
  const double v[kNumLegJoints] = {c.hip_roll_rad, c.hip_yaw_rad, c.hip_pitch_rad, c.knee_rad,
                                   c.shin_rad,     c.tarsus_rad,  c.heel_spring_rad, c.foot_rad};
  return v[j];
}

// ---------------------------------------------------------------------------------------------
// Sites and contact geometry (facts "Sensors", "Contact / collision geometry")
// ---------------------------------------------------------------------------------------------
constexpr Vec3 kImuSite_pelvis_m = {0.03155, 0.0, -0.07996};  // no rotation: IMU axes = pelvis axes

// Foot contact capsule, foot frame (left; z = 0 so the mirror is the same): radius 0.02, end
// points "toe" (−0.052821, 0.092622, 0) and "heel" (0.069746, −0.010224, 0) (osudrl site names).
constexpr double kFootCapsuleRadius_m = 0.02;
constexpr Vec3 kFootToe_foot_m = {-0.052821, 0.092622, 0.0};
constexpr Vec3 kFootHeel_foot_m = {0.069746, -0.010224, 0.0};
// Where the sole touches the ground (the one definition for the gait optimizer, the gait checker
// and the simulation model's foot geom): the foot capsule's lowest point. A sole in contact lies
// flat (sole line horizontal: the contact rows hold its pitch at 0), so the whole toe–heel axis is
// at this height above the ground, the capsule's radius: sole height = z(axis) − this.
constexpr double kSoleAxisHeightInContact_m = kFootCapsuleRadius_m;

// Collision geoms of the simulation model as written (capsule: size = radius, half-length; axis
// = geom z). Only these collide; left leg contype 2 / conaffinity 4, right 4 / 2; pelvis and hip
// capsules 1 / 0; floor conaffinity 15; robot geoms condim 1, floor condim 3.
enum class GeomKind : int { kSphere, kCapsule };
struct CollisionGeom {
  int body;        // LegBody, or kParentPelvis for the pelvis
  GeomKind kind;
  double radius_m;
  double half_length_m;
  Vec3 pos_m;      // body frame
  Quat quat;       // body frame
  int contype_left, conaffinity_left, contype_right, conaffinity_right;
};
constexpr CollisionGeom kPelvisSphere = {kParentPelvis, GeomKind::kSphere, 0.15, 0.0,
                                         {0.02, 0.0, 0.02}, {1.0, 0.0, 0.0, 0.0}, 1, 0, 1, 0};
constexpr int kNumLegCollisionGeoms = 4;
constexpr CollisionGeom kLeftLegCollisionGeoms[kNumLegCollisionGeoms] = {
    {kBodyHipPitch, GeomKind::kCapsule, 0.08, 0.0600422, {0.06, 0.0, -0.03775},
     {0.693731, 0.0, -0.720234, 0.0}, 1, 0, 1, 0},
    {kBodyShin, GeomKind::kCapsule, 0.04, 0.21761, {0.21738, 0.01, 0.0},
     {0.707107, 0.032494, -0.706360, 0.0}, 2, 4, 4, 2},
    {kBodyTarsus, GeomKind::kCapsule, 0.04, 0.210398, {0.197655, -0.035295, 0.00046},
     {0.707879, -0.015795, -0.706157, 0.0}, 2, 4, 4, 2},
    {kBodyFoot, GeomKind::kCapsule, kFootCapsuleRadius_m, 0.08, {0.0084625, 0.041199, 0.0},
     {0.707107, -0.454520, -0.541675, 0.0}, 2, 4, 4, 2},
};
// Floor (Agility version): plane 5 x 5 (x 0.125 grid), condim 3, friction 1 0.005 0.0001.
constexpr double kFloorHalfSize_m = 5.0;
constexpr double kFriction[3] = {1.0, 0.005, 0.0001};
constexpr double kGeomSolref[2] = {0.005, 1.0};

// Capsule end points in the body frame: pos ± half_length · (geom z axis). Mirroring a capsule is
// mirroring its two end points with the body's mirror axis.
struct Segment {
  Vec3 from, to;
};
constexpr Segment capsule_segment(const CollisionGeom& g) {
  const Vec3 axis = rotate(g.quat, Vec3{0.0, 0.0, 1.0});
  return {g.pos_m - g.half_length_m * axis, g.pos_m + g.half_length_m * axis};
}
constexpr Segment capsule_segment(const CollisionGeom& g, LegSide side) {
  const Segment s = capsule_segment(g);
  if (side == LegSide::kLeft) return s;
  const MirrorAxis k = g.body == kParentPelvis ? kPelvisMirror : kLeftLeg[g.body].mirror;
  return {mirror_vec(s.from, k), mirror_vec(s.to, k)};
}

// ---------------------------------------------------------------------------------------------
// Simulation options (facts "Global options")
// ---------------------------------------------------------------------------------------------
constexpr double kTimestep_s = 0.0005;
constexpr int kSolverIterations = 50;  // PGS
constexpr double kGravity_m_s2 = 9.81;
constexpr double kTotalMass_kg = 33.312;  // facts: pelvis 10.33 + 2 × 11.491

}  // namespace cassie
