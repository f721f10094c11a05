#pragma once
// What Cassie's sensors and drives report and how — the sensing half of the parameter table
// (cassie_parameters.hpp holds the mechanics). Used by the host simulator to produce robot-like
// frames and by the firmware where it must know its sensors' resolution.
// Source of every number: ../shared/reference/cassie_udp_protocol.md §6-7 (Agility simulator and
// core behaviour, measured there) and cassie_model_facts.md "Sensors" (encoder bits).
#include "algorithms/cassie/cassie_parameters.hpp"

namespace cassie {

// Absolute encoders, counts per revolution = 2^bits (facts "Sensors", `user` column).
constexpr int kMotorEncoderBits[kNumMotorsPerLeg] = {13, 13, 13, 13, 18};  // on the motor shaft
constexpr int kShinEncoderBits = 18;       // joint side
constexpr int kTarsusEncoderBits = 18;     // joint side
constexpr int kFootJointEncoderBits = 13;  // joint side

// Drive velocity: 9-tap FIR differentiator on the integer motor counts (protocol §6).
// Σb = 0 and Σ k·b_k = −6281, so a ramp of r counts per sample gives 6281 r: the output is scaled
// by 2000 / 6281 per count (2 kHz sampling) to read rad/s — the facts' "scale/π" to 0.03 %.
constexpr int kDriveVelocityTaps = 9;
constexpr double kDriveVelocityFir[kDriveVelocityTaps] = {2727, 534, -2658, -795, 72, 110, 19, -6, -3};
constexpr double kDriveVelocityFirRampGain = 6281.0;

// Joint (shin, tarsus, foot) velocity: IIR differentiator on the quantised position (protocol §6):
// y_n = Σ b_k x_{n−k} − a1 y_{n−1} − a2 y_{n−2}; DC gain on a ramp 49.39 / 0.02465 ≈ 2004 per sample.
constexpr double kJointVelocityIirB[4] = {12.348, 12.348, -12.348, -12.348};
constexpr double kJointVelocityIirA[3] = {1.0, -1.7658, 0.79045};

// Drive status constants reported by the simulator (protocol §6).
constexpr unsigned kDriveStatusWord = 0x0637;
constexpr double kDriveTemperature_C = 30.0;
constexpr double kDriveDcLinkVoltage_V = 48.0;

// Agility core soft joint limits (protocol §7, joint side rad, left leg; roll mirrored on the
// right): restoring torque outside these bands, ≈ 1.0–1.3 kN·m/rad for hips and knee and
// ≈ 105 N·m/rad for the foot, saturating at the drive's torqueLimit.
struct SoftLimitBand {
  double lo_rad;
  double hi_rad;
  double stiffness_Nm_per_rad;
};
constexpr SoftLimitBand kLeftSoftLimits[kNumMotorsPerLeg] = {
    {-0.111, 0.199, 1150.0},  // hip roll (right: [-0.199, 0.111])
    {-0.233, 0.233, 1150.0},  // hip yaw
    {-0.722, 1.246, 1150.0},  // hip pitch
    {-2.572, -0.884, 1150.0}, // knee
    {-2.293, -0.761, 105.0},  // foot
};

// IMU (VectorNav VN-100 class; control-estimation-facts.md): white-noise densities.
constexpr double kGyroNoiseDensity_rad_s_sqrtHz = 6.1087e-5;
constexpr double kAccelNoiseDensity_m_s2_sqrtHz = 1.3734e-3;
constexpr double kImuGyroRange_rad_s = 34.9;    // MuJoCo sensor cutoff (facts "Sensors")
constexpr double kImuAccelRange_m_s2 = 157.0;   // MuJoCo sensor cutoff (facts "Sensors")

}  // namespace cassie
