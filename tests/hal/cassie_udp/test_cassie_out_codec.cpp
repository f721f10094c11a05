// cassie_out_t payload codec against the facts: every field at the offset of the facts' appendix
// table (pack and unpack, the table taken as data from the facts, not from the codec), each field
// touching only its own bytes, round trip, DiagnosticCodes sanitising, float32 narrowing.
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "hal/cassie_udp/cassie_out.hpp"
#include "hal/cassie_udp/cassie_out_codec.hpp"
#include "tests/hal/cassie_udp/cassie_out_offsets_from_facts.hpp"
#include "tests/hal/cassie_udp/field_ref.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using cassie_udp::CassieOut;
using cassie_udp::kCassieOutPackedBytes;
using field_ref::WireType;

constexpr int kNumRows = static_cast<int>(sizeof cassie_out_facts::kRows / sizeof cassie_out_facts::kRows[0]);

// Gives every element of every field of `s` a distinct value (field_ref::distinct_value); the
// element numbering follows the table rows.
void fill_distinct(CassieOut& s) {
  int n = 0;
  for (const auto& row : cassie_out_facts::kRows) {
    for (int i = 0; i < row.count; ++i, ++n) {
      double v = field_ref::distinct_value(row.type, n);
      // messages[] must stay DiagnosticCodes for the unpack direction
      if (row.type == WireType::kI16) v = 600 + 5 * i;
      field_ref::set(row.get(s, i), v);
    }
  }
}

// The messages[] codes of facts §1 (transcribed here, independent of diagnostic_codes.hpp).
constexpr int kFactsCodes[] = {5,   6,   7,   8,   10,  11,  200, 205, 210, 215, 220, 221, 225, 230,
                               231, 235, 236, 240, 241, 242, 245, 246, 400, 410, 411, 590, 600, 605,
                               610, 615, 620, 625, 630, 635, 640, 645, 700, 701, 703, 704};

bool in_facts_codes(int v) {
  if (v == 0) return true;
  for (int c : kFactsCodes) {
    if (c == v) return true;
  }
  return false;
}

uint32_t f32_bits_at(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 |
         static_cast<uint32_t>(p[2]) << 16 | static_cast<uint32_t>(p[3]) << 24;
}

}  // namespace

TEST_GROUP(CassieOutCodec) {};

TEST(CassieOutCodec, FactsTableTilesThe697BytePayloadWithoutGaps) {
  int next = 0;
  for (const auto& row : cassie_out_facts::kRows) {
    LONGS_EQUAL_TEXT(next, row.offset, row.name);
    next += row.count * static_cast<int>(field_ref::wire_size(row.type));
  }
  LONGS_EQUAL(static_cast<int>(kCassieOutPackedBytes), next);
  LONGS_EQUAL(127, kNumRows);
}

TEST(CassieOutCodec, StructMemberTypesMatchThePackedTypesOfTheFacts) {
  CassieOut s{};
  for (const auto& row : cassie_out_facts::kRows) {
    for (int i = 0; i < row.count; ++i) {
      CHECK_TEXT(row.get(s, i).type == row.type, row.name);
    }
  }
}

TEST(CassieOutCodec, PackPutsEveryFieldAtTheOffsetOfTheFactsTable) {
  CassieOut s{};
  fill_distinct(s);
  uint8_t payload[kCassieOutPackedBytes];
  std::memset(payload, 0xEE, sizeof payload);
  cassie_udp::pack_cassie_out(s, payload);
  for (const auto& row : cassie_out_facts::kRows) {
    const size_t size = field_ref::wire_size(row.type);
    for (int i = 0; i < row.count; ++i) {
      uint8_t expected[4];
      field_ref::expected_bytes(row.type, field_ref::get(row.get(s, i)), expected);
      MEMCMP_EQUAL_TEXT(expected, payload + row.offset + i * size, size, row.name);
    }
  }
}

TEST(CassieOutCodec, EachFieldElementAloneChangesOnlyItsOwnBytes) {
  uint8_t payload[kCassieOutPackedBytes];
  int n = 0;
  for (const auto& row : cassie_out_facts::kRows) {
    const size_t size = field_ref::wire_size(row.type);
    for (int i = 0; i < row.count; ++i, ++n) {
      CassieOut s{};
      const double v = field_ref::distinct_value(row.type, n);
      field_ref::set(row.get(s, i), v);
      cassie_udp::pack_cassie_out(s, payload);
      uint8_t expected[4];
      field_ref::expected_bytes(row.type, v, expected);
      const size_t begin = static_cast<size_t>(row.offset) + static_cast<size_t>(i) * size;
      for (size_t k = 0; k < kCassieOutPackedBytes; ++k) {
        const uint8_t want = (k >= begin && k < begin + size) ? expected[k - begin] : 0u;
        if (payload[k] != want) {
          FAIL_TEST(row.name);
        }
      }
    }
  }
}

