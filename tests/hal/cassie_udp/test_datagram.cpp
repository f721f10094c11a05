// Whole datagrams: the captured golden datagrams decode to the captured values and re-encode to
// the same bytes; the controller's replies are reproduced byte for byte; wrong-size, null and
// garbage datagrams are rejected, counted, and change nothing else.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "hal/cassie_udp/cassie_out_codec.hpp"
#include "hal/cassie_udp/datagram.hpp"
#include "hal/cassie_udp/frame_conversion.hpp"
#include "tests/hal/cassie_udp/cassie_out_offsets_from_facts.hpp"
#include "tests/hal/cassie_udp/field_ref.hpp"
#include "tests/hal/cassie_udp/golden_datagrams.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using cassie_udp::CassieOut;
using cassie_udp::CassieUserIn;
using cassie_udp::CodecCounters;
using cassie_udp::DatagramStatus;
using cassie_udp::kCassieOutDatagramBytes;
using cassie_udp::kCassieUserInDatagramBytes;
using cassie_udp::PacketHeaderState;

constexpr size_t kMaxDatagram = 1600;

// Loads a golden datagram into `buffer`; returns its length.
size_t load(const golden::Datagram& d, uint8_t* buffer) {
  const size_t n = field_ref::from_hex(d.hex, buffer, kMaxDatagram);
  LONGS_EQUAL(d.length, n);
  return n;
}

const golden::Datagram& find(golden::Direction direction, int packet) {
  for (const auto& d : golden::kDatagrams) {
    if (d.direction == direction && d.packet == packet) return d;
  }
  FAIL("no such golden datagram");
  return golden::kDatagrams[0];
}

// Exact float32 comparison: the golden values carry 9 significant digits, which identify a float.
void check_float32(double expected, double decoded, const char* field) {
  const float want = static_cast<float>(expected);
  const float got = static_cast<float>(decoded);
  if (std::memcmp(&want, &got, sizeof want) != 0) {
    FAIL_TEST(field);
  }
  DOUBLES_EQUAL_TEXT(static_cast<double>(got), decoded, 0.0, field);  // widened exactly
}

// The state a peer has after n packets in lockstep, ready to process packet n+1.
PacketHeaderState after_lockstep_packets(int n) {
  PacketHeaderState s;
  s.seq_num_out = static_cast<uint8_t>(n % 256);
  s.seq_num_in_last = static_cast<uint8_t>(n % 256);
  return s;
}

// Packs `m` into bytes for an "unchanged" comparison.
void snapshot(const CassieOut& m, uint8_t* bytes) { cassie_udp::pack_cassie_out(m, bytes); }

bool same_state(const PacketHeaderState& a, const PacketHeaderState& b) {
  return a.seq_num_out == b.seq_num_out && a.seq_num_in_last == b.seq_num_in_last &&
         a.delay == b.delay && a.seq_num_in_diff == b.seq_num_in_diff;
}

// Deterministic pseudo-random bytes (xorshift32).
struct Xorshift {
  uint32_t s = 0x12345678u;
  uint32_t next() {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    return s;
  }
};

}  // namespace

TEST_GROUP(CassieDatagram) {
  uint8_t buffer[kMaxDatagram];
  uint8_t out_bytes[kMaxDatagram];
  CodecCounters counters;
  PacketHeaderState header;
};

TEST(CassieDatagram, GoldenCassieOutDatagramsDecodeToTheCapturedValues) {
  int checked = 0;
  for (const auto& d : golden::kDatagrams) {
    if (d.direction != golden::Direction::kRobotToController) continue;
    const size_t n = load(d, buffer);
    PacketHeaderState h;
    CassieOut m{};
    LONGS_EQUAL(static_cast<int>(DatagramStatus::kOk),
                static_cast<int>(cassie_udp::decode_cassie_out_datagram(buffer, n, h, m, counters)));
    LONGS_EQUAL(d.header[0], buffer[0]);
    LONGS_EQUAL(d.header[1], buffer[1]);
    for (const auto& v : golden::kCassieOutValues) {
      if (v.packet != d.packet) continue;
      for (int i = 0; i < v.count; ++i) check_float32(v.expected[i], v.get(m, i), v.field);
      ++checked;
    }
  }
  LONGS_EQUAL(195, checked);
  LONGS_EQUAL(5u, counters.accepted);
}

