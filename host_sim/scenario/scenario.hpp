#pragma once
// A simulation scenario: what the world, the robot model and the sensors do during one run,
// described in a small text file (host_sim/scenarios/*.scn) rather than in code. Host-only.
//
// File format: one `key value...` statement per line, `#` starts a comment, blank lines are
// ignored, values are separated by blanks. Times in s, lengths in m, forces in N, angles in degrees
// (converted to rad here), fractions in [0, 1]. docs/simulation.md lists every key; in short:
//
//   name NAME                         default: the file name without .scn (a plain name: is_plain_name)
//   duration SECONDS                  simulated time (> 0)
//   seed N                            IMU noise and rough terrain (unsigned, fixed → bit-identical reruns)
//   hold_pelvis on|off                pelvis held by springs (like `cassiesim -h`)
//   imu_noise on|off                  VN-100 white-noise densities (algorithms/cassie/cassie_sensing.hpp)
//   log_decimation N                  one log row every N ticks (default 4 = 500 Hz)
//   terrain flat | slope DEG | rough AMPLITUDE_M [SEED] | step HEIGHT_M X_M
//   floor_friction MU                 sliding friction of the ground (low-friction floors)
//   push T FX FY FZ DURATION          force on the pelvis, world frame
//   radio T CHANNEL VALUE             a radio channel (0..15) takes VALUE from T on
//   estop T                           = radio T 8 -1
//   fault nan T DURATION FIELD INDEX  FIELD: gyro accel orientation drive_position drive_velocity
//                                     drive_torque joint_position joint_velocity
//   fault imu_invalid T DURATION      the VectorNav reports data_good = false
//   fault encoder_jump T DURATION drive|joint INDEX OFFSET_RAD
//   fault frozen T DURATION           the frame content stops changing (the last one is repeated)
//   fault lost T DURATION             no frame reaches the firmware (in-process backend)
//   udp_loss FRACTION                 carried for the UDP sim server (cassie-sim --loss)
//   udp_latency_ms MS                 carried for the UDP sim server
//   udp_blackout T DURATION           carried for the UDP sim server (cassie-sim --blackout)
//   mismatch mass|spring|friction SCALE   the simulated robot differs from the firmware's model
//   hold_mode spring|slide            how the pelvis is held (slide: its slide joints, cassiesim -h)
//   hold_release T                    the hold lets go at T
//   joint_damping_scale S             simulator mismatch (docs/simulation.md): joint damping,
//   armature_scale S                    rotor armature, achilles loop stiffness, contact model,
//   achilles_stiffness_scale S          actuation delay (0.5 ms steps of the drive delay line) and
//   contact_solref TIMECONST DAMPRATIO  sensor latency
//   contact_solimp DMIN DMAX WIDTH [MID POWER]
//   contact_cone pyramidal|elliptic     contact_solver pgs|cg|newton
//   actuation_delay_ms MS               sensor_delay_steps N
#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/cassie/cassie_parameters.hpp"

