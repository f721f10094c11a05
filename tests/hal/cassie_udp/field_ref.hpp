#pragma once
// Test helpers for the codec: a typed reference to one field element of a message, the wire types
// of the facts' layout tables, and an encoder of expected bytes written independently of the
// codec (plain shifts of the value's two's-complement / IEEE bits).
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "hal/cassie_udp/cassie_out.hpp"
#include "hal/cassie_udp/cassie_user_in.hpp"

namespace field_ref {

enum class WireType { kF32, kBool, kU8, kU16, kI16, kI32, kU32 };

constexpr size_t wire_size(WireType t) {
  return t == WireType::kF32 || t == WireType::kI32 || t == WireType::kU32 ? 4
         : t == WireType::kU16 || t == WireType::kI16                      ? 2
                                                                           : 1;
}

// A field element of the type the struct holds it in (double for every float32 on the wire).
struct FieldRef {
  WireType type;  // the wire type this member type implies
  void* p;
};

inline FieldRef ref(double& x) { return {WireType::kF32, &x}; }
inline FieldRef ref(bool& x) { return {WireType::kBool, &x}; }
inline FieldRef ref(uint8_t& x) { return {WireType::kU8, &x}; }
inline FieldRef ref(uint16_t& x) { return {WireType::kU16, &x}; }
inline FieldRef ref(int16_t& x) { return {WireType::kI16, &x}; }
inline FieldRef ref(int32_t& x) { return {WireType::kI32, &x}; }
inline FieldRef ref(uint32_t& x) { return {WireType::kU32, &x}; }

// One row of a facts layout table: the field's payload offset, packed type and element count,
// and how to reach element i of it in the struct.
template <class Message>
struct LayoutRow {
  int offset;
  const char* name;
  WireType type;
  int count;
  FieldRef (*get)(Message&, int i);
};

// Stores `value` (an integer, or a float32-exact double for kF32) into the referenced member.
inline void set(FieldRef f, double value) {
  switch (f.type) {
    case WireType::kF32: *static_cast<double*>(f.p) = value; break;
    case WireType::kBool: *static_cast<bool*>(f.p) = value != 0.0; break;
    case WireType::kU8: *static_cast<uint8_t*>(f.p) = static_cast<uint8_t>(value); break;
    case WireType::kU16: *static_cast<uint16_t*>(f.p) = static_cast<uint16_t>(value); break;
    case WireType::kI16: *static_cast<int16_t*>(f.p) = static_cast<int16_t>(value); break;
    case WireType::kI32: *static_cast<int32_t*>(f.p) = static_cast<int32_t>(value); break;
    case WireType::kU32: *static_cast<uint32_t*>(f.p) = static_cast<uint32_t>(value); break;
  }
}

inline double get(FieldRef f) {
  switch (f.type) {
    case WireType::kF32: return *static_cast<double*>(f.p);
    case WireType::kBool: return *static_cast<bool*>(f.p) ? 1.0 : 0.0;
    case WireType::kU8: return *static_cast<uint8_t*>(f.p);
    case WireType::kU16: return *static_cast<uint16_t*>(f.p);
    case WireType::kI16: return *static_cast<int16_t*>(f.p);
    case WireType::kI32: return *static_cast<int32_t*>(f.p);
    case WireType::kU32: return *static_cast<uint32_t*>(f.p);
  }
  return 0.0;
}

// The little-endian bytes of `value` as wire type `t`, independent of the codec.
inline void expected_bytes(WireType t, double value, uint8_t* out) {
  uint32_t bits = 0;
  if (t == WireType::kF32) {
    const float f = static_cast<float>(value);
    std::memcpy(&bits, &f, 4);
  } else if (value < 0) {
    // two's complement of a negative integer in 32 bits
    bits = static_cast<uint32_t>(0xFFFFFFFFu - static_cast<uint32_t>(-value) + 1u);
  } else {
    bits = static_cast<uint32_t>(value);
  }
  for (size_t k = 0; k < wire_size(t); ++k) out[k] = static_cast<uint8_t>(bits >> (8 * k));
}

// A distinct, exactly representable value for element number n of a field of type t (integers
// for integer types, k + 0.25 style values exact in float32, negative where the type allows).
inline double distinct_value(WireType t, int n) {
  switch (t) {
    case WireType::kF32: return (n % 2 ? -1.0 : 1.0) * (1000.0 + n + 0.25);
    case WireType::kBool: return 1.0;
    case WireType::kU8: return 1 + (n % 250);
    case WireType::kU16: return 0xA500 + n;
    case WireType::kI16: return -(1000 + n);
    case WireType::kI32: return -(7 * (100000 + n));
    case WireType::kU32: return 0x89ABCDEFu ^ static_cast<uint32_t>(n);
  }
  return 0.0;
}

// Parses a hex string into bytes; returns the number of bytes written (at most capacity).
inline size_t from_hex(const char* hex, uint8_t* out, size_t capacity) {
  auto nibble = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
  };
  size_t n = 0;
  for (; hex[0] != '\0' && hex[1] != '\0' && n < capacity; hex += 2) {
    const int hi = nibble(hex[0]);
    const int lo = nibble(hex[1]);
    if (hi < 0 || lo < 0) break;
    out[n++] = static_cast<uint8_t>(hi * 16 + lo);
  }
  return n;
}

}  // namespace field_ref
