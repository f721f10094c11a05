// Sequence accounting of the 2-byte packet header (facts §2): the captured conversation's
// headers reproduced from both ends, loss, repeats, delay and wrap-around at 256.
#include <cstdint>

#include "hal/cassie_udp/packet_header.hpp"
#include "tests/hal/cassie_udp/golden_datagrams.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using cassie_udp::PacketHeaderState;
using cassie_udp::SequenceCounters;

// Processes one header {peer number, peer loop-back} and accounts it; returns the reply header.
struct Reply {
  uint8_t b0, b1;
};
Reply receive(PacketHeaderState& state, SequenceCounters& counters, uint8_t peer, uint8_t loop_back) {
  const uint8_t in[2] = {peer, loop_back};
  uint8_t out[2] = {0xAA, 0xAA};
  cassie_udp::process_packet_header(state, in, out);
  cassie_udp::account_sequence(state, counters);
  return {out[0], out[1]};
}

}  // namespace

TEST_GROUP(PacketHeader) {
  PacketHeaderState state;
  SequenceCounters counters;
};

TEST(PacketHeader, ControllerRepliesToTheCapturedSimulatorHeaders) {
  // golden: robot_to_controller #1..3 carry (1,0) (2,1) (3,2); the controller answered (1,1)
  // (2,2) (3,3), each with delay 1 and diff 1 (facts §2: "delay = 1, diff = 1 every packet").
  const Reply r1 = receive(state, counters, 1, 0);
  LONGS_EQUAL(1, r1.b0);
  LONGS_EQUAL(1, r1.b1);
  LONGS_EQUAL(1, state.delay);
  LONGS_EQUAL(1, state.seq_num_in_diff);
  const Reply r2 = receive(state, counters, 2, 1);
  LONGS_EQUAL(2, r2.b0);
  LONGS_EQUAL(2, r2.b1);
  const Reply r3 = receive(state, counters, 3, 2);
  LONGS_EQUAL(3, r3.b0);
  LONGS_EQUAL(3, r3.b1);
  LONGS_EQUAL(3u, counters.in_order);
  LONGS_EQUAL(0u, counters.repeated);
  LONGS_EQUAL(0u, counters.lost_packets);
  LONGS_EQUAL(1, counters.max_delay);
}

TEST(PacketHeader, SimulatorSideReproducesTheCapturedHeadersFromTheControllersAllZeroFirstPacket) {
  // The controller's first packet is {0, 0} (nothing heard yet); the sim answers (1,0), then the
  // controller's (1,1) and (2,2) produce the captured (2,1) and (3,2).
  const Reply r1 = receive(state, counters, 0, 0);
  LONGS_EQUAL(1, r1.b0);
  LONGS_EQUAL(0, r1.b1);
  LONGS_EQUAL(0, state.seq_num_in_diff);  // the peer's number did not move: counted as a repeat
  LONGS_EQUAL(1u, counters.repeated);
  const Reply r2 = receive(state, counters, 1, 1);
  LONGS_EQUAL(2, r2.b0);
  LONGS_EQUAL(1, r2.b1);
  LONGS_EQUAL(1, state.delay);
  const Reply r3 = receive(state, counters, 2, 2);
  LONGS_EQUAL(3, r3.b0);
  LONGS_EQUAL(2, r3.b1);
  LONGS_EQUAL(2u, counters.in_order);
}

TEST(PacketHeader, LockstepExchangeMatchesTheCapturedHeadersAtPackets1000And3000) {
  PacketHeaderState sim;
  SequenceCounters sim_counters;
  uint8_t from_controller[2] = {0, 0};  // first packet, before anything was heard
  uint8_t from_sim[2] = {0, 0};
  for (int packet = 1; packet <= 3000; ++packet) {
    cassie_udp::process_packet_header(sim, from_controller, from_sim);
    cassie_udp::account_sequence(sim, sim_counters);
    for (const auto& d : golden::kDatagrams) {
      if (d.packet != packet || d.direction != golden::Direction::kRobotToController) continue;
      LONGS_EQUAL(d.header[0], from_sim[0]);
      LONGS_EQUAL(d.header[1], from_sim[1]);
    }
    cassie_udp::process_packet_header(state, from_sim, from_controller);
    cassie_udp::account_sequence(state, counters);
    for (const auto& d : golden::kDatagrams) {
      if (d.packet != packet || d.direction != golden::Direction::kControllerToRobot) continue;
      LONGS_EQUAL(d.header[0], from_controller[0]);
      LONGS_EQUAL(d.header[1], from_controller[1]);
    }
    LONGS_EQUAL(1, state.delay);
    LONGS_EQUAL(1, state.seq_num_in_diff);
  }
  LONGS_EQUAL(3000u, counters.in_order);
  LONGS_EQUAL(2999u, sim_counters.in_order);
  LONGS_EQUAL(1u, sim_counters.repeated);
  LONGS_EQUAL(0u, counters.lost_packets + counters.repeated + counters.loss_events);
}

