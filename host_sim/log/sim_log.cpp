#include "host_sim/log/sim_log.hpp"

#include <cmath>
#include <limits>

#include "gaits/gait_library.hpp"

namespace host_sim {

namespace {

constexpr const char* kDriveNames[10] = {
    "left_hip_roll",  "left_hip_yaw",  "left_hip_pitch",  "left_knee",  "left_foot",
    "right_hip_roll", "right_hip_yaw", "right_hip_pitch", "right_knee", "right_foot"};
constexpr const char* kJointNames[6] = {"left_shin", "left_tarsus", "left_foot_joint",
                                        "right_shin", "right_tarsus", "right_foot_joint"};
constexpr const char* kAxis[3] = {"x", "y", "z"};
constexpr const char* kQuat[4] = {"w", "x", "y", "z"};
constexpr const char* kSide[2] = {"left", "right"};

const cassie_udp::ElmoOut& drive(const cassie_udp::CassieOut& out, int i) {
  const cassie_udp::LegOut& leg = i < 5 ? out.left_leg : out.right_leg;
  const cassie_udp::ElmoOut* drives[5] = {&leg.hip_roll_drive, &leg.hip_yaw_drive, &leg.hip_pitch_drive,
                                          &leg.knee_drive, &leg.foot_drive};
  return *drives[i % 5];
}

const cassie_udp::JointOut& joint(const cassie_udp::CassieOut& out, int i) {
  const cassie_udp::LegOut& leg = i < 3 ? out.left_leg : out.right_leg;
  const cassie_udp::JointOut* joints[3] = {&leg.shin_joint, &leg.tarsus_joint, &leg.foot_joint};
  return *joints[i % 3];
}

// The one definition of the columns: `emit(name, unit, description, value)` in column order.
// Header, documentation and rows all come from here, so they cannot disagree.
template <typename Emit>
void visit_columns(const LogSample& s, Emit&& emit) {
  emit("time_s", "s", "simulated time at the end of the step", s.time_s);
  emit("tick", "-", "2 kHz tick index from 0", static_cast<double>(s.tick));
  for (int i = 0; i < 3; ++i) {
    emit(std::string("pelvis_p_WB_") + kAxis[i] + "_m", "m", "true pelvis origin position, world frame", s.truth.p_WB_m[i]);
  }
  for (int i = 0; i < 4; ++i) {
    emit(std::string("pelvis_q_WB_") + kQuat[i], "-", "true pelvis orientation, world-from-pelvis unit quaternion",
         s.truth.q_WB_wxyz[i]);
  }
  for (int i = 0; i < 3; ++i) {
    emit(std::string("pelvis_v_WB_W_") + kAxis[i] + "_m_s", "m/s", "true pelvis origin velocity, world frame",
         s.truth.v_WB_W_m_s[i]);
  }
  for (int i = 0; i < 3; ++i) {
    emit(std::string("pelvis_w_WB_B_") + kAxis[i] + "_rad_s", "rad/s", "true pelvis angular velocity, pelvis frame",
         s.truth.w_WB_B_rad_s[i]);
  }
  for (int i = 0; i < 10; ++i) {
    const cassie_udp::ElmoOut& d = drive(s.out, i);
    const std::string n = std::string("drive_") + kDriveNames[i];
    emit(n + "_q_rad", "rad", "drive position (joint side, quantised encoder), as delivered", d.position);
    emit(n + "_dq_rad_s", "rad/s", "drive velocity (joint side, drive filter), as delivered", d.velocity);
    emit(n + "_tau_Nm", "N·m", "measured drive torque (joint side, 3 ms delay), as delivered", d.torque);
  }
  for (int i = 0; i < 6; ++i) {
    const cassie_udp::JointOut& j = joint(s.out, i);
    const std::string n = std::string("joint_") + kJointNames[i];
    emit(n + "_q_rad", "rad", "encoder-only joint position, as delivered", j.position);
    emit(n + "_dq_rad_s", "rad/s", "encoder-only joint velocity (filtered), as delivered", j.velocity);
  }
  const cassie_udp::VectorNavOut& vn = s.out.pelvis.vector_nav;
  for (int i = 0; i < 4; ++i) {
    emit(std::string("imu_q_WI_") + kQuat[i], "-", "IMU orientation, world-from-IMU quaternion, as delivered",
         vn.orientation[i]);
  }
  for (int i = 0; i < 3; ++i) {
    emit(std::string("imu_w_WI_I_") + kAxis[i] + "_rad_s", "rad/s", "gyro, IMU frame, as delivered",
         vn.angular_velocity[i]);
  }
  for (int i = 0; i < 3; ++i) {
    emit(std::string("imu_a_I_") + kAxis[i] + "_m_s2", "m/s²", "accelerometer specific force, IMU frame, as delivered",
         vn.linear_acceleration[i]);
  }
  emit("imu_data_good", "0/1", "VectorNav data_good flag, as delivered", vn.data_good ? 1.0 : 0.0);
  emit("radio_sa", "-", "radio channel 8 (SA e-stop: < 1 stops), as delivered", s.out.pelvis.radio.channel[8]);
  emit("frame_delivered", "0/1", "1 = this frame reached the firmware (0 = lost-frame fault)",
       s.frame_delivered ? 1.0 : 0.0);
  emit("fault_bits", "-", "bit k set = scenario fault k active on this frame", static_cast<double>(s.active_faults));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  emit("fw_mode", "-", "supervisor mode after this tick: 0 STARTUP 1 RUN 2 DAMPING 3 FAULT_STOP (-1 no firmware)",
       s.firmware_present ? static_cast<double>(s.mode) : -1.0);
  emit("fw_frame_seq", "-", "sequence number of the latest valid frame the firmware holds",
       s.firmware_present ? static_cast<double>(s.frame_sequence) : nan);
  emit("fw_frames_rejected", "-", "frames rejected by sensor validation so far",
       s.firmware_present ? static_cast<double>(s.frames_rejected) : nan);
  for (int i = 0; i < 3; ++i) {
    emit(std::string("fw_p_WB_") + kAxis[i] + "_m", "m", "estimated pelvis position, W (EKF; z = 0 at the first stance ankle)",
         s.firmware_present ? s.fw_p_WB_m[i] : nan);
  }
  for (int i = 0; i < 4; ++i) {
    emit(std::string("fw_q_WB_") + kQuat[i], "-", "estimated pelvis attitude (EKF), world-from-pelvis",
         s.firmware_present ? s.fw_q_WB_wxyz[i] : nan);
  }
  for (int i = 0; i < 3; ++i) {
    emit(std::string("fw_v_WB_W_") + kAxis[i] + "_m_s", "m/s", "estimated pelvis velocity, W (EKF)",
         s.firmware_present ? s.fw_v_WB_W_m_s[i] : nan);
  }
  for (int i = 0; i < 3; ++i) {
    emit(std::string("fw_w_WB_B_") + kAxis[i] + "_rad_s", "rad/s", "estimated pelvis rate, pelvis frame (gyro less EKF bias)",
         s.firmware_present ? s.fw_w_WB_B_rad_s[i] : nan);
  }
  emit("fw_contact_left", "0/1", "firmware contact classifier (75 N / 5 ms), left",
       s.firmware_present ? (s.fw_contact[0] ? 1.0 : 0.0) : nan);
  emit("fw_contact_right", "0/1", "firmware contact classifier (75 N / 5 ms), right",
       s.firmware_present ? (s.fw_contact[1] ? 1.0 : 0.0) : nan);
  for (int i = 0; i < 10; ++i) {
    emit(std::string("cmd_") + kDriveNames[i] + "_Nm", "N·m",
         "torque command applied in this step (joint side, before the drive model)", s.command_Nm[i]);
  }
  for (int f = 0; f < 2; ++f) {
    for (int i = 0; i < 3; ++i) {
      emit(std::string("grf_") + kSide[f] + "_" + kAxis[i] + "_N", "N",
           "true contact force of the ground on the foot, world frame (MuJoCo contacts)", s.grf_W_N[f][i]);
    }
  }
  for (int f = 0; f < 2; ++f) {
    emit(std::string("contact_") + kSide[f], "0/1", "true contact: |GRF| > 1 N", s.contact[f] ? 1.0 : 0.0);
  }
  for (int f = 0; f < 2; ++f) {
    const std::string n = std::string("true_") + kSide[f];
    emit(n + "_shin_rad", "rad", "true shin (knee leaf) spring deflection, simulator joint", s.legs.shin_rad[f]);
    emit(n + "_heel_spring_rad", "rad", "true heel spring deflection, simulator joint", s.legs.heel_rad[f]);
    emit(n + "_com_bar_above_foot_m", "m",
         "true p̄_com z − foot origin z on the real (deflected) leg, from the simulator's pose and joints",
         s.legs.com_bar_above_foot_m[f]);
  }
  emit("gait_library", "-", "the firmware's gait library in this run: 0 full model, 1 simple model (nan: no firmware)",
       s.firmware_present ? static_cast<double>(gaits::kGaitLibrary.model) : nan);
  emit("walk_mode", "-", "walking sub-mode: 0 inactive 1 stand 2 step 3 damp", s.walk_mode);
  emit("walk_domain", "-", "0 double support, 1 single support", s.walk_domain);
  emit("walk_stance", "-", "stance leg: 0 left, 1 right", s.walk_stance);
  emit("walk_phase", "-", "phase s of the domain (stand: settle fraction)", s.walk_phase);
  emit("walk_com_height_m", "m", "p̄_com − p_st (z) on the measured (deflected) stance leg", s.walk_com_height_m);
  emit("walk_com_height_plan_m", "m", "its desired value (plan + transition)", s.walk_com_height_plan_m);
  for (int i = 0; i < 9; ++i) {
    const bool used = i < s.walk_outputs;
    const std::string k = std::to_string(i);
    emit("walk_y" + k, "m|rad", "actual output i (gaits/gait_table.hpp order, stance frame)", used ? s.walk_y[i] : nan);
    emit("walk_yd" + k, "m|rad", "desired output i (plan + transition + regulator)", used ? s.walk_y_desired[i] : nan);
    emit("walk_dy" + k, "m/s|rad/s", "actual output rate i", used ? s.walk_dy[i] : nan);
    emit("walk_dyd" + k, "m/s|rad/s", "desired output rate i", used ? s.walk_dy_desired[i] : nan);
  }
}

void append_value(std::string& row, double v) {
  char text[32];
  if (std::isnan(v)) {
    row += "nan";
  } else if (std::isinf(v)) {
    row += v > 0 ? "inf" : "-inf";
  } else if (v == std::floor(v) && std::fabs(v) < 1e15) {
    std::snprintf(text, sizeof text, "%.0f", v);
    row += text;
  } else {
    std::snprintf(text, sizeof text, "%.9g", v);
    row += text;
  }
}

}  // namespace

void fill_log_truth(const CassieSim& sim, LogSample* sample) {
  sample->time_s = sim.time_s();
  sample->truth = sim.pelvis_truth();
  sim.foot_contact_forces(sample->grf_W_N);
  leg_truth(sim, &sample->legs);
  for (int f = 0; f < 2; ++f) {
    const double* g = sample->grf_W_N[f];
    sample->contact[f] = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]) > kContactForceThreshold_N;
  }
}

