// Agility messages <-> HAL frames: every sensor-frame field comes from the Agility field the
// mapping names (checked with distinct values), the captured packet #3000 through the whole
// decode path, the radio signal flag, and the command direction.
#include <cstdint>
#include <cstring>

#include "hal/cassie_udp/datagram.hpp"
#include "hal/cassie_udp/frame_conversion.hpp"
#include "tests/hal/cassie_udp/cassie_out_offsets_from_facts.hpp"
#include "tests/hal/cassie_udp/field_ref.hpp"
#include "tests/hal/cassie_udp/golden_datagrams.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using cassie_udp::CassieOut;
using cassie_udp::ElmoOut;
using cassie_udp::JointOut;

void fill_distinct(CassieOut& s) {
  int n = 0;
  for (const auto& row : cassie_out_facts::kRows) {
    for (int i = 0; i < row.count; ++i, ++n) {
      field_ref::set(row.get(s, i), field_ref::distinct_value(row.type, n));
    }
  }
}

void check_drive(const ElmoOut& e, const hal::DriveSample& d) {
  DOUBLES_EQUAL(e.position, d.position_rad, 0.0);
  DOUBLES_EQUAL(e.velocity, d.velocity_rad_s, 0.0);
  DOUBLES_EQUAL(e.torque, d.torque_Nm, 0.0);
  DOUBLES_EQUAL(e.torque_limit, d.torque_limit_Nm, 0.0);
  DOUBLES_EQUAL(e.drive_temperature, d.temperature_C, 0.0);
  LONGS_EQUAL(e.status_word, d.status_word);
}

void check_joint(const JointOut& j, const hal::JointSample& s) {
  DOUBLES_EQUAL(j.position, s.position_rad, 0.0);
  DOUBLES_EQUAL(j.velocity, s.velocity_rad_s, 0.0);
}

}  // namespace

TEST_GROUP(CassieFrameConversion) {};

TEST(CassieFrameConversion, EverySensorFrameFieldComesFromItsAgilityField) {
  CassieOut s{};
  fill_distinct(s);
  s.messages[1] = 410;
  hal::SensorFrame f;
  cassie_udp::to_sensor_frame(s, f);
  check_drive(s.left_leg.hip_roll_drive, f.drive[hal::kLeftHipRoll]);
  check_drive(s.left_leg.hip_yaw_drive, f.drive[hal::kLeftHipYaw]);
  check_drive(s.left_leg.hip_pitch_drive, f.drive[hal::kLeftHipPitch]);
  check_drive(s.left_leg.knee_drive, f.drive[hal::kLeftKnee]);
  check_drive(s.left_leg.foot_drive, f.drive[hal::kLeftFoot]);
  check_drive(s.right_leg.hip_roll_drive, f.drive[hal::kRightHipRoll]);
  check_drive(s.right_leg.hip_yaw_drive, f.drive[hal::kRightHipYaw]);
  check_drive(s.right_leg.hip_pitch_drive, f.drive[hal::kRightHipPitch]);
  check_drive(s.right_leg.knee_drive, f.drive[hal::kRightKnee]);
  check_drive(s.right_leg.foot_drive, f.drive[hal::kRightFoot]);
  check_joint(s.left_leg.shin_joint, f.joint[hal::kLeftShin]);
  check_joint(s.left_leg.tarsus_joint, f.joint[hal::kLeftTarsus]);
  check_joint(s.left_leg.foot_joint, f.joint[hal::kLeftFootJoint]);
  check_joint(s.right_leg.shin_joint, f.joint[hal::kRightShin]);
  check_joint(s.right_leg.tarsus_joint, f.joint[hal::kRightTarsus]);
  check_joint(s.right_leg.foot_joint, f.joint[hal::kRightFootJoint]);
  const auto& vn = s.pelvis.vector_nav;
  for (int i = 0; i < 4; ++i) DOUBLES_EQUAL(vn.orientation[i], f.imu.q_WI_wxyz[i], 0.0);
  for (int i = 0; i < 3; ++i) {
    DOUBLES_EQUAL(vn.angular_velocity[i], f.imu.w_WI_I_rad_s[i], 0.0);
    DOUBLES_EQUAL(vn.linear_acceleration[i], f.imu.a_I_m_s2[i], 0.0);
    DOUBLES_EQUAL(vn.magnetic_field[i], f.imu.b_I_gauss[i], 0.0);
  }
  LONGS_EQUAL(vn.vpe_status, f.imu.vpe_status);
  CHECK(f.imu.data_good);
  for (int i = 0; i < 16; ++i) DOUBLES_EQUAL(s.pelvis.radio.channel[i], f.radio.channel[i], 0.0);
  CHECK(f.radio.signal_good);
  for (int i = 0; i < 4; ++i) LONGS_EQUAL(s.messages[i], f.messages[i]);
  CHECK(f.is_calibrated);
  // All sources distinct, so no two frame doubles may coincide by a wrong mapping.
  CHECK(f.drive[hal::kLeftKnee].torque_Nm != f.drive[hal::kRightKnee].torque_Nm);
}

