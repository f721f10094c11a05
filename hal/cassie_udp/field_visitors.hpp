#pragma once
// The operations applied field by field to a packed message. A message layout (cassie_out_layout.hpp,
// cassie_user_in_layout.hpp) lists its fields once, in declaration order, by calling
// `v.field(x)` (or `v.diagnostic(x)` for DiagnosticCodes) on a visitor; these visitors give that
// one list its meanings: count the packed bytes (at compile time), pack, unpack, and check that
// every bool byte is 0 or 1. The per-type encodings are those of facts §1: double -> float32,
// bool -> 1 byte, uint8 1, int16/uint16 2, int32/uint32 4, all little-endian, no padding.
#include <cstddef>
#include <cstdint>

#include "hal/cassie_udp/diagnostic_codes.hpp"
#include "hal/cassie_udp/little_endian.hpp"

namespace cassie_udp {
namespace wire {

// Packed size of a layout; constexpr so each message's size is a static_assert.
struct PackedSizeCounter {
  size_t bytes = 0;
  constexpr void field(const double&) { bytes += 4; }
  constexpr void field(const bool&) { bytes += 1; }
  constexpr void field(const uint8_t&) { bytes += 1; }
  constexpr void field(const uint16_t&) { bytes += 2; }
  constexpr void field(const int16_t&) { bytes += 2; }
  constexpr void field(const int32_t&) { bytes += 4; }
  constexpr void field(const uint32_t&) { bytes += 4; }
  constexpr void diagnostic(const int16_t&) { bytes += 2; }
  template <class T, size_t N>
  constexpr void field(T (&array)[N]) {
    for (auto& x : array) field(x);
  }
  template <class T, size_t N>
  constexpr void diagnostic(T (&array)[N]) {
    for (auto& x : array) diagnostic(x);
  }
};

// Writes fields at consecutive positions of `out`; the caller provides the full packed size.
class PayloadWriter {
 public:
  explicit PayloadWriter(uint8_t* out) : out_(out) {}
  void field(const double& x) { store_f32(advance(4), x); }
  void field(const bool& b) { *advance(1) = static_cast<uint8_t>(b ? 1u : 0u); }
  void field(const uint8_t& x) { *advance(1) = x; }
  void field(const uint16_t& x) { store_u16(advance(2), x); }
  void field(const int16_t& x) { store_u16(advance(2), static_cast<uint16_t>(x)); }
  void field(const int32_t& x) { store_u32(advance(4), static_cast<uint32_t>(x)); }
  void field(const uint32_t& x) { store_u32(advance(4), x); }
  // Agility's pack writes messages[] as they are; only unpack sanitises.
  void diagnostic(const int16_t& x) { field(x); }
  template <class T, size_t N>
  void field(T (&array)[N]) {
    for (auto& x : array) field(x);
  }
  template <class T, size_t N>
  void diagnostic(T (&array)[N]) {
    for (auto& x : array) diagnostic(x);
  }
  size_t bytes_written() const { return position_; }

 private:
  uint8_t* advance(size_t n) {
    uint8_t* p = out_ + position_;
    position_ += n;
    return p;
  }
  uint8_t* out_;
  size_t position_ = 0;
};

// Reads fields from consecutive positions of `in`, with Agility's unpack semantics: float32
// widened to double, a bool byte is true iff it is non-zero, unknown diagnostic codes become 0.
class PayloadReader {
 public:
  explicit PayloadReader(const uint8_t* in) : in_(in) {}
  void field(double& x) { x = load_f32(advance(4)); }
  void field(bool& b) { b = *advance(1) != 0u; }
  void field(uint8_t& x) { x = *advance(1); }
  void field(uint16_t& x) { x = load_u16(advance(2)); }
  void field(int16_t& x) { x = to_i16(load_u16(advance(2))); }
  void field(int32_t& x) { x = to_i32(load_u32(advance(4))); }
  void field(uint32_t& x) { x = load_u32(advance(4)); }
  void diagnostic(int16_t& x) { x = sanitise_diagnostic_code(to_i16(load_u16(advance(2)))); }
  template <class T, size_t N>
  void field(T (&array)[N]) {
    for (auto& x : array) field(x);
  }
  template <class T, size_t N>
  void diagnostic(T (&array)[N]) {
    for (auto& x : array) diagnostic(x);
  }
  size_t bytes_read() const { return position_; }

 private:
  const uint8_t* advance(size_t n) {
    const uint8_t* p = in_ + position_;
    position_ += n;
    return p;
  }
  const uint8_t* in_;
  size_t position_ = 0;
};

// Counts the bool bytes of a packed payload that are neither 0 nor 1. Agility's pack only ever
// writes 0 or 1, so such a byte marks a datagram of the right size that is not a packed message.
// Visits a const message only for its layout; the message's values are never read.
class BooleanByteCheck {
 public:
  explicit BooleanByteCheck(const uint8_t* in) : in_(in) {}
  void field(const double&) { position_ += 4; }
  void field(const bool&) {
    if (in_[position_] > 1u) ++non_boolean_bytes_;
    position_ += 1;
  }
  void field(const uint8_t&) { position_ += 1; }
  void field(const uint16_t&) { position_ += 2; }
  void field(const int16_t&) { position_ += 2; }
  void field(const int32_t&) { position_ += 4; }
  void field(const uint32_t&) { position_ += 4; }
  void diagnostic(const int16_t&) { position_ += 2; }
  template <class T, size_t N>
  void field(T (&array)[N]) {
    for (auto& x : array) field(x);
  }
  template <class T, size_t N>
  void diagnostic(T (&array)[N]) {
    for (auto& x : array) diagnostic(x);
  }
  int non_boolean_bytes() const { return non_boolean_bytes_; }

 private:
  const uint8_t* in_;
  size_t position_ = 0;
  int non_boolean_bytes_ = 0;
};

}  // namespace wire
}  // namespace cassie_udp