std::vector<LogColumn> sim_log_columns() {
  std::vector<LogColumn> columns;
  visit_columns(LogSample{}, [&](const std::string& name, const char* unit, const char* description, double) {
    columns.push_back(LogColumn{name, unit, description});
  });
  return columns;
}

std::string sim_log_header() {
  std::string header;
  for (const LogColumn& c : sim_log_columns()) {
    if (!header.empty()) header += ',';
    header += c.name;
  }
  return header + "\n";
}

std::string format_sim_log_row(const LogSample& sample) {
  std::string row;
  row.reserve(2048);
  bool first = true;
  visit_columns(sample, [&](const std::string&, const char*, const char*, double value) {
    if (!first) row += ',';
    first = false;
    append_value(row, value);
  });
  return row + "\n";
}

bool SimLogWriter::open(const std::string& path, std::string* error) {
  close();
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) {
    if (error) *error = path + ": cannot write";
    return false;
  }
  rows_ = 0;
  failed_ = false;
  const std::string header = sim_log_header();
  if (std::fwrite(header.data(), 1, header.size(), file_) != header.size()) failed_ = true;
  return true;
}

void SimLogWriter::write(const LogSample& sample) {
  if (file_ == nullptr) return;
  const std::string row = format_sim_log_row(sample);
  if (std::fwrite(row.data(), 1, row.size(), file_) != row.size()) failed_ = true;
  ++rows_;
}

bool SimLogWriter::close() {
  if (file_ == nullptr) return !failed_;
  if (std::fflush(file_) != 0) failed_ = true;
  if (std::fclose(file_) != 0) failed_ = true;
  file_ = nullptr;
  return !failed_;
}

}  // namespace host_sim
