// The scenario file parser: every key, the defaults, and an error naming file:line for every
// kind of mistake.
#include <cmath>
#include <filesystem>
#include <string>

#include "host_sim/scenario/scenario.hpp"

#include "CppUTest/TestHarness.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

host_sim::Scenario parse_ok(const std::string& text) {
  host_sim::Scenario s;
  std::string error;
  CHECK_TEXT(host_sim::parse_scenario(text, "t.scn", &s, &error), error.c_str());
  return s;
}

std::string parse_error(const std::string& text) {
  host_sim::Scenario s;
  std::string error;
  CHECK_FALSE(host_sim::parse_scenario(text, "t.scn", &s, &error));
  return error;
}

void check_error(const std::string& text, const std::string& expected_prefix, const std::string& expected_part) {
  const std::string e = parse_error(text);
  CHECK_TEXT(e.compare(0, expected_prefix.size(), expected_prefix) == 0, ("got: " + e).c_str());
  CHECK_TEXT(e.find(expected_part) != std::string::npos, ("got: " + e).c_str());
}

}  // namespace

TEST_GROUP(ScenarioParser){};

TEST(ScenarioParser, DefaultsAreAHeldFreeThreeSecondFlatRunWithIdealSensors) {
  const host_sim::Scenario s = parse_ok("# nothing but a comment\n\n");
  DOUBLES_EQUAL(3.0, s.duration_s, 0.0);
  CHECK_FALSE(s.hold_pelvis);
  CHECK_FALSE(s.imu_noise);
  LONGS_EQUAL(4, s.log_decimation);
  CHECK(s.terrain.kind == host_sim::TerrainKind::kFlat);
  CHECK(s.terrain.floor_friction < 0.0);
  CHECK(s.pushes.empty() && s.radio_events.empty() && s.faults.empty());
  DOUBLES_EQUAL(1.0, s.mismatch.mass_scale, 0.0);
}

TEST(ScenarioParser, ReadsEveryKey) {
  const host_sim::Scenario s = parse_ok(
      "name demo   # trailing comment\n"
      "duration 2.5\n"
      "seed 1234567890123\n"
      "hold_pelvis on\n"
      "imu_noise on\n"
      "log_decimation 8\n"
      "terrain slope 5\n"
      "floor_friction 0.3\n"
      "push 1.0 10 -20 30 0.2\n"
      "radio 0.5 9 -0.5\n"
      "estop 1.5\n"
      "fault nan 0.1 0.005 drive_torque 7\n"
      "fault imu_invalid 0.2 0.01\n"
      "fault encoder_jump 0.3 0.002 joint 4 -0.25\n"
      "fault frozen 0.4 0.05\n"
      "fault lost 0.6 0.02\n"
      "udp_loss 0.05\n"
      "udp_latency_ms 3\n"
      "udp_blackout 1.2 0.015\n"
      "mismatch mass 1.1\n"
      "mismatch spring 0.8\n"
      "mismatch friction 0.5\n");
  STRCMP_EQUAL("demo", s.name.c_str());
  DOUBLES_EQUAL(2.5, s.duration_s, 0.0);
  CHECK(s.seed == 1234567890123ull);
  CHECK(s.hold_pelvis && s.imu_noise);
  LONGS_EQUAL(8, s.log_decimation);
  CHECK(s.terrain.kind == host_sim::TerrainKind::kSlope);
  DOUBLES_EQUAL(5.0 * kPi / 180.0, s.terrain.slope_rad, 1e-15);
  DOUBLES_EQUAL(0.3, s.terrain.floor_friction, 0.0);
  LONGS_EQUAL(1, s.pushes.size());
  DOUBLES_EQUAL(1.0, s.pushes[0].time_s, 0.0);
  DOUBLES_EQUAL(10.0, s.pushes[0].force_W_N[0], 0.0);
  DOUBLES_EQUAL(-20.0, s.pushes[0].force_W_N[1], 0.0);
  DOUBLES_EQUAL(30.0, s.pushes[0].force_W_N[2], 0.0);
  DOUBLES_EQUAL(0.2, s.pushes[0].duration_s, 0.0);
  LONGS_EQUAL(2, s.radio_events.size());
  LONGS_EQUAL(9, s.radio_events[0].channel);
  DOUBLES_EQUAL(-0.5, s.radio_events[0].value, 0.0);
  LONGS_EQUAL(8, s.radio_events[1].channel);  // estop = SA low
  DOUBLES_EQUAL(-1.0, s.radio_events[1].value, 0.0);
  DOUBLES_EQUAL(1.5, s.radio_events[1].time_s, 0.0);
  LONGS_EQUAL(5, s.faults.size());
  CHECK(s.faults[0].kind == host_sim::FaultKind::kNan);
  CHECK(s.faults[0].field == host_sim::SensorField::kDriveTorque);
  LONGS_EQUAL(7, s.faults[0].index);
  DOUBLES_EQUAL(0.005, s.faults[0].duration_s, 0.0);
  CHECK(s.faults[1].kind == host_sim::FaultKind::kImuInvalid);
  CHECK(s.faults[2].kind == host_sim::FaultKind::kEncoderJump);
  CHECK(s.faults[2].field == host_sim::SensorField::kJointPosition);
  LONGS_EQUAL(4, s.faults[2].index);
  DOUBLES_EQUAL(-0.25, s.faults[2].offset_rad, 0.0);
  CHECK(s.faults[3].kind == host_sim::FaultKind::kFrozen);
  CHECK(s.faults[4].kind == host_sim::FaultKind::kLost);
  DOUBLES_EQUAL(0.6, s.faults[4].start_s, 0.0);
  DOUBLES_EQUAL(0.05, s.udp.loss_fraction, 0.0);
  DOUBLES_EQUAL(0.003, s.udp.latency_s, 1e-15);
  DOUBLES_EQUAL(1.2, s.udp.blackout_start_s, 0.0);
  DOUBLES_EQUAL(0.015, s.udp.blackout_duration_s, 0.0);
  DOUBLES_EQUAL(1.1, s.mismatch.mass_scale, 0.0);
  DOUBLES_EQUAL(0.8, s.mismatch.spring_scale, 0.0);
  DOUBLES_EQUAL(0.5, s.mismatch.friction_scale, 0.0);
}