TEST(CassieDatagram, GoldenCassieOutDatagramsReencodeToTheSameBytes) {
  for (const auto& d : golden::kDatagrams) {
    if (d.direction != golden::Direction::kRobotToController) continue;
    const size_t n = load(d, buffer);
    PacketHeaderState h;
    CassieOut m{};
    CHECK(cassie_udp::decode_cassie_out_datagram(buffer, n, h, m, counters) == DatagramStatus::kOk);
    PacketHeaderState sender;  // the simulator's state when it sent this datagram
    sender.seq_num_out = d.header[0];
    sender.seq_num_in_last = d.header[1];
    CHECK(cassie_udp::encode_cassie_out_datagram(m, sender, out_bytes, sizeof out_bytes) ==
          DatagramStatus::kOk);
    MEMCMP_EQUAL(buffer, out_bytes, kCassieOutDatagramBytes);
  }
}

TEST(CassieDatagram, GoldenUserInDatagramsDecodeToTheCapturedValuesAndReencodeToTheSameBytes) {
  int checked = 0;
  for (const auto& d : golden::kDatagrams) {
    if (d.direction != golden::Direction::kControllerToRobot) continue;
    const size_t n = load(d, buffer);
    PacketHeaderState h;
    CassieUserIn m{};
    CHECK(cassie_udp::decode_cassie_user_in_datagram(buffer, n, h, m, counters) ==
          DatagramStatus::kOk);
    for (const auto& v : golden::kCassieUserInValues) {
      if (v.packet != d.packet) continue;
      for (int i = 0; i < v.count; ++i) check_float32(v.expected[i], v.get(m, i), v.field);
      ++checked;
    }
    PacketHeaderState sender;
    sender.seq_num_out = d.header[0];
    sender.seq_num_in_last = d.header[1];
    CHECK(cassie_udp::encode_cassie_user_in_datagram(m, sender, out_bytes, sizeof out_bytes) ==
          DatagramStatus::kOk);
    MEMCMP_EQUAL(buffer, out_bytes, kCassieUserInDatagramBytes);
  }
  LONGS_EQUAL(10, checked);
}

TEST(CassieDatagram, ControllerReproducesItsCapturedRepliesByteForByte) {
  // Run the controller end: decode each captured cassie_out datagram, build the command the
  // capture shows through the HAL command frame, encode, compare with the captured reply.
  struct Step {
    int packet;
    int lockstep_packets_before;  // -1: continue from the previous step's state
  };
  const Step steps[] = {{1, 0}, {2, -1}, {3, -1}, {1000, 999}, {3000, 2999}};
  for (const Step& step : steps) {
    if (step.lockstep_packets_before >= 0) header = after_lockstep_packets(step.lockstep_packets_before);
    const auto& in = find(golden::Direction::kRobotToController, step.packet);
    const size_t n = load(in, buffer);
    CassieOut m{};
    CHECK(cassie_udp::decode_cassie_out_datagram(buffer, n, header, m, counters) == DatagramStatus::kOk);
    LONGS_EQUAL(1, header.delay);
    LONGS_EQUAL(1, header.seq_num_in_diff);

    hal::CommandFrame command;
    for (const auto& v : golden::kCassieUserInValues) {
      if (v.packet != step.packet) continue;
      if (std::strcmp(v.field, "torque[10]") == 0) {
        for (int i = 0; i < 10; ++i) command.torque_Nm[i] = v.expected[i];
      } else {
        for (int i = 0; i < 9; ++i) command.telemetry[i] = static_cast<int16_t>(v.expected[i]);
      }
    }
    CassieUserIn user_in{};
    cassie_udp::from_command_frame(command, user_in);
    CHECK(cassie_udp::encode_cassie_user_in_datagram(user_in, header, out_bytes, sizeof out_bytes) ==
          DatagramStatus::kOk);
    const auto& reply = find(golden::Direction::kControllerToRobot, step.packet);
    load(reply, buffer);
    MEMCMP_EQUAL(buffer, out_bytes, kCassieUserInDatagramBytes);
  }
  LONGS_EQUAL(5u, counters.sequence.in_order);
}

TEST(CassieDatagram, WrongSizeDatagramsAreRejectedCountedAndChangeNothing) {
  const auto& d = find(golden::Direction::kRobotToController, 3000);
  load(d, buffer);
  CassieOut m{};
  m.pelvis.vtm_temperature = 41.5;
  header.seq_num_out = 17;
  const PacketHeaderState before = header;
  uint8_t before_bytes[cassie_udp::kCassieOutPackedBytes];
  snapshot(m, before_bytes);
  const size_t lengths[] = {0, 1, 2, 59, 60, 61, 697, 698, 700, 701, 1398, kMaxDatagram};
  for (size_t length : lengths) {
    CHECK(cassie_udp::decode_cassie_out_datagram(buffer, length, header, m, counters) ==
          DatagramStatus::kWrongSize);
  }
  const size_t n_lengths = sizeof lengths / sizeof lengths[0];
  LONGS_EQUAL(n_lengths, counters.wrong_size);
  LONGS_EQUAL(0u, counters.accepted);
  CHECK(same_state(before, header));
  uint8_t after_bytes[cassie_udp::kCassieOutPackedBytes];
  snapshot(m, after_bytes);
  MEMCMP_EQUAL(before_bytes, after_bytes, sizeof before_bytes);

  CodecCounters user_in_counters;
  CassieUserIn u{};
  u.torque[3] = 5.0;
  for (size_t length : lengths) {
    CHECK(cassie_udp::decode_cassie_user_in_datagram(buffer, length, header, u, user_in_counters) ==
          (length == kCassieUserInDatagramBytes ? DatagramStatus::kOk : DatagramStatus::kWrongSize));
    u.torque[3] = 5.0;
    header = before;
  }
  LONGS_EQUAL(n_lengths - 1, user_in_counters.wrong_size);
  LONGS_EQUAL(1u, user_in_counters.accepted);
}