TEST(PacketHeader, MissingPeerNumbersAreCountedAsLost) {
  receive(state, counters, 1, 0);
  receive(state, counters, 2, 1);
  receive(state, counters, 5, 2);  // 3 and 4 lost
  LONGS_EQUAL(3, state.seq_num_in_diff);
  LONGS_EQUAL(1u, counters.loss_events);
  LONGS_EQUAL(2u, counters.lost_packets);
  receive(state, counters, 6, 3);
  receive(state, counters, 16, 4);  // 7..15 lost
  LONGS_EQUAL(2u, counters.loss_events);
  LONGS_EQUAL(11u, counters.lost_packets);
  LONGS_EQUAL(3u, counters.in_order);
}

TEST(PacketHeader, SamePeerNumberAgainIsARepeat) {
  receive(state, counters, 1, 0);
  receive(state, counters, 1, 0);  // the sim in real-time mode re-sent without new input
  receive(state, counters, 1, 0);
  receive(state, counters, 2, 3);
  LONGS_EQUAL(2u, counters.repeated);
  LONGS_EQUAL(2u, counters.in_order);
  LONGS_EQUAL(0u, counters.lost_packets);
  LONGS_EQUAL(4, state.seq_num_out);  // our own number advances on every processed packet
}

TEST(PacketHeader, NumbersWrapAt256) {
  state.seq_num_out = 254;
  state.seq_num_in_last = 254;
  Reply r = receive(state, counters, 255, 254);
  LONGS_EQUAL(255, r.b0);
  LONGS_EQUAL(255, r.b1);
  r = receive(state, counters, 0, 255);  // 255 -> 0 is the next packet, not a loss
  LONGS_EQUAL(0, r.b0);
  LONGS_EQUAL(0, r.b1);
  LONGS_EQUAL(1, state.seq_num_in_diff);
  LONGS_EQUAL(1, state.delay);  // 0 - 255 mod 256
  r = receive(state, counters, 1, 0);
  LONGS_EQUAL(1, r.b0);
  LONGS_EQUAL(3u, counters.in_order);
  receive(state, counters, 250, 1);
  receive(state, counters, 4, 2);  // 251..255, 0..3 lost: diff 10
  LONGS_EQUAL(10, state.seq_num_in_diff);
  LONGS_EQUAL(9u + 248u, counters.lost_packets);  // and 2..249 before it
}

TEST(PacketHeader, DelayIsOwnNumberMinusLoopBackModulo256) {
  state.seq_num_out = 9;
  receive(state, counters, 1, 7);  // own becomes 10
  LONGS_EQUAL(3, state.delay);
  LONGS_EQUAL(3, counters.last_delay);
  state.seq_num_out = 1;
  receive(state, counters, 2, 254);  // own becomes 2: 2 - 254 = 4 mod 256
  LONGS_EQUAL(4, state.delay);
  LONGS_EQUAL(4, counters.max_delay);
  receive(state, counters, 3, 2);  // own 3
  LONGS_EQUAL(1, counters.last_delay);
  LONGS_EQUAL(4, counters.max_delay);
}

TEST(PacketHeader, ReplyHeaderMayOverwriteTheReceivedHeaderInPlace) {
  uint8_t header[2] = {7, 0};
  cassie_udp::process_packet_header(state, header, header);
  LONGS_EQUAL(1, header[0]);
  LONGS_EQUAL(7, header[1]);
  LONGS_EQUAL(7, state.seq_num_in_diff);
}

TEST(PacketHeader, FreshStateRepliesWithAllZeroHeader) {
  uint8_t out[2] = {0xAA, 0xAA};
  cassie_udp::write_reply_header(state, out);
  LONGS_EQUAL(0, out[0]);
  LONGS_EQUAL(0, out[1]);
}