TEST(ScenarioParser, ReadsEveryTerrain) {
  CHECK(parse_ok("terrain flat").terrain.kind == host_sim::TerrainKind::kFlat);
  host_sim::Scenario s = parse_ok("seed 9\nterrain rough 0.04");
  CHECK(s.terrain.kind == host_sim::TerrainKind::kRough);
  DOUBLES_EQUAL(0.04, s.terrain.rough_amplitude_m, 0.0);
  CHECK(s.terrain.rough_seed == 0);  // = the scenario seed
  CHECK(parse_ok("terrain rough 0.04 77").terrain.rough_seed == 77);
  s = parse_ok("terrain step 0.1 -0.5");
  CHECK(s.terrain.kind == host_sim::TerrainKind::kStep);
  DOUBLES_EQUAL(0.1, s.terrain.step_height_m, 0.0);
  DOUBLES_EQUAL(-0.5, s.terrain.step_x_m, 0.0);
  DOUBLES_EQUAL(-10.0 * kPi / 180.0, parse_ok("terrain slope -10").terrain.slope_rad, 1e-15);
}

TEST(ScenarioParser, ReadsEveryFaultField) {
  const char* fields[] = {"gyro", "accel", "orientation", "drive_position", "drive_velocity",
                          "drive_torque", "joint_position", "joint_velocity"};
  for (const char* f : fields) {
    const host_sim::Scenario s = parse_ok(std::string("fault nan 0 0.001 ") + f + " 0");
    STRCMP_EQUAL(f, host_sim::sensor_field_name(s.faults[0].field));
  }
  CHECK(parse_ok("fault encoder_jump 0 1 drive 9 1").faults[0].field == host_sim::SensorField::kDrivePosition);
}

TEST(ScenarioParser, ErrorsNameTheFileAndLine) {
  check_error("duration 1\n\n# c\nbogus 3\n", "t.scn:4: ", "unknown key 'bogus'");
  check_error("duration 1 2\n", "t.scn:1: ", "'duration' expects");
  check_error("duration -1\n", "t.scn:1: ", "must be > 0");
  check_error("duration abc\n", "t.scn:1: ", "not a finite number");
  check_error("duration 1e999\n", "t.scn:1: ", "not a finite number");
  check_error("duration nan\n", "t.scn:1: ", "not a finite number");
  check_error("seed -3\n", "t.scn:1: ", "not an unsigned integer");
  check_error("seed 1.5\n", "t.scn:1: ", "not an unsigned integer");
  check_error("hold_pelvis yes\n", "t.scn:1: ", "on or off");
  check_error("imu_noise\n", "t.scn:1: ", "'imu_noise' expects");
  check_error("log_decimation 0\n", "t.scn:1: ", "outside 1..2000");
  check_error("\nterrain hills\n", "t.scn:2: ", "unknown terrain 'hills'");
  check_error("terrain slope 50\n", "t.scn:1: ", "< 45 degrees");
  check_error("terrain rough 0\n", "t.scn:1: ", "must be > 0");
  check_error("terrain rough 0.5\n", "t.scn:1: ", "<= 0.2 m");
  check_error("terrain step 0.1\n", "t.scn:1: ", "step HEIGHT_M X_M");
  check_error("terrain flat 3\n", "t.scn:1: ", "expects");
  check_error("floor_friction 0\n", "t.scn:1: ", "must be > 0");
  check_error("push 1 0 0 0\n", "t.scn:1: ", "T FX FY FZ DURATION");
  check_error("push -1 0 0 0 1\n", "t.scn:1: ", "must be >= 0");
  check_error("push 1 0 x 0 1\n", "t.scn:1: ", "'x' is not a finite number");
  check_error("radio 1 16 0\n", "t.scn:1: ", "outside 0..15");
  check_error("radio 1 8 2\n", "t.scn:1: ", "in [-1, 1]");
  check_error("estop\n", "t.scn:1: ", "'estop' expects");
  check_error("fault\n", "t.scn:1: ", "expects a kind");
  check_error("fault spike 0 1\n", "t.scn:1: ", "unknown fault kind 'spike'");
  check_error("fault nan 0 1 elbow 0\n", "t.scn:1: ", "unknown sensor field 'elbow'");
  check_error("fault nan 0 1 gyro 3\n", "t.scn:1: ", "outside 0..2");
  check_error("fault nan 0 0 gyro 0\n", "t.scn:1: ", "must be > 0");
  check_error("fault lost 0\n", "t.scn:1: ", "lost T DURATION");
  check_error("fault encoder_jump 0 1 motor 0 1\n", "t.scn:1: ", "drive or joint");
  check_error("fault encoder_jump 0 1 joint 6 1\n", "t.scn:1: ", "outside 0..5");
  check_error("udp_loss 1.5\n", "t.scn:1: ", "<= 1");
  check_error("udp_latency_ms -2\n", "t.scn:1: ", ">= 0");
  check_error("udp_blackout 1\n", "t.scn:1: ", "T DURATION");
  check_error("mismatch inertia 2\n", "t.scn:1: ", "unknown mismatch 'inertia'");
  check_error("mismatch mass 0\n", "t.scn:1: ", "must be > 0");
  check_error("mismatch mass 11\n", "t.scn:1: ", "must be in [0.5, 2]");
  check_error("name\n", "t.scn:1: ", "'name' expects");
  check_error("duration 1\nfault lost 2 0.1\n", "t.scn: ", "starts after the end");
}