TEST(CassieDatagram, NullBuffersAreRejectedAndCounted) {
  CassieOut m{};
  CassieUserIn u{};
  CHECK(cassie_udp::decode_cassie_out_datagram(nullptr, kCassieOutDatagramBytes, header, m, counters) ==
        DatagramStatus::kNullBuffer);
  CHECK(cassie_udp::decode_cassie_user_in_datagram(nullptr, kCassieUserInDatagramBytes, header, u,
                                                   counters) == DatagramStatus::kNullBuffer);
  LONGS_EQUAL(2u, counters.null_buffer);
  LONGS_EQUAL(0u, counters.accepted);
  CHECK(cassie_udp::encode_cassie_out_datagram(m, header, nullptr, 4096) == DatagramStatus::kNullBuffer);
  CHECK(cassie_udp::encode_cassie_user_in_datagram(u, header, nullptr, 4096) ==
        DatagramStatus::kNullBuffer);
}

TEST(CassieDatagram, EncodersRefuseBuffersBelowTheDatagramSizeAndWriteNothing) {
  CassieOut m{};
  CassieUserIn u{};
  std::memset(out_bytes, 0x5A, sizeof out_bytes);
  CHECK(cassie_udp::encode_cassie_out_datagram(m, header, out_bytes, kCassieOutDatagramBytes - 1) ==
        DatagramStatus::kBufferTooSmall);
  CHECK(cassie_udp::encode_cassie_user_in_datagram(u, header, out_bytes, kCassieUserInDatagramBytes - 1) ==
        DatagramStatus::kBufferTooSmall);
  for (size_t k = 0; k < sizeof out_bytes; ++k) LONGS_EQUAL(0x5A, out_bytes[k]);
  CHECK(cassie_udp::encode_cassie_out_datagram(m, header, out_bytes, kCassieOutDatagramBytes) ==
        DatagramStatus::kOk);
  LONGS_EQUAL(0x5A, out_bytes[kCassieOutDatagramBytes]);  // exactly 699 bytes written
  CHECK(cassie_udp::encode_cassie_user_in_datagram(u, header, out_bytes, kCassieUserInDatagramBytes) ==
        DatagramStatus::kOk);
}

TEST(CassieDatagram, RightSizeDatagramWithANonBooleanBoolByteIsRejectedAtEveryBoolOffset) {
  const auto& d = find(golden::Direction::kRobotToController, 1000);
  int bool_fields = 0;
  for (const auto& row : cassie_out_facts::kRows) {
    if (row.type != field_ref::WireType::kBool) continue;
    ++bool_fields;
    load(d, buffer);
    CassieOut m{};
    const PacketHeaderState before = header;
    buffer[cassie_udp::kPacketHeaderBytes + row.offset] = 2;
    CHECK_TEXT(cassie_udp::decode_cassie_out_datagram(buffer, kCassieOutDatagramBytes, header, m,
                                                      counters) == DatagramStatus::kNonBooleanByte,
               row.name);
    CHECK(same_state(before, header));
    DOUBLES_EQUAL(0.0, m.left_leg.knee_drive.position, 0.0);  // untouched
  }
  LONGS_EQUAL(10, bool_fields);
  LONGS_EQUAL(10u, counters.non_boolean);
  LONGS_EQUAL(0u, counters.accepted);
}

