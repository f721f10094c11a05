// Runs the fuzz target's property checks (tests/fuzz/fuzz_cassie_out_decoder.cpp) in the normal
// test suites: over the golden datagrams, truncations and extensions of them, and deterministic
// random byte flips. A violated property traps, which fails the test binary.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "tests/hal/cassie_udp/field_ref.hpp"
#include "tests/hal/cassie_udp/golden_datagrams.hpp"

#include "CppUTest/TestHarness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

TEST_GROUP(CassieFuzzTarget) {};

TEST(CassieFuzzTarget, HoldsItsPropertiesOnGoldenAndMutatedDatagrams) {
  uint8_t bytes[800];
  uint32_t rng = 0xC0FFEEu;
  int runs = 0;
  for (const auto& d : golden::kDatagrams) {
    const size_t n = field_ref::from_hex(d.hex, bytes, sizeof bytes);
    LONGS_EQUAL(d.length, n);
    for (size_t cut = 0; cut <= n + 2; cut += 7) {
      LONGS_EQUAL(0, LLVMFuzzerTestOneInput(bytes, cut < sizeof bytes ? cut : sizeof bytes));
      ++runs;
    }
    for (int k = 0; k < 300; ++k) {
      uint8_t mutated[800];
      std::memcpy(mutated, bytes, n);
      for (int flips = 0; flips < 4; ++flips) {
        rng ^= rng << 13;
        rng ^= rng >> 17;
        rng ^= rng << 5;
        mutated[rng % n] ^= static_cast<uint8_t>(1u << (rng >> 29));
      }
      LONGS_EQUAL(0, LLVMFuzzerTestOneInput(mutated, n));
      ++runs;
    }
  }
  CHECK(runs > 3000);
}
