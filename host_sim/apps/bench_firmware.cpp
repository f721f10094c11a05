// `make bench`: cost of the firmware's per-tick safety stages (sensor validation and the
// command gate), which run at 2 kHz whatever the controller does.
#include "firmware/command_gate.hpp"
#include "firmware/firmware_config.hpp"
#include "firmware/sensor_validation.hpp"
#include "host_sim/bench/bench_harness.hpp"

namespace {

hal::SensorFrame make_frame() {
  hal::SensorFrame f;
  const double leg[5] = {0.0045, 0.0, 0.4973, -1.1997, -1.5968};  // simulator initial pose
  for (int i = 0; i < 5; ++i) {
    f.drive[i].position_rad = leg[i];
    f.drive[5 + i].position_rad = i == 0 ? -leg[i] : leg[i];
  }
  const double joint[3] = {0.0, 1.4267, -1.5968};
  for (int i = 0; i < 3; ++i) f.joint[i].position_rad = f.joint[3 + i].position_rad = joint[i];
  f.imu.data_good = true;
  return f;
}

hal::SensorFrame g_frame = make_frame();
hal::CommandFrame g_command;

void validate() {
  bench::keep(static_cast<double>(fw::validate_sensor_frame(g_frame, fw::firmware_config().validation)));
}

void gate() {
  double request[hal::kNumDrives] = {10, -20, 30, -40, 5, 10, -20, 30, -40, 5};
  double velocity[hal::kNumDrives] = {1, -1, 2, -2, 0.5, 1, -1, 2, -2, 0.5};
  fw::gate_command(fw::Mode::kRun, fw::firmware_config().gate, request, velocity, g_command);
  bench::keep(g_command.torque_Nm[3]);
}

// The checks the input stage adds on an accepted frame besides validate_sensor_frame (issue 21):
// encoder continuity, frozen content, the robot's status. Worst case: nothing differs, so every
// comparison runs.
hal::SensorFrame g_next = make_frame();
void input_checks() {
  const fw::SensorValidationConfig& c = fw::firmware_config().validation;
  const int jump = static_cast<int>(fw::check_encoder_continuity(g_frame, g_next, 5e-4, c));
  bench::keep(jump + static_cast<int>(fw::same_measurements(g_frame, g_next)) + fw::robot_status(g_next));
}

const bench::Case kCases[] = {
    {"firmware.validate_sensor_frame", validate},
    {"firmware.gate_command", gate},
    {"firmware.input_checks", input_checks},
};

}  // namespace

int main(int argc, char** argv) { return bench::run(argc, argv, kCases, 3); }