TEST(CassieDatagram, RandomGarbageDatagramsAreAllRejectedAndCounted) {
  Xorshift rng;
  CassieOut m{};
  const PacketHeaderState before = header;
  uint32_t expected_wrong_size = 0;
  uint32_t expected_right_size = 0;
  for (int k = 0; k < 3000; ++k) {
    // every third datagram has exactly the cassie_out size, the others a random size
    const size_t length = k % 3 == 0 ? kCassieOutDatagramBytes : rng.next() % kMaxDatagram;
    for (size_t b = 0; b < length; ++b) buffer[b] = static_cast<uint8_t>(rng.next());
    if (length == kCassieOutDatagramBytes) {
      ++expected_right_size;
    } else {
      ++expected_wrong_size;
    }
    const DatagramStatus status =
        cassie_udp::decode_cassie_out_datagram(buffer, length, header, m, counters);
    CHECK(status != DatagramStatus::kOk);
  }
  LONGS_EQUAL(expected_wrong_size, counters.wrong_size);
  CHECK(expected_right_size >= 1000u);
  LONGS_EQUAL(expected_right_size, counters.non_boolean);
  LONGS_EQUAL(0u, counters.accepted);
  CHECK(same_state(before, header));
  LONGS_EQUAL(0, m.left_leg.knee_drive.status_word);
}

TEST(CassieDatagram, AcceptedDatagramsAdvanceTheHeaderAndAccountTheSequence) {
  const auto& d = find(golden::Direction::kRobotToController, 1);
  load(d, buffer);
  CassieOut m{};
  // Header bytes {peer number, loop-back}: 1, 2, 2 (repeat), 6 (3 lost).
  const uint8_t numbers[] = {1, 2, 2, 6};
  for (uint8_t number : numbers) {
    buffer[0] = number;
    buffer[1] = header.seq_num_out;
    CHECK(cassie_udp::decode_cassie_out_datagram(buffer, kCassieOutDatagramBytes, header, m, counters) ==
          DatagramStatus::kOk);
  }
  LONGS_EQUAL(4u, counters.accepted);
  LONGS_EQUAL(2u, counters.sequence.in_order);
  LONGS_EQUAL(1u, counters.sequence.repeated);
  LONGS_EQUAL(1u, counters.sequence.loss_events);
  LONGS_EQUAL(3u, counters.sequence.lost_packets);
  LONGS_EQUAL(4, header.seq_num_out);
  LONGS_EQUAL(6, header.seq_num_in_last);
  LONGS_EQUAL(1, counters.sequence.last_delay);
}

TEST(CassieDatagram, DecodeSanitisesUnknownDiagnosticCodes) {
  const auto& d = find(golden::Direction::kRobotToController, 2);
  load(d, buffer);
  const size_t messages = cassie_udp::kPacketHeaderBytes + 689;  // facts appendix
  const int16_t sent[4] = {700, 999, -5, 645};
  for (int k = 0; k < 4; ++k) {
    const uint16_t bits = static_cast<uint16_t>(sent[k]);
    buffer[messages + 2 * k] = static_cast<uint8_t>(bits & 0xFF);
    buffer[messages + 2 * k + 1] = static_cast<uint8_t>(bits >> 8);
  }
  CassieOut m{};
  CHECK(cassie_udp::decode_cassie_out_datagram(buffer, kCassieOutDatagramBytes, header, m, counters) ==
        DatagramStatus::kOk);
  LONGS_EQUAL(700, m.messages[0]);
  LONGS_EQUAL(0, m.messages[1]);
  LONGS_EQUAL(0, m.messages[2]);
  LONGS_EQUAL(645, m.messages[3]);
}

TEST(CassieDatagram, NanOnTheWireArrivesAsNanInTheMessageAndTheSensorFrame) {
  const auto& d = find(golden::Direction::kRobotToController, 1000);
  load(d, buffer);
  // leftLeg.kneeDrive.torque at payload offset 432, pelvis.vectorNav.orientation[0] at 306.
  const size_t knee_torque = cassie_udp::kPacketHeaderBytes + 432;
  const size_t q_w = cassie_udp::kPacketHeaderBytes + 306;
  const uint8_t quiet_nan[4] = {0x00, 0x00, 0xC0, 0x7F};
  const uint8_t plus_inf[4] = {0x00, 0x00, 0x80, 0x7F};
  std::memcpy(buffer + knee_torque, quiet_nan, 4);
  std::memcpy(buffer + q_w, plus_inf, 4);
  CassieOut m{};
  CHECK(cassie_udp::decode_cassie_out_datagram(buffer, kCassieOutDatagramBytes, header, m, counters) ==
        DatagramStatus::kOk);
  CHECK(std::isnan(m.left_leg.knee_drive.torque));
  CHECK(std::isinf(m.pelvis.vector_nav.orientation[0]));
  hal::SensorFrame frame;
  cassie_udp::to_sensor_frame(m, frame);
  CHECK(std::isnan(frame.drive[hal::kLeftKnee].torque_Nm));
  CHECK(std::isinf(frame.imu.q_WI_wxyz[0]));
  // Everything else of the golden packet is finite.
  CHECK(std::isfinite(frame.drive[hal::kRightKnee].torque_Nm));
}
