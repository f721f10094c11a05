#pragma once
// Force-included (-include) into every translation unit of the firmware, its host programs and its
// tests, so that Eigen is configured identically everywhere in one binary (no ODR surprises).
//
// Why: the firmware must never touch the heap. Eigen's only heap path is aligned_malloc, guarded by
// check_that_malloc_is_allowed(), which calls eigen_assert. We make eigen_assert live even with
// NDEBUG by routing it to fw::assert_failed, so:
//   target build (EIGEN_NO_MALLOC):       any dynamic allocation asserts, and since the allocation
//                                          still needs malloc, the ELF symbol check fails the build;
//   host builds (EIGEN_RUNTIME_NO_MALLOC): the firmware forbids allocation at start-up and the unit
//                                          tests forbid it around every test, so an allocation is a
//                                          test failure rather than a silent malloc.
#include "firmware/config/fw_assert.hpp"

#if defined(CASSIE_TARGET_BUILD)
#define EIGEN_NO_MALLOC 1
#else
#define EIGEN_RUNTIME_NO_MALLOC 1
#endif

#define eigen_assert(x) FW_ASSERT(x)
#define EIGEN_DONT_PARALLELIZE 1
// Cortex-M7 has no SIMD unit Eigen uses; 8-byte alignment of doubles is all the target needs.
#if defined(CASSIE_TARGET_BUILD)
#define EIGEN_MAX_STATIC_ALIGN_BYTES 0
#define EIGEN_DONT_VECTORIZE 1
#endif
