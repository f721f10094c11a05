// The UDP backend's frame clock (udp_backend.hpp, frame_source_tick): in lockstep the peer's
// packet numbers, run through the protocol's own header accounting, count its steps; in real time
// our tick count does.
#include "hal/cassie_udp/packet_header.hpp"
#include "hal/udp/udp_backend.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(UdpFrameClock){};

// A lockstep peer numbering 600 replies (wrapping its 8-bit counter twice), of which we receive
// every one except replies 100..102 (lost) and 300 (superseded by 301 in the same drain): the tick
// of each frame we use equals the peer's step count, whatever the wrap.
TEST(UdpFrameClock, LockstepTickIsThePeersStepCountAcrossLossAndWrap) {
  cassie_udp::PacketHeaderState header;
  uint32_t tick = 0;
  for (uint32_t step = 1; step <= 600; ++step) {
    if ((step >= 100 && step <= 102) || step == 300) continue;
    const uint8_t in[2] = {static_cast<uint8_t>(step), header.seq_num_out};
    uint8_t out[2];
    cassie_udp::process_packet_header(header, in, out);
    tick = hal::udp::frame_source_tick(false, tick, header.seq_num_in_diff, 0);
    UNSIGNED_LONGS_EQUAL(step, tick);
  }
}

// A repeated packet (same number again) does not advance the tick: the estimator skips it.
TEST(UdpFrameClock, RepeatedPacketKeepsTheTick) {
  cassie_udp::PacketHeaderState header;
  uint8_t out[2];
  const uint8_t first[2] = {1, 0};
  cassie_udp::process_packet_header(header, first, out);
  const uint32_t tick = hal::udp::frame_source_tick(false, 0, header.seq_num_in_diff, 0);
  cassie_udp::process_packet_header(header, first, out);
  UNSIGNED_LONGS_EQUAL(tick, hal::udp::frame_source_tick(false, tick, header.seq_num_in_diff, 0));
}

// Real time: the peer's header does not count its steps (cassiesim -r repeats numbers); our tick does.
TEST(UdpFrameClock, RealTimeUsesOurTickCount) {
  UNSIGNED_LONGS_EQUAL(1234u, hal::udp::frame_source_tick(true, 17, 0, 1234));
  UNSIGNED_LONGS_EQUAL(1234u, hal::udp::frame_source_tick(true, 17, 5, 1234));
}
