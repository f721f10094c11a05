#include "host_sim/sim/cassie_sim.hpp"

#include <cmath>
#include <cstring>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "algorithms/cassie/cassie_sensing.hpp"
#include "host_sim/model/cassie_mjcf.hpp"

namespace host_sim {

namespace {

constexpr cassie::LegSide kSides[2] = {cassie::LegSide::kLeft, cassie::LegSide::kRight};

std::string joint_name(cassie::LegSide side, const char* body) {
  return std::string(cassie::side_prefix(side)) + body;
}

// Pelvis hold of `cassiesim -h` (protocol facts §4): slide stiffness 1e5 N/m, damping 1e4 N·s/m,
// rotational damping 1e3 N·m·s/rad.
constexpr double kHoldStiffness_N_m = 1e5;
constexpr double kHoldDamping_Ns_m = 1e4;
constexpr double kHoldRotDamping_Nms = 1e3;

void set_elmo(cassie_udp::ElmoOut& e, const DriveEncoder& encoder, const DriveModel& drive) {
  e.status_word = cassie::kDriveStatusWord;
  e.position = encoder.position_rad();
  e.velocity = encoder.velocity_rad_s();
  e.torque = drive.measured_joint_torque_Nm();
  e.drive_temperature = cassie::kDriveTemperature_C;
  e.dc_link_voltage = cassie::kDriveDcLinkVoltage_V;
  e.torque_limit = drive.params().core_torque_limit_Nm;
  e.gear_ratio = drive.params().gear;
}

void set_joint(cassie_udp::JointOut& j, const JointEncoder& encoder) {
  j.position = encoder.position_rad();
  j.velocity = encoder.velocity_rad_s();
}

}  // namespace

CassieSim::CassieSim(MjModelPtr model, const SimOptions& options)
    : model_(std::move(model)),
      data_(mj_makeData(model_.get())),
      options_(options),
      imu_noise_(options.imu, options.seed, cassie::kTimestep_s) {
  radio_[8] = 1.0;  // SA released, as the stock simulator reports
}

std::unique_ptr<CassieSim> CassieSim::create(const std::string& mjcf_xml, const SimOptions& options,
                                             std::string* error) {
  char message[1000] = {};
  MjModelPtr model(load_mjcf_string(mjcf_xml, message, sizeof message));
  if (!model) {
    if (error) *error = message;
    return nullptr;
  }
  std::unique_ptr<CassieSim> sim(new CassieSim(std::move(model), options));
  if (!sim->bind(error)) return nullptr;
  sim->reset();
  return sim;
}

bool CassieSim::bind(std::string* error) {
  std::string missing;
  const mjModel* m = model_.get();
  pelvis_body_ = require_id(m, mjOBJ_BODY, "cassie-pelvis", &missing);
  for (int s = 0; s < 2; ++s) {
    for (int k = 0; k < cassie::kNumMotorsPerLeg; ++k) {
      const int i = s * cassie::kNumMotorsPerLeg + k;
      const char* name = cassie::kLegActuators[k].name;
      const int joint = require_id(m, mjOBJ_JOINT, joint_name(kSides[s], name).c_str(), &missing);
      drive_actuator_[i] = require_id(m, mjOBJ_ACTUATOR, joint_name(kSides[s], name).c_str(), &missing);
      if (joint >= 0) {
        drive_qpos_[i] = m->jnt_qposadr[joint];
        drive_qvel_[i] = m->jnt_dofadr[joint];
      }
      const DriveParams params = drive_params(kSides[s], k);
      drives_[i] = DriveModel(params, options_.actuation_delay_steps);
      drive_encoders_[i] = DriveEncoder(cassie::kMotorEncoderBits[k], params.gear);
    }
    const char* encoder_joints[3] = {"shin", "tarsus", "foot"};
    const int encoder_bits[3] = {cassie::kShinEncoderBits, cassie::kTarsusEncoderBits, cassie::kFootJointEncoderBits};
    for (int k = 0; k < 3; ++k) {
      const int joint = require_id(m, mjOBJ_JOINT, joint_name(kSides[s], encoder_joints[k]).c_str(), &missing);
      if (joint >= 0) joint_qpos_[3 * s + k] = m->jnt_qposadr[joint];
      joint_encoders_[3 * s + k] = JointEncoder(encoder_bits[k]);
    }
    foot_body_[s] = require_id(m, mjOBJ_BODY, joint_name(kSides[s], "foot").c_str(), &missing);
  }
  sensor_orientation_ = require_id(m, mjOBJ_SENSOR, "pelvis-orientation", &missing);
  sensor_gyro_ = require_id(m, mjOBJ_SENSOR, "pelvis-angular-velocity", &missing);
  sensor_accel_ = require_id(m, mjOBJ_SENSOR, "pelvis-linear-acceleration", &missing);
  sensor_mag_ = require_id(m, mjOBJ_SENSOR, "pelvis-magnetometer", &missing);
  if (pelvis_body_ >= 0) {
    base_joint_ = m->body_jntadr[pelvis_body_];
    base_qpos_ = m->jnt_qposadr[base_joint_];
    base_qvel_ = m->jnt_dofadr[base_joint_];
    // The slide hold needs the cassie.xml base: three slides then a ball, 6 dofs in a row.
    const bool slides = m->body_jntnum[pelvis_body_] == 4 && m->jnt_type[base_joint_] == mjJNT_SLIDE &&
                        m->jnt_type[base_joint_ + 1] == mjJNT_SLIDE && m->jnt_type[base_joint_ + 2] == mjJNT_SLIDE &&
                        m->jnt_type[base_joint_ + 3] == mjJNT_BALL;
    if (options_.hold_pelvis && options_.hold_mode == HoldMode::kSlide && !slides) {
      missing += "the slide hold needs a pelvis on three slide joints and a ball joint\n";
    }
    if (slides) {
      for (int k = 0; k < 6; ++k) base_damping_[k] = m->dof_damping[base_qvel_ + k];
    }
  }
  if (options_.actuation_delay_steps < 0 || options_.actuation_delay_steps > kMaxActuationDelaySteps) {
    missing += "actuation_delay_steps outside 0.." + std::to_string(kMaxActuationDelaySteps) + "\n";
  }
  if (options_.sensor_delay_steps < 0 || options_.sensor_delay_steps > kMaxSensorDelaySteps) {
    missing += "sensor_delay_steps outside 0.." + std::to_string(kMaxSensorDelaySteps) + "\n";
  }
  if (m->opt.integrator != mjINT_EULER) missing += "the model must use the Euler integrator (mj_step1/2)\n";
  if (!missing.empty()) {
    if (error) *error = missing;
    return false;
  }
  return true;
}

void CassieSim::reset() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  // Leg joints of the initial configuration (parameter table), by name so any joint order works.
  for (cassie::LegSide side : kSides) {
    const cassie::SimLegConfiguration c = cassie::initial_configuration(side);
    const struct {
      const char* name;
      double value;
    } hinges[] = {{"hip-roll", c.hip_roll_rad},     {"hip-yaw", c.hip_yaw_rad},  {"hip-pitch", c.hip_pitch_rad},
                  {"knee", c.knee_rad},             {"shin", c.shin_rad},        {"tarsus", c.tarsus_rad},
                  {"heel-spring", c.heel_spring_rad}, {"foot-crank", c.foot_crank_rad},
                  {"plantar-rod", c.plantar_rod_rad}, {"foot", c.foot_rad}};
    for (const auto& h : hinges) {
      const int j = mj_name2id(m, mjOBJ_JOINT, joint_name(side, h.name).c_str());
      if (j >= 0) d->qpos[m->jnt_qposadr[j]] = h.value;
    }
    const int rod = mj_name2id(m, mjOBJ_JOINT, joint_name(side, "achilles-rod").c_str());
    if (rod >= 0) {
      const double q[4] = {c.achilles.w, c.achilles.x, c.achilles.y, c.achilles.z};
      for (int k = 0; k < 4; ++k) d->qpos[m->jnt_qposadr[rod] + k] = q[k];
      mju_normalize4(d->qpos + m->jnt_qposadr[rod]);
    }
  }
  mj_forward(m, d);
  for (int i = 0; i < 3; ++i) hold_p_WB_m_[i] = d->xpos[3 * pelvis_body_ + i];
  for (int i = 0; i < 10; ++i) {
    drives_[i] = DriveModel(drives_[i].params(), drives_[i].delay_steps());
    drive_encoders_[i] = DriveEncoder(cassie::kMotorEncoderBits[i % 5], drives_[i].params().gear);
  }
  const int encoder_bits[3] = {cassie::kShinEncoderBits, cassie::kTarsusEncoderBits, cassie::kFootJointEncoderBits};
  for (int i = 0; i < 6; ++i) joint_encoders_[i] = JointEncoder(encoder_bits[i % 3]);
  imu_noise_ = ImuNoise(options_.imu, options_.seed, cassie::kTimestep_s);
  push_until_s_ = -1.0;
  steps_ = 0;
  set_slide_hold(options_.hold_pelvis && options_.hold_mode == HoldMode::kSlide && holding());
}