TEST(ScenarioParser, LoadsAFileNamedAfterItself) {
  host_sim::Scenario s;
  std::string error;
  CHECK_TEXT(host_sim::load_scenario_file("host_sim/scenarios/estop.scn", &s, &error), error.c_str());
  STRCMP_EQUAL("estop", s.name.c_str());
  STRCMP_EQUAL("host_sim/scenarios/estop.scn", s.source.c_str());
  CHECK_FALSE(host_sim::load_scenario_file("host_sim/scenarios/no_such.scn", &s, &error));
  STRCMP_EQUAL("host_sim/scenarios/no_such.scn: cannot open (No such file or directory)", error.c_str());
}

TEST(ScenarioParser, EveryShippedScenarioParses) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator("host_sim/scenarios")) {
    if (entry.path().extension() != ".scn") continue;
    host_sim::Scenario s;
    std::string error;
    CHECK_TEXT(host_sim::load_scenario_file(entry.path().string(), &s, &error), error.c_str());
    ++count;
  }
  CHECK(count >= 10);
}

// issue 21: names are plain file names, values are bounded by physics, and a file that is not a
// readable regular text file is an error (never the default scenario).
TEST_GROUP(ScenarioHardening){};

namespace {
bool parses(const char* text, std::string* error = nullptr) {
  host_sim::Scenario s;
  std::string scratch;
  return host_sim::parse_scenario(text, "t.scn", &s, error != nullptr ? error : &scratch);
}
}  // namespace

TEST(ScenarioHardening, NamesArePlainFileNames) {
  CHECK(parses("name walk_0.5-fast\n"));
  const char* bad[] = {"name ../up\n", "name a/b\n", "name .hidden\n", "name x';system('id');'\n",
                       "name \x01\n", "name aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\n"};
  for (const char* text : bad) CHECK_FALSE_TEXT(parses(text), text);
  CHECK(host_sim::is_plain_name("a"));
  CHECK_FALSE(host_sim::is_plain_name(".."));
  CHECK_FALSE(host_sim::is_plain_name(""));
}

TEST(ScenarioHardening, ValuesAreBoundedByPhysics) {
  const char* bad[] = {"mismatch mass 0.005\n", "mismatch mass 2.5\n", "mismatch spring 0.1\n",
                       "push 0.1 1e12 0 0 0.1\n", "push 0.1 1000 0 0 1\n", "floor_friction 1e308\n",
                       "floor_friction 0.001\n", "udp_latency_ms 5000\n", "terrain step 0.1 1e9\n",
                       "fault encoder_jump 0.1 0.1 drive 1 1e6\n", "duration 0.0001\n"};
  for (const char* text : bad) CHECK_FALSE_TEXT(parses(text), text);
  const char* good[] = {"mismatch mass 1.2\n", "push 0.1 300 0 0 0.2\n", "floor_friction 0.3\n",
                        "udp_latency_ms 2\n"};
  for (const char* text : good) CHECK_TEXT(parses(text), text);
}

TEST(ScenarioHardening, ADirectoryOrAMissingFileIsAnError) {
  host_sim::Scenario s;
  std::string error;
  CHECK_FALSE(host_sim::load_scenario_file("host_sim/scenarios", &s, &error));
  CHECK_TEXT(error.find("not a regular file") != std::string::npos, error.c_str());
  CHECK_FALSE(host_sim::load_scenario_file("host_sim/scenarios/no_such.scn", &s, &error));
  CHECK_TEXT(error.find("cannot open") != std::string::npos, error.c_str());
  CHECK_FALSE(host_sim::load_scenario_file("/dev/zero", &s, &error));
}
