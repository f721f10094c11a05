#pragma once
// Byte-level primitives of the Agility wire format (facts §1): little-endian integers assembled
// with shifts, so the result is the same on any host byte order, and C doubles carried as IEEE-754
// binary32. Nothing here reads or writes a multi-byte object through a cast pointer, so unaligned
// buffers are fine (the Cortex-M7 faults on some unaligned accesses; x86 does not).
#include <cstdint>
#include <cstring>
#include <limits>

namespace cassie_udp {
namespace wire {

static_assert(std::numeric_limits<float>::is_iec559 && sizeof(float) == 4,
              "the wire format carries IEEE-754 binary32");
static_assert(std::numeric_limits<double>::is_iec559, "widening must be exact");

inline void store_u16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v & 0xFFu);
  p[1] = static_cast<uint8_t>((v >> 8) & 0xFFu);
}

inline void store_u32(uint8_t* p, uint32_t v) {
  p[0] = static_cast<uint8_t>(v & 0xFFu);
  p[1] = static_cast<uint8_t>((v >> 8) & 0xFFu);
  p[2] = static_cast<uint8_t>((v >> 16) & 0xFFu);
  p[3] = static_cast<uint8_t>((v >> 24) & 0xFFu);
}

inline uint16_t load_u16(const uint8_t* p) {
  return static_cast<uint16_t>(static_cast<uint16_t>(p[0]) | (static_cast<uint16_t>(p[1]) << 8));
}

inline uint32_t load_u32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}

// Two's-complement reinterpretation written out, because before C++20 converting an
// out-of-range unsigned value to a signed type is implementation-defined.
inline int16_t to_i16(uint16_t u) {
  return u <= 0x7FFFu ? static_cast<int16_t>(u)
                      : static_cast<int16_t>(-static_cast<int32_t>(static_cast<uint16_t>(~u)) - 1);
}

inline int32_t to_i32(uint32_t u) {
  return u <= 0x7FFFFFFFu ? static_cast<int32_t>(u) : -static_cast<int32_t>(~u) - 1;
}

// Narrows a C double to the binary32 sent on the wire, rounding to nearest (what Agility's
// vcvtpd2ps does). A finite value beyond the binary32 range saturates to ±FLT_MAX instead of
// becoming ±inf, so the codec never turns a finite number into a non-finite one; NaN and ±inf are
// carried through unchanged (validation is the firmware's job, not the codec's).
inline float narrow_to_float32(double x) {
  constexpr double kFloatMax = static_cast<double>(std::numeric_limits<float>::max());
  constexpr double kDoubleMax = std::numeric_limits<double>::max();
  if (x > kFloatMax && x <= kDoubleMax) return std::numeric_limits<float>::max();
  if (x < -kFloatMax && x >= -kDoubleMax) return -std::numeric_limits<float>::max();
  return static_cast<float>(x);
}

inline uint32_t float32_bits(float f) {
  uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  return bits;
}

inline float float32_from_bits(uint32_t bits) {
  float f = 0.0f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

inline void store_f32(uint8_t* p, double x) { store_u32(p, float32_bits(narrow_to_float32(x))); }

// Widening binary32 -> double is exact; a NaN on the wire stays a NaN (its payload preserved up to
// the quiet bit), ±inf stays ±inf.
inline double load_f32(const uint8_t* p) {
  return static_cast<double>(float32_from_bits(load_u32(p)));
}

}  // namespace wire
}  // namespace cassie_udp
