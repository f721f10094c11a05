#pragma once
// The simulation log: one CSV row per logged tick (every log_decimation-th 2 kHz tick), a header
// row of column names. docs/simulation.md lists every column with its unit and frame; the names
// carry the unit as a suffix (_m, _m_s, _rad, _rad_s, _Nm, _N, _m_s2, _s). Frames: W = world
// (z up), B = pelvis body, I = IMU (= pelvis axes). Non-finite values print as nan/inf.
//
// Column groups, in order:
//   time            time_s (simulated time at the end of the step), tick
//   truth           pelvis position p_WB, orientation q_WB (w x y z), velocity v_WB_W, rate w_WB_B
//   sensor frame    the frame as delivered to the firmware (after fault injection): per drive
//                   position/velocity/measured torque, per encoder joint position/velocity, IMU
//                   quaternion/gyro/accelerometer, radio SA channel, delivered flag, fault bits
//   firmware        supervisor mode, sequence and rejections of frames, attitude it holds
//   command         the torque the simulator applied in this step (what the firmware wrote)
//   contact         true GRF per foot (world frame, force of the ground on the foot) and a true
//                   contact flag per foot (|GRF| > kContactForceThreshold_N)
//   leg truth       spring deflections and p̄_com height above each foot (host_sim/fidelity/)
//   walking         the walking controller's state and outputs; the firmware's gait library
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "hal/cassie_udp/cassie_out.hpp"
#include "host_sim/fidelity/leg_truth.hpp"
#include "host_sim/sim/cassie_sim.hpp"

namespace host_sim {

constexpr double kContactForceThreshold_N = 1.0;

struct LogSample {
  double time_s = 0.0;
  uint64_t tick = 0;
  PelvisTruth truth{};
  cassie_udp::CassieOut out{};   // the frame as delivered (or as it would have been, if dropped)
  bool frame_delivered = true;
  uint32_t active_faults = 0;
  // Firmware side; firmware_present = false logs mode −1 and NaN attitude (simulator-only runs).
  bool firmware_present = false;
  int mode = -1;                 // fw::Mode: 0 STARTUP, 1 RUN, 2 DAMPING, 3 FAULT_STOP
  uint32_t frame_sequence = 0;   // sequence of the latest valid frame the firmware holds
  uint32_t frames_rejected = 0;  // cumulative
  // The firmware's floating-base estimate (fw::firmware_estimate(): the contact-aided EKF).
  double fw_p_WB_m[3] = {0.0, 0.0, 0.0};
  double fw_q_WB_wxyz[4] = {1.0, 0.0, 0.0, 0.0};
  double fw_v_WB_W_m_s[3] = {0.0, 0.0, 0.0};
  double fw_w_WB_B_rad_s[3] = {0.0, 0.0, 0.0};
  bool fw_contact[2] = {false, false};
  double command_Nm[10] = {};
  double grf_W_N[2][3] = {};
  bool contact[2] = {false, false};
  // Leg truth for the plan-versus-execution numbers (host_sim/fidelity/leg_truth.hpp).
  LegTruth legs{};
  // Walking controller (fw::walking_output()): sub-mode (0 inactive 1 stand 2 step 3 damp), domain
  // (0 DS, 1 SS), stance leg (0 left, 1 right), phase, and actual/desired outputs in the stance frame
  // (right stance mirrored; unused outputs NaN).
  int walk_mode = 0, walk_domain = 0, walk_stance = 0, walk_outputs = 0;
  double walk_phase = 0.0;
  double walk_com_height_m = 0.0, walk_com_height_plan_m = 0.0;  // p̄_com − p_st (z), deflected leg / plan
  double walk_y[9] = {}, walk_y_desired[9] = {}, walk_dy[9] = {}, walk_dy_desired[9] = {};
};

// Truth, GRF and contact flags from the simulator's current state.
void fill_log_truth(const CassieSim& sim, LogSample* sample);

struct LogColumn {
  std::string name;
  std::string unit;
  std::string description;
};

std::vector<LogColumn> sim_log_columns();
std::string sim_log_header();                          // names joined by ',' and a newline
std::string format_sim_log_row(const LogSample& sample);  // values, same order, and a newline

class SimLogWriter {
 public:
  SimLogWriter() = default;
  SimLogWriter(const SimLogWriter&) = delete;
  SimLogWriter& operator=(const SimLogWriter&) = delete;
  ~SimLogWriter() { close(); }
  bool open(const std::string& path, std::string* error);
  void write(const LogSample& sample);
  // False if any write, the flush or the close failed (a full disk): the log is incomplete.
  bool close();
  uint64_t rows() const { return rows_; }

 private:
  std::FILE* file_ = nullptr;
  uint64_t rows_ = 0;
  bool failed_ = false;
};

}  // namespace host_sim