bool CassieSim::holding() const {
  return options_.hold_pelvis && (options_.hold_release_s < 0.0 || data_->time < options_.hold_release_s);
}

// cassiesim -h on cassie.xml's base: slide stiffness about the held position, slide and ball
// damping; off restores the model's own damping and no stiffness.
void CassieSim::set_slide_hold(bool on) {
  mjModel* m = model_.get();
  slide_hold_on_ = on;
  if (base_joint_ < 0 || m->jnt_type[base_joint_] != mjJNT_SLIDE) return;
  for (int k = 0; k < 3; ++k) {
    const int j = base_joint_ + k;
    m->jnt_stiffness[j] = on ? kHoldStiffness_N_m : 0.0;
    m->qpos_spring[m->jnt_qposadr[j]] = data_->qpos[m->jnt_qposadr[j]];
    m->dof_damping[base_qvel_ + k] = on ? kHoldDamping_Ns_m : base_damping_[k];
    m->dof_damping[base_qvel_ + 3 + k] = on ? kHoldRotDamping_Nms : base_damping_[3 + k];
  }
}

void CassieSim::set_radio(const double channels[16]) { std::memcpy(radio_, channels, sizeof radio_); }

void CassieSim::push(const double force_W_N[3], double duration_s) {
  for (int i = 0; i < 3; ++i) push_force_W_N_[i] = force_W_N[i];
  push_until_s_ = data_->time + duration_s;
}

