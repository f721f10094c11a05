// libFuzzer entry point for the Cassie UDP codec (run by tools/fuzz.sh under ASan/UBSan).
//
// Arbitrary bytes go to both datagram decoders as they are (exercising the size checks), and, when
// the input is long enough, its first 699 / 60 bytes as a right-size datagram (exercising the
// payload paths). Besides the sanitizers, every input is checked against properties the codec
// promises; a violation traps, which libFuzzer reports as a crash:
//   - a rejected datagram changes neither the message nor the header state, and is counted once;
//   - an accepted one is counted, takes the peer number from byte 0, leaves only DiagnosticCodes
//     in messages[], and decode(encode(message)) re-encodes to the same bytes (stable round trip);
//   - to_sensor_frame copies bit for bit (spot checks).
// The file is also compiled into the unit tests (tests/fuzz/test_fuzz_cassie_out_decoder.cpp
// drives it over the golden datagrams), so it must stay warning-free under g++ as well.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "hal/cassie_udp/cassie_out_codec.hpp"
#include "hal/cassie_udp/cassie_user_in_codec.hpp"
#include "hal/cassie_udp/datagram.hpp"
#include "hal/cassie_udp/diagnostic_codes.hpp"
#include "hal/cassie_udp/frame_conversion.hpp"

namespace {

using cassie_udp::CassieOut;
using cassie_udp::CassieUserIn;
using cassie_udp::CodecCounters;
using cassie_udp::DatagramStatus;
using cassie_udp::PacketHeaderState;

void require(bool condition) {
  if (!condition) __builtin_trap();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_state(const PacketHeaderState& a, const PacketHeaderState& b) {
  return a.seq_num_out == b.seq_num_out && a.seq_num_in_last == b.seq_num_in_last &&
         a.delay == b.delay && a.seq_num_in_diff == b.seq_num_in_diff;
}

uint32_t rejected(const CodecCounters& c) { return c.null_buffer + c.wrong_size + c.non_boolean; }

void fuzz_cassie_out(const uint8_t* data, size_t size) {
  PacketHeaderState header;
  header.seq_num_out = size > 0 ? data[size - 1] : 0;  // arbitrary but reproducible prior state
  const PacketHeaderState before = header;
  CodecCounters counters;
  CassieOut message{};
  message.pelvis.vtm_temperature = 12.5;  // a marker: must survive a rejection
  uint8_t before_bytes[cassie_udp::kCassieOutPackedBytes];
  cassie_udp::pack_cassie_out(message, before_bytes);

  const DatagramStatus status =
      cassie_udp::decode_cassie_out_datagram(data, size, header, message, counters);
  if (status != DatagramStatus::kOk) {
    require(counters.accepted == 0 && rejected(counters) == 1);
    require(same_state(before, header));
    uint8_t after_bytes[cassie_udp::kCassieOutPackedBytes];
    cassie_udp::pack_cassie_out(message, after_bytes);
    require(std::memcmp(before_bytes, after_bytes, sizeof before_bytes) == 0);
    return;
  }
  require(size == cassie_udp::kCassieOutDatagramBytes);
  require(counters.accepted == 1 && rejected(counters) == 0);
  require(header.seq_num_in_last == data[0]);
  require(header.seq_num_out == static_cast<uint8_t>(before.seq_num_out + 1u));
  for (int16_t code : message.messages) require(cassie_udp::is_diagnostic_code(code));

  PacketHeaderState sender;
  sender.seq_num_out = data[0];
  sender.seq_num_in_last = data[1];
  uint8_t once[cassie_udp::kCassieOutDatagramBytes];
  require(cassie_udp::encode_cassie_out_datagram(message, sender, once, sizeof once) ==
          DatagramStatus::kOk);
  require(once[0] == data[0] && once[1] == data[1]);
  PacketHeaderState again_header;
  CassieOut again{};
  require(cassie_udp::decode_cassie_out_datagram(once, sizeof once, again_header, again, counters) ==
          DatagramStatus::kOk);
  uint8_t twice[cassie_udp::kCassieOutDatagramBytes];
  require(cassie_udp::encode_cassie_out_datagram(again, sender, twice, sizeof twice) ==
          DatagramStatus::kOk);
  require(std::memcmp(once, twice, sizeof once) == 0);

  hal::SensorFrame frame;
  cassie_udp::to_sensor_frame(message, frame);
  require(same_bits(frame.drive[hal::kLeftKnee].torque_Nm, message.left_leg.knee_drive.torque));
  require(same_bits(frame.drive[hal::kRightFoot].position_rad, message.right_leg.foot_drive.position));
  require(same_bits(frame.joint[hal::kRightTarsus].velocity_rad_s,
                    message.right_leg.tarsus_joint.velocity));
  require(same_bits(frame.imu.q_WI_wxyz[3], message.pelvis.vector_nav.orientation[3]));
  require(same_bits(frame.radio.channel[15], message.pelvis.radio.channel[15]));
  require(frame.is_calibrated == message.is_calibrated);
}

void fuzz_user_in(const uint8_t* data, size_t size) {
  PacketHeaderState header;
  const PacketHeaderState before = header;
  CodecCounters counters;
  CassieUserIn message{};
  message.telemetry[8] = 77;
  const DatagramStatus status =
      cassie_udp::decode_cassie_user_in_datagram(data, size, header, message, counters);
  if (status != DatagramStatus::kOk) {
    require(counters.accepted == 0 && rejected(counters) == 1);
    require(same_state(before, header) && message.telemetry[8] == 77);
    return;
  }
  require(size == cassie_udp::kCassieUserInDatagramBytes && counters.accepted == 1);
  require(header.seq_num_in_last == data[0] && header.seq_num_out == 1);
  // Every 60-byte datagram is a message: outside NaN payload bits, re-encoding gives the input.
  PacketHeaderState sender;
  sender.seq_num_out = data[0];
  sender.seq_num_in_last = data[1];
  uint8_t once[cassie_udp::kCassieUserInDatagramBytes];
  require(cassie_udp::encode_cassie_user_in_datagram(message, sender, once, sizeof once) ==
          DatagramStatus::kOk);
  require(std::memcmp(once + 2 + 40, data + 2 + 40, 18) == 0);  // telemetry: exact
  hal::CommandFrame command;
  cassie_udp::to_command_frame(message, command);
  CassieUserIn back{};
  cassie_udp::from_command_frame(command, back);
  for (int i = 0; i < 10; ++i) require(same_bits(back.torque[i], message.torque[i]));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz_cassie_out(data, size);
  fuzz_user_in(data, size);
  if (size >= cassie_udp::kCassieOutDatagramBytes) {
    fuzz_cassie_out(data, cassie_udp::kCassieOutDatagramBytes);
  }
  if (size >= cassie_udp::kCassieUserInDatagramBytes) {
    fuzz_user_in(data, cassie_udp::kCassieUserInDatagramBytes);
  }
  return 0;
}