TEST(CassieOutCodec, UnpackReadsEveryFieldFromTheOffsetOfTheFactsTable) {
  // Build the payload byte by byte from the facts table, then unpack.
  CassieOut want{};
  fill_distinct(want);
  uint8_t payload[kCassieOutPackedBytes];
  std::memset(payload, 0, sizeof payload);
  for (const auto& row : cassie_out_facts::kRows) {
    const size_t size = field_ref::wire_size(row.type);
    for (int i = 0; i < row.count; ++i) {
      field_ref::expected_bytes(row.type, field_ref::get(row.get(want, i)),
                                payload + row.offset + i * size);
    }
  }
  CassieOut got{};
  cassie_udp::unpack_cassie_out(payload, got);
  for (const auto& row : cassie_out_facts::kRows) {
    for (int i = 0; i < row.count; ++i) {
      DOUBLES_EQUAL_TEXT(field_ref::get(row.get(want, i)), field_ref::get(row.get(got, i)), 0.0,
                         row.name);
    }
  }
}

TEST(CassieOutCodec, RoundTripIsExactForFloat32Values) {
  CassieOut a{};
  fill_distinct(a);
  uint8_t payload[kCassieOutPackedBytes];
  cassie_udp::pack_cassie_out(a, payload);
  CassieOut b{};
  cassie_udp::unpack_cassie_out(payload, b);
  for (const auto& row : cassie_out_facts::kRows) {
    for (int i = 0; i < row.count; ++i) {
      DOUBLES_EQUAL_TEXT(field_ref::get(row.get(a, i)), field_ref::get(row.get(b, i)), 0.0,
                         row.name);
    }
  }
  uint8_t again[kCassieOutPackedBytes];
  cassie_udp::pack_cassie_out(b, again);
  MEMCMP_EQUAL(payload, again, sizeof payload);
}

TEST(CassieOutCodec, RoundTripRoundsDoublesToNearestFloat32) {
  CassieOut a{};
  a.left_leg.knee_drive.position = -1.1996688842773438123;  // not float-exact
  a.pelvis.vector_nav.orientation[1] = 0.1;
  uint8_t payload[kCassieOutPackedBytes];
  cassie_udp::pack_cassie_out(a, payload);
  CassieOut b{};
  cassie_udp::unpack_cassie_out(payload, b);
  DOUBLES_EQUAL(static_cast<double>(static_cast<float>(a.left_leg.knee_drive.position)),
                b.left_leg.knee_drive.position, 0.0);
  // 0.1 -> 0x3dcccccd (round to nearest; truncation would give ...cc)
  LONGS_EQUAL(0x3dcccccdu, f32_bits_at(payload + 310));
  DOUBLES_EQUAL(static_cast<double>(0.1f), b.pelvis.vector_nav.orientation[1], 0.0);
}

TEST(CassieOutCodec, UnpackKeepsExactlyTheDiagnosticCodesOfTheFactsAndZeroesTheRest) {
  // Facts §1: checked for −5…2000 against Agility's library; we add the int16 extremes.
  uint8_t payload[kCassieOutPackedBytes] = {};
  int survivors = 0;
  for (int v = -5; v <= 2002; ++v) {
    const int value = v == 2001 ? -32768 : v == 2002 ? 32767 : v;
    const uint16_t bits = static_cast<uint16_t>(value & 0xFFFF);
    for (int k = 0; k < 4; ++k) {
      payload[689 + 2 * k] = static_cast<uint8_t>(bits & 0xFF);
      payload[690 + 2 * k] = static_cast<uint8_t>(bits >> 8);
    }
    CassieOut s{};
    cassie_udp::unpack_cassie_out(payload, s);
    const int expected = in_facts_codes(value) ? value : 0;
    for (int k = 0; k < 4; ++k) LONGS_EQUAL(expected, s.messages[k]);
    if (s.messages[0] != 0) ++survivors;
  }
  LONGS_EQUAL(40, survivors);
}

TEST(CassieOutCodec, PackWritesMessagesUnsanitised) {
  CassieOut s{};
  s.messages[2] = 999;  // not a code: Agility's pack writes it, only unpack drops it
  uint8_t payload[kCassieOutPackedBytes];
  cassie_udp::pack_cassie_out(s, payload);
  LONGS_EQUAL(0xE7, payload[693]);
  LONGS_EQUAL(0x03, payload[694]);
}