void CassieSim::apply_external_forces() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mju_zero(d->qfrc_applied, m->nv);
  double force[3] = {0, 0, 0};
  double torque[3] = {0, 0, 0};
  if (d->time < push_until_s_) {
    for (int i = 0; i < 3; ++i) force[i] += push_force_W_N_[i];
  }
  if (holding() && options_.hold_mode == HoldMode::kSpring) {
    double velocity[6];  // [angular; linear] of the pelvis in world axes
    mj_objectVelocity(m, d, mjOBJ_BODY, pelvis_body_, velocity, 0);
    for (int i = 0; i < 3; ++i) {
      force[i] += kHoldStiffness_N_m * (hold_p_WB_m_[i] - d->xpos[3 * pelvis_body_ + i]) -
                  kHoldDamping_Ns_m * velocity[3 + i];
      torque[i] -= kHoldRotDamping_Nms * velocity[i];
    }
  }
  mj_applyFT(m, d, force, torque, d->xpos + 3 * pelvis_body_, pelvis_body_, d->qfrc_applied);
}

void CassieSim::step(const cassie_udp::CassieUserIn& command, cassie_udp::CassieOut& out) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  if (slide_hold_on_ && !holding()) set_slide_hold(false);  // released
  mj_step1(m, d);  // kinematics, position and velocity sensors at the current state

  const bool safe_torque_off = radio_[8] < 1.0;
  for (int i = 0; i < 10; ++i) {
    const double q = d->qpos[drive_qpos_[i]];
    const double qd = d->qvel[drive_qvel_[i]];
    d->ctrl[drive_actuator_[i]] = drives_[i].step(command.torque[i], q, qd, safe_torque_off);
    drive_encoders_[i].sample(q);
  }
  for (int i = 0; i < 6; ++i) joint_encoders_[i].sample(d->qpos[joint_qpos_[i]]);
  apply_external_forces();

  cassie_udp::VectorNavOut& vn = out.pelvis.vector_nav;
  for (int i = 0; i < 4; ++i) vn.orientation[i] = d->sensordata[m->sensor_adr[sensor_orientation_] + i];
  for (int i = 0; i < 3; ++i) {
    vn.angular_velocity[i] = d->sensordata[m->sensor_adr[sensor_gyro_] + i];
    vn.magnetic_field[i] = d->sensordata[m->sensor_adr[sensor_mag_] + i];
  }

  mj_step2(m, d);  // actuation, acceleration (accelerometer), constraints, integration

  for (int i = 0; i < 3; ++i) vn.linear_acceleration[i] = d->sensordata[m->sensor_adr[sensor_accel_] + i];
  imu_noise_.corrupt(vn.angular_velocity, vn.linear_acceleration);
  for (int i = 0; i < 3; ++i) {  // the sensor's range (MuJoCo `cutoff` in the facts)
    vn.angular_velocity[i] = mju_clip(vn.angular_velocity[i], -cassie::kImuGyroRange_rad_s, cassie::kImuGyroRange_rad_s);
    vn.linear_acceleration[i] =
        mju_clip(vn.linear_acceleration[i], -cassie::kImuAccelRange_m_s2, cassie::kImuAccelRange_m_s2);
  }

  cassie_udp::LegOut* legs[2] = {&out.left_leg, &out.right_leg};
  for (int s = 0; s < 2; ++s) {
    cassie_udp::ElmoOut* elmos[5] = {&legs[s]->hip_roll_drive, &legs[s]->hip_yaw_drive, &legs[s]->hip_pitch_drive,
                                     &legs[s]->knee_drive, &legs[s]->foot_drive};
    for (int k = 0; k < 5; ++k) set_elmo(*elmos[k], drive_encoders_[5 * s + k], drives_[5 * s + k]);
    set_joint(legs[s]->shin_joint, joint_encoders_[3 * s + 0]);
    set_joint(legs[s]->tarsus_joint, joint_encoders_[3 * s + 1]);
    set_joint(legs[s]->foot_joint, joint_encoders_[3 * s + 2]);
  }
  for (int i = 0; i < 16; ++i) out.pelvis.radio.channel[i] = radio_[i];
  fill_constant_fields(out);

  // Extra sensor latency: report the frame of sensor_delay_steps steps ago (the oldest one there
  // is during the first steps).
  const int n = options_.sensor_delay_steps;
  if (n > 0) {
    const int slots = n + 1;
    sensor_history_[steps_ % slots] = out;
    out = sensor_history_[(steps_ >= static_cast<uint64_t>(n) ? steps_ - n : 0) % slots];
  }
  ++steps_;
}