namespace host_sim {

enum class TerrainKind : uint8_t { kFlat, kSlope, kRough, kStep };

struct Terrain {
  TerrainKind kind = TerrainKind::kFlat;
  double slope_rad = 0.0;            // kSlope: floor pitched about world y (uphill towards +x)
  double rough_amplitude_m = 0.0;    // kRough: peak height of the heightfield above the floor
  uint64_t rough_seed = 0;           // kRough: 0 = use the scenario seed
  double step_height_m = 0.0;        // kStep: a box of this height ...
  double step_x_m = 0.0;             // ... whose edge is at this x (it extends towards +x)
  double floor_friction = -1.0;      // sliding friction of ground geoms; < 0 = the model's
};

struct Push {
  double time_s = 0.0;
  double force_W_N[3] = {0.0, 0.0, 0.0};
  double duration_s = 0.0;
};

struct RadioEvent {
  double time_s = 0.0;
  int channel = 0;
  double value = 0.0;
};

enum class FaultKind : uint8_t { kNan, kImuInvalid, kEncoderJump, kFrozen, kLost };

enum class SensorField : uint8_t {
  kGyro, kAccel, kOrientation, kDrivePosition, kDriveVelocity, kDriveTorque, kJointPosition, kJointVelocity,
};

struct SensorFault {
  FaultKind kind = FaultKind::kNan;
  double start_s = 0.0;
  double duration_s = 0.0;      // active for start_s <= t < start_s + duration_s (t = frame time)
  SensorField field = SensorField::kGyro;  // kNan, kEncoderJump (kDrivePosition or kJointPosition)
  int index = 0;                // component (axis, drive or joint index)
  double offset_rad = 0.0;      // kEncoderJump
};

// Link parameters for the UDP sim server; the in-process runner only records them.
struct UdpLink {
  double loss_fraction = 0.0;
  double latency_s = 0.0;
  double blackout_start_s = -1.0;  // < 0 = none
  double blackout_duration_s = 0.0;
};

struct ModelMismatch {
  double mass_scale = 1.0;      // every robot body's mass and inertia
  double spring_scale = 1.0;    // stiffness of the shin and heel-spring joints
  double friction_scale = 1.0;  // every geom's friction coefficients
  // Simulator mismatch (docs/simulation.md, "Simulator mismatch"): the ways other simulators and
  // the robot differ from this simulator.
  double damping_scale = 1.0;    // dof_damping of every joint but the pelvis base
  double armature_scale = 1.0;   // dof_armature likewise
  double achilles_stiffness_scale = 1.0;  // the achilles `connect` loops: timeconst / √scale
  double contact_solref[2] = {-1.0, -1.0};  // floor/foot contact timeconst s, damping ratio (< 0: model's)
  double contact_solimp[5] = {-1.0, -1.0, -1.0, -1.0, -1.0};  // dmin dmax width mid power (< 0: model's)
  int contact_cone = -1;         // mjtCone (pyramidal 0, elliptic 1), < 0: model's
  int contact_solver = -1;       // mjtSolver (PGS 0, CG 1, Newton 2), < 0: model's
  int actuation_delay_steps = cassie::kMotorTorqueDelaySamples;  // drive delay line, 0.5 ms steps
  int sensor_delay_steps = 0;    // extra latency of the whole frame, steps
};

struct Scenario {
  std::string name;
  std::string source;           // file it was read from ("" for text)
  double duration_s = 3.0;
  uint64_t seed = 1;
  bool hold_pelvis = false;
  bool hold_slide = false;        // hold by the pelvis' slide joints instead of springs
  double hold_release_s = -1.0;   // the hold lets go at this time (< 0: never)
  bool imu_noise = false;
  int log_decimation = 4;
  Terrain terrain;
  std::vector<Push> pushes;
  std::vector<RadioEvent> radio_events;
  std::vector<SensorFault> faults;
  UdpLink udp;
  ModelMismatch mismatch;
};

// Parses scenario text. `source` names it in errors ("file:line: message"). On failure returns
// false, leaves a message in `error` and `scenario` partly filled.
bool parse_scenario(const std::string& text, const std::string& source, Scenario* scenario, std::string* error);

// Reads and parses a file; the default name is the file name without directory and extension.
// A regular, readable text file of at most 1 MiB (a directory, a device or an unreadable file is
// an error, never the default scenario).
bool load_scenario_file(const std::string& path, Scenario* scenario, std::string* error);

// A scenario name is a directory name under cassie-run's --out: letters, digits, '_', '-', '.',
// 1..64 characters, not starting with '.' (so no '/', no '..', no control characters).
bool is_plain_name(const std::string& name);

const char* terrain_kind_name(TerrainKind kind);
const char* fault_kind_name(FaultKind kind);
const char* sensor_field_name(SensorField field);

}  // namespace host_sim