TEST(CassieFrameConversion, BackendFieldsOfTheFrameAreLeftUntouched) {
  CassieOut s{};
  hal::SensorFrame f;
  f.sequence = 1234;
  f.receive_time_us = 987654;
  cassie_udp::to_sensor_frame(s, f);
  LONGS_EQUAL(1234u, f.sequence);
  LONGS_EQUAL(987654u, f.receive_time_us);
}

TEST(CassieFrameConversion, RadioIsGoodOnlyIfReceiverAndMedullaLinksAreBothGood) {
  const bool cases[4][3] = {{false, false, false}, {true, false, false}, {false, true, false},
                            {true, true, true}};
  for (const auto& c : cases) {
    CassieOut s{};
    s.pelvis.radio.radio_receiver_signal_good = c[0];
    s.pelvis.radio.receiver_medulla_signal_good = c[1];
    hal::SensorFrame f;
    f.radio.signal_good = !c[2];
    cassie_udp::to_sensor_frame(s, f);
    CHECK_EQUAL(c[2], f.radio.signal_good);
  }
}

TEST(CassieFrameConversion, CapturedPacket3000GivesTheCapturedValuesInTheSensorFrame) {
  const golden::Datagram* d = nullptr;
  for (const auto& g : golden::kDatagrams) {
    if (g.direction == golden::Direction::kRobotToController && g.packet == 3000) d = &g;
  }
  CHECK(d != nullptr);
  uint8_t bytes[cassie_udp::kCassieOutDatagramBytes];
  const size_t n = field_ref::from_hex(d->hex, bytes, sizeof bytes);
  cassie_udp::PacketHeaderState header;
  cassie_udp::CodecCounters counters;
  CassieOut m{};
  CHECK(cassie_udp::decode_cassie_out_datagram(bytes, n, header, m, counters) ==
        cassie_udp::DatagramStatus::kOk);
  hal::SensorFrame f;
  cassie_udp::to_sensor_frame(m, f);
  // golden/cassie_packets.md, robot_to_controller #3000
  const double q[4] = {0.812059343, 0.00367885316, 0.583530664, -0.00617179181};
  const double w[3] = {0.659632325, -1.77730513, -0.180291221};
  const double a[3] = {-11.8598852, -0.21991308, -5.73157358};
  for (int i = 0; i < 4; ++i) DOUBLES_EQUAL(static_cast<float>(q[i]), f.imu.q_WI_wxyz[i], 0.0);
  for (int i = 0; i < 3; ++i) {
    DOUBLES_EQUAL(static_cast<float>(w[i]), f.imu.w_WI_I_rad_s[i], 0.0);
    DOUBLES_EQUAL(static_cast<float>(a[i]), f.imu.a_I_m_s2[i], 0.0);
  }
  DOUBLES_EQUAL(static_cast<float>(1.22967386), f.drive[hal::kLeftHipRoll].torque_Nm, 0.0);
  DOUBLES_EQUAL(static_cast<float>(-1.63956523), f.drive[hal::kLeftHipYaw].torque_Nm, 0.0);
  DOUBLES_EQUAL(static_cast<float>(1.24439394), f.drive[hal::kLeftHipPitch].position_rad, 0.0);
  DOUBLES_EQUAL(static_cast<float>(-2.57982016), f.drive[hal::kLeftKnee].position_rad, 0.0);
  DOUBLES_EQUAL(static_cast<float>(0.0544128418), f.drive[hal::kLeftKnee].velocity_rad_s, 0.0);
  DOUBLES_EQUAL(static_cast<float>(-7.36134195), f.drive[hal::kLeftKnee].torque_Nm, 0.0);
  DOUBLES_EQUAL(static_cast<float>(216.160004), f.drive[hal::kLeftKnee].torque_limit_Nm, 0.0);
  DOUBLES_EQUAL(30.0, f.drive[hal::kLeftKnee].temperature_C, 0.0);
  LONGS_EQUAL(1591, f.drive[hal::kLeftKnee].status_word);
  DOUBLES_EQUAL(static_cast<float>(0.409891307), f.drive[hal::kLeftFoot].torque_Nm, 0.0);
  DOUBLES_EQUAL(static_cast<float>(45.1399994), f.drive[hal::kLeftFoot].torque_limit_Nm, 0.0);
  DOUBLES_EQUAL(static_cast<float>(1.21969461), f.drive[hal::kRightHipPitch].torque_Nm, 0.0);
  DOUBLES_EQUAL(static_cast<float>(-7.22572374), f.drive[hal::kRightKnee].torque_Nm, 0.0);
  DOUBLES_EQUAL(static_cast<float>(-0.409891307), f.drive[hal::kRightFoot].torque_Nm, 0.0);
  DOUBLES_EQUAL(static_cast<float>(-0.00508131133), f.joint[hal::kLeftShin].position_rad, 0.0);
  DOUBLES_EQUAL(static_cast<float>(2.82736635), f.joint[hal::kLeftTarsus].position_rad, 0.0);
  DOUBLES_EQUAL(static_cast<float>(-1.0254662), f.joint[hal::kLeftFootJoint].position_rad, 0.0);
  DOUBLES_EQUAL(static_cast<float>(0.00606401777), f.joint[hal::kRightShin].position_rad, 0.0);
  DOUBLES_EQUAL(static_cast<float>(2.80239105), f.joint[hal::kRightTarsus].position_rad, 0.0);
  DOUBLES_EQUAL(static_cast<float>(-1.11903894), f.joint[hal::kRightFootJoint].position_rad, 0.0);
  for (int i = 0; i < 16; ++i) DOUBLES_EQUAL(i == 8 ? 1.0 : 0.0, f.radio.channel[i], 0.0);
  CHECK(f.radio.signal_good);
  CHECK(f.imu.data_good);
  CHECK(f.is_calibrated);
  for (int i = 0; i < 4; ++i) LONGS_EQUAL(0, f.messages[i]);
}