// Fields the Agility simulator reports as constants (protocol facts §6).
void CassieSim::fill_constant_fields(cassie_udp::CassieOut& out) const {
  cassie_udp::PelvisOut& p = out.pelvis;
  p.target_pc.ether_cat_status[1] = 8;
  p.target_pc.ether_cat_status[4] = 1;
  p.target_pc.task_execution_time = 2e-4;
  p.target_pc.cpu_temperature = 60.0;
  p.battery.data_good = true;
  p.battery.state_of_charge = 1.0;
  for (double& v : p.battery.voltage) v = 4.2;
  p.battery.current = 0.0;
  for (double& t : p.battery.temperature) t = 30.0;
  p.radio.radio_receiver_signal_good = true;
  p.radio.receiver_medulla_signal_good = true;
  p.vector_nav.data_good = true;
  p.vector_nav.vpe_status = 0;
  p.vector_nav.pressure = 101.325;
  p.vector_nav.temperature = 25.0;
  p.medulla_counter = 1;
  p.medulla_cpu_load = 159;
  p.vtm_temperature = 40.0;
  for (cassie_udp::LegOut* leg : {&out.left_leg, &out.right_leg}) {
    leg->medulla_counter = 1;
    leg->medulla_cpu_load = 94;
  }
  out.is_calibrated = true;
  for (int16_t& msg : out.messages) msg = 0;
}

PelvisTruth CassieSim::pelvis_truth() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  PelvisTruth t{};
  for (int i = 0; i < 3; ++i) t.p_WB_m[i] = d->xpos[3 * pelvis_body_ + i];
  for (int i = 0; i < 4; ++i) t.q_WB_wxyz[i] = d->xquat[4 * pelvis_body_ + i];
  double v_world[6];
  double v_local[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, pelvis_body_, v_world, 0);
  mj_objectVelocity(m, d, mjOBJ_BODY, pelvis_body_, v_local, 1);
  // mj_objectVelocity reports the velocity of the body's COM frame; shift to the pelvis origin.
  const double* com = d->xipos + 3 * pelvis_body_;
  const double* origin = d->xpos + 3 * pelvis_body_;
  double r[3] = {origin[0] - com[0], origin[1] - com[1], origin[2] - com[2]};
  double w_cross_r[3];
  mju_cross(w_cross_r, v_world, r);
  for (int i = 0; i < 3; ++i) {
    t.v_WB_W_m_s[i] = v_world[3 + i] + w_cross_r[i];
    t.w_WB_B_rad_s[i] = v_local[i];
  }
  return t;
}

void CassieSim::foot_contact_forces(double force_W_N[2][3]) const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  for (int s = 0; s < 2; ++s) {
    for (int i = 0; i < 3; ++i) force_W_N[s][i] = 0.0;
  }
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    for (int s = 0; s < 2; ++s) {
      const bool foot_is_geom1 = m->geom_bodyid[con.geom1] == foot_body_[s];
      const bool foot_is_geom2 = m->geom_bodyid[con.geom2] == foot_body_[s];
      if (!foot_is_geom1 && !foot_is_geom2) continue;
      double f_contact[6];
      mj_contactForce(m, d, c, f_contact);
      // Contact frame rows: normal (from geom1 to geom2), then two tangents; the force acts on geom2.
      double f_world[3];
      mju_mulMatTVec(f_world, con.frame, f_contact, 3, 3);
      const double sign = foot_is_geom2 ? 1.0 : -1.0;
      for (int i = 0; i < 3; ++i) force_W_N[s][i] += sign * f_world[i];
    }
  }
}

}  // namespace host_sim
