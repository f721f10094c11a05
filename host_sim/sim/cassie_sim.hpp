#pragma once
// The host simulator: MuJoCo stepping the generated Cassie model at 2 kHz, reporting exactly what
// the robot reports (cassie_out_t) and taking exactly what the robot takes (cassie_user_in_t).
//
// One step, in the order of the Agility simulator (protocol facts §6), so that a packet describes
// the state *before* the step that uses the new command:
//   1. position/velocity stage of MuJoCo at the current state (mj_step1);
//   2. drive models (core clamp, soft limits, STO, speed limit, 3 ms delay) turn the command into
//      motor torques; encoders and the IMU are sampled from the current state;
//   3. the acceleration stage and integration (mj_step2); the accelerometer is read from it, so it
//      includes the torques applied at this instant.
// Robot-like errors: quantised encoders and the robot's velocity filters, delayed measured torque,
// speed-dependent torque limits, IMU white noise and bias random walk (seeded).
#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <string>

#include "hal/cassie_udp/cassie_out.hpp"
#include "hal/cassie_udp/cassie_user_in.hpp"
#include "host_sim/sim/drive_model.hpp"
#include "host_sim/sim/encoder_model.hpp"
#include "host_sim/sim/imu_model.hpp"
#include "host_sim/sim/mujoco_model.hpp"

namespace host_sim {

// Longest extra sensor latency a simulator option may ask for: 10 steps = 5 ms.
constexpr int kMaxSensorDelaySteps = 10;

enum class HoldMode : uint8_t {
  kSpring,  // external spring-damper force and torque on the pelvis (default)
  kSlide,   // the pelvis' own slide joints stiffened and its ball joint damped (what `cassiesim -h`
            // does to cassie.xml): joint springs, so MuJoCo's Euler step integrates their damping
            // implicitly — numerically a different fixture from the external force
};

struct SimOptions {
  bool hold_pelvis = false;   // pelvis held by 1e5 N/m, 1e4 N·s/m, 1e3 N·m·s/rad (like `cassiesim -h`)
  HoldMode hold_mode = HoldMode::kSpring;
  double hold_release_s = -1.0;  // the hold lets go at this simulated time (< 0: never)
  ImuNoiseConfig imu;         // default: ideal IMU
  unsigned long long seed = 1;
  // Simulator mismatch in time (the model's own mismatch: host_sim/scenario/model_mismatch.hpp).
  int actuation_delay_steps = cassie::kMotorTorqueDelaySamples;  // 0..kMaxActuationDelaySteps (Agility: 6)
  int sensor_delay_steps = 0;  // 0..kMaxSensorDelaySteps: the frame reported is this many steps old
};

// True (simulator) state of the pelvis, for logs and tests. W = world, B = pelvis.
struct PelvisTruth {
  double p_WB_m[3];
  double q_WB_wxyz[4];
  double v_WB_W_m_s[3];
  double w_WB_B_rad_s[3];
};

class CassieSim {
 public:
  // Compiles `mjcf_xml` (the generated simulation model) and resets to the initial pose.
  static std::unique_ptr<CassieSim> create(const std::string& mjcf_xml, const SimOptions& options,
                                           std::string* error);

  // Initial configuration of the parameter table, zero velocity, filters and delay lines cleared.
  void reset();

  // Advances one 0.5 ms step with `command`; fills `out` with the frame the robot would report.
  void step(const cassie_udp::CassieUserIn& command, cassie_udp::CassieOut& out);

  // Radio channels reported from now on (16 values, ≈ [−1, 1]; channel 8 = SA e-stop).
  void set_radio(const double channels[16]);

  // External force on the pelvis (world frame, at the pelvis origin) for the next `duration_s`.
  void push(const double force_W_N[3], double duration_s);

  double time_s() const { return data_->time; }
  const SimOptions& options() const { return options_; }
  // True while the pelvis hold acts (hold_pelvis and before hold_release_s).
  bool holding() const;
  PelvisTruth pelvis_truth() const;
  // Total normal contact force on each foot [N] (left, right), from MuJoCo's contacts.
  void foot_contact_forces(double force_W_N[2][3]) const;

  mjModel* model() { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }

 private:
  CassieSim(MjModelPtr model, const SimOptions& options);
  bool bind(std::string* error);
  void fill_constant_fields(cassie_udp::CassieOut& out) const;
  void apply_external_forces();
  void set_slide_hold(bool on);

  MjModelPtr model_;
  MjDataPtr data_;
  SimOptions options_;

  // Indices into qpos/qvel of the 10 driven joints (drive order) and the 6 encoder-only joints.
  int drive_qpos_[10] = {};
  int drive_qvel_[10] = {};
  int drive_actuator_[10] = {};
  int joint_qpos_[6] = {};
  int pelvis_body_ = -1;
  int foot_body_[2] = {-1, -1};
  int sensor_orientation_ = -1, sensor_gyro_ = -1, sensor_accel_ = -1, sensor_mag_ = -1;
  int base_qpos_ = 0, base_qvel_ = 0;  // pelvis position/orientation and velocity addresses

  DriveModel drives_[10];
  DriveEncoder drive_encoders_[10];
  JointEncoder joint_encoders_[6];
  ImuNoise imu_noise_;
  double radio_[16] = {};
  double push_force_W_N_[3] = {};
  double push_until_s_ = -1.0;
  double hold_p_WB_m_[3] = {};
  int base_joint_ = -1;                // first of the pelvis' joints (3 slides, then the ball)
  double base_damping_[6] = {};        // the model's own damping of the 6 base dofs
  bool slide_hold_on_ = false;
  cassie_udp::CassieOut sensor_history_[kMaxSensorDelaySteps + 1];  // sensor latency ring
  uint64_t steps_ = 0;
};

}  // namespace host_sim