TEST(CassieOutCodec, FiniteDoublesBeyondFloat32RangeSaturateInsteadOfBecomingInfinite) {
  CassieOut s{};
  s.pelvis.target_pc.task_execution_time = 1e39;                        // offset 108
  s.pelvis.target_pc.cpu_temperature = -std::numeric_limits<double>::max();  // offset 116
  s.pelvis.battery.state_of_charge = 1e-50;                             // offset 121, underflows
  uint8_t payload[kCassieOutPackedBytes];
  cassie_udp::pack_cassie_out(s, payload);
  LONGS_EQUAL(0x7f7fffffu, f32_bits_at(payload + 108));  // +FLT_MAX
  LONGS_EQUAL(0xff7fffffu, f32_bits_at(payload + 116));  // -FLT_MAX
  LONGS_EQUAL(0x00000000u, f32_bits_at(payload + 121));
  CassieOut back{};
  cassie_udp::unpack_cassie_out(payload, back);
  DOUBLES_EQUAL(static_cast<double>(FLT_MAX), back.pelvis.target_pc.task_execution_time, 0.0);
  CHECK(std::isfinite(back.pelvis.target_pc.cpu_temperature));
}

TEST(CassieOutCodec, NonFiniteValuesPassThroughBothWays) {
  CassieOut s{};
  s.left_leg.hip_roll_drive.position = std::numeric_limits<double>::quiet_NaN();  // offset 334
  s.left_leg.hip_roll_drive.velocity = std::numeric_limits<double>::infinity();   // offset 338
  s.left_leg.hip_roll_drive.torque = -std::numeric_limits<double>::infinity();    // offset 342
  uint8_t payload[kCassieOutPackedBytes];
  cassie_udp::pack_cassie_out(s, payload);
  const uint32_t nan_bits = f32_bits_at(payload + 334);
  LONGS_EQUAL(0x7f800000u, nan_bits & 0x7f800000u);
  CHECK(nan_bits & 0x007fffffu);
  LONGS_EQUAL(0x7f800000u, f32_bits_at(payload + 338));
  LONGS_EQUAL(0xff800000u, f32_bits_at(payload + 342));
  CassieOut back{};
  cassie_udp::unpack_cassie_out(payload, back);
  CHECK(std::isnan(back.left_leg.hip_roll_drive.position));
  CHECK(std::isinf(back.left_leg.hip_roll_drive.velocity) && back.left_leg.hip_roll_drive.velocity > 0);
  CHECK(std::isinf(back.left_leg.hip_roll_drive.torque) && back.left_leg.hip_roll_drive.torque < 0);
}

TEST(CassieOutCodec, BoolBytesOtherThanZeroOrOneAreCountedAndReadAsTrue) {
  uint8_t payload[kCassieOutPackedBytes] = {};
  LONGS_EQUAL(0, cassie_udp::count_non_boolean_bytes_cassie_out(payload));
  int bool_rows = 0;
  for (const auto& row : cassie_out_facts::kRows) {
    if (row.type != WireType::kBool) continue;
    ++bool_rows;
    payload[row.offset] = 1;
    LONGS_EQUAL_TEXT(0, cassie_udp::count_non_boolean_bytes_cassie_out(payload), row.name);
    payload[row.offset] = 0x80;
    LONGS_EQUAL_TEXT(1, cassie_udp::count_non_boolean_bytes_cassie_out(payload), row.name);
    CassieOut s{};
    cassie_udp::unpack_cassie_out(payload, s);
    DOUBLES_EQUAL_TEXT(1.0, field_ref::get(row.get(s, 0)), 0.0, row.name);
    payload[row.offset] = 0;
  }
  LONGS_EQUAL(10, bool_rows);
  // A non-bool byte with a large value is not a bool byte.
  payload[322] = 0xFF;  // pelvis.medullaCounter
  LONGS_EQUAL(0, cassie_udp::count_non_boolean_bytes_cassie_out(payload));
}

TEST(CassieOutCodec, WorksOnUnalignedBuffers) {
  CassieOut a{};
  fill_distinct(a);
  alignas(8) uint8_t storage[kCassieOutPackedBytes + 8];
  uint8_t aligned[kCassieOutPackedBytes];
  cassie_udp::pack_cassie_out(a, aligned);
  for (int shift = 1; shift < 8; ++shift) {
    cassie_udp::pack_cassie_out(a, storage + shift);
    MEMCMP_EQUAL(aligned, storage + shift, kCassieOutPackedBytes);
    CassieOut b{};
    cassie_udp::unpack_cassie_out(storage + shift, b);
    DOUBLES_EQUAL(a.right_leg.foot_joint.velocity, b.right_leg.foot_joint.velocity, 0.0);
  }
}
