// cassie_user_in_t payload codec against the facts' appendix table (torque[10] float32 at 0,
// telemetry[9] int16 at 40), round trip, narrowing.
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "hal/cassie_udp/cassie_user_in.hpp"
#include "hal/cassie_udp/cassie_user_in_codec.hpp"
#include "tests/hal/cassie_udp/field_ref.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using cassie_udp::CassieUserIn;
using cassie_udp::kCassieUserInPackedBytes;
using field_ref::WireType;

// Facts appendix, "cassie_user_in_t packed layout".
constexpr field_ref::LayoutRow<CassieUserIn> kRows[] = {
    {0, "torque[10]", WireType::kF32, 10,
     [](CassieUserIn& s, int i) { return field_ref::ref(s.torque[i]); }},
    {40, "telemetry[9]", WireType::kI16, 9,
     [](CassieUserIn& s, int i) { return field_ref::ref(s.telemetry[i]); }},
};

void fill_distinct(CassieUserIn& s) {
  int n = 0;
  for (const auto& row : kRows) {
    for (int i = 0; i < row.count; ++i, ++n) {
      field_ref::set(row.get(s, i), field_ref::distinct_value(row.type, n));
    }
  }
}

}  // namespace

TEST_GROUP(CassieUserInCodec) {};

TEST(CassieUserInCodec, PackPutsEveryFieldAtTheOffsetOfTheFactsTable) {
  CassieUserIn s{};
  fill_distinct(s);
  uint8_t payload[kCassieUserInPackedBytes];
  std::memset(payload, 0xEE, sizeof payload);
  cassie_udp::pack_cassie_user_in(s, payload);
  for (const auto& row : kRows) {
    const size_t size = field_ref::wire_size(row.type);
    for (int i = 0; i < row.count; ++i) {
      CHECK(row.get(s, i).type == row.type);
      uint8_t expected[4];
      field_ref::expected_bytes(row.type, field_ref::get(row.get(s, i)), expected);
      MEMCMP_EQUAL_TEXT(expected, payload + row.offset + i * size, size, row.name);
    }
  }
  LONGS_EQUAL(58, 40 + 9 * 2);
}

TEST(CassieUserInCodec, UnpackReadsEveryFieldFromTheOffsetOfTheFactsTable) {
  CassieUserIn want{};
  fill_distinct(want);
  uint8_t payload[kCassieUserInPackedBytes] = {};
  for (const auto& row : kRows) {
    const size_t size = field_ref::wire_size(row.type);
    for (int i = 0; i < row.count; ++i) {
      field_ref::expected_bytes(row.type, field_ref::get(row.get(want, i)),
                                payload + row.offset + i * size);
    }
  }
  CassieUserIn got{};
  cassie_udp::unpack_cassie_user_in(payload, got);
  for (int i = 0; i < 10; ++i) DOUBLES_EQUAL(want.torque[i], got.torque[i], 0.0);
  for (int i = 0; i < 9; ++i) LONGS_EQUAL(want.telemetry[i], got.telemetry[i]);
}

TEST(CassieUserInCodec, TelemetryIsNotSanitisedAndKeepsItsSign) {
  CassieUserIn s{};
  s.telemetry[0] = -32768;
  s.telemetry[8] = 32767;
  s.telemetry[4] = -1;
  uint8_t payload[kCassieUserInPackedBytes];
  cassie_udp::pack_cassie_user_in(s, payload);
  LONGS_EQUAL(0x00, payload[40]);
  LONGS_EQUAL(0x80, payload[41]);
  LONGS_EQUAL(0xFF, payload[48]);
  LONGS_EQUAL(0xFF, payload[49]);
  CassieUserIn back{};
  cassie_udp::unpack_cassie_user_in(payload, back);
  LONGS_EQUAL(-32768, back.telemetry[0]);
  LONGS_EQUAL(32767, back.telemetry[8]);
  LONGS_EQUAL(-1, back.telemetry[4]);
}

TEST(CassieUserInCodec, RoundTripRoundsTorqueToNearestFloat32AndSaturatesHugeValues) {
  CassieUserIn s{};
  s.torque[0] = 12.3456789012345;
  s.torque[1] = 1e300;
  s.torque[2] = std::numeric_limits<double>::quiet_NaN();
  uint8_t payload[kCassieUserInPackedBytes];
  cassie_udp::pack_cassie_user_in(s, payload);
  CassieUserIn back{};
  cassie_udp::unpack_cassie_user_in(payload, back);
  DOUBLES_EQUAL(static_cast<double>(static_cast<float>(12.3456789012345)), back.torque[0], 0.0);
  DOUBLES_EQUAL(static_cast<double>(FLT_MAX), back.torque[1], 0.0);
  CHECK(std::isnan(back.torque[2]));
}