TEST(CassieFrameConversion, CommandFrameMapsOneToOneOntoUserInBothWays) {
  hal::CommandFrame c;
  for (int i = 0; i < hal::kNumDrives; ++i) c.torque_Nm[i] = 10.0 * i - 33.25;
  for (int i = 0; i < hal::kNumTelemetry; ++i) c.telemetry[i] = static_cast<int16_t>(-100 * i + 7);
  cassie_udp::CassieUserIn u{};
  cassie_udp::from_command_frame(c, u);
  DOUBLES_EQUAL(c.torque_Nm[hal::kLeftHipRoll], u.torque[0], 0.0);   // facts §5 order
  DOUBLES_EQUAL(c.torque_Nm[hal::kLeftKnee], u.torque[3], 0.0);
  DOUBLES_EQUAL(c.torque_Nm[hal::kRightHipRoll], u.torque[5], 0.0);
  DOUBLES_EQUAL(c.torque_Nm[hal::kRightFoot], u.torque[9], 0.0);
  for (int i = 0; i < hal::kNumDrives; ++i) DOUBLES_EQUAL(c.torque_Nm[i], u.torque[i], 0.0);
  for (int i = 0; i < hal::kNumTelemetry; ++i) LONGS_EQUAL(c.telemetry[i], u.telemetry[i]);
  hal::CommandFrame back;
  cassie_udp::to_command_frame(u, back);
  for (int i = 0; i < hal::kNumDrives; ++i) DOUBLES_EQUAL(c.torque_Nm[i], back.torque_Nm[i], 0.0);
  for (int i = 0; i < hal::kNumTelemetry; ++i) LONGS_EQUAL(c.telemetry[i], back.telemetry[i]);
}
