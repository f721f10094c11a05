#pragma once
// The 2-byte packet header that precedes every payload, and the sequence accounting both ends of
// the link run on it (facts §2, Agility's process_packet_header in udp.c).
//
// Each end keeps an 8-bit counter of the packets it has processed. A header is
//   byte 0: the sender's own sequence number,
//   byte 1: the sender's copy of the last sequence number it received from us (a loop-back).
// On every received packet, before replying, an end increments its own number and computes
//   delay           = own number − loop-back        (round trip, in packets),
//   seq_num_in_diff = peer number − previous peer number
//                     (1: in order, > 1: diff − 1 packets lost, 0: the same packet again),
// all modulo 256. Nothing in the protocol validates these numbers; they are reported only.
#include <cstddef>
#include <cstdint>

namespace cassie_udp {

constexpr size_t kPacketHeaderBytes = 2;

// packet_header_info_t, with its fields as the unsigned 8-bit values they are (Agility uses
// `char`, signed on x86; all arithmetic is mod 256 either way). Zero-initialised = a fresh link.
struct PacketHeaderState {
  uint8_t seq_num_out = 0;      // our own sequence number, after the last processed packet
  uint8_t seq_num_in_last = 0;  // the peer's sequence number in the last processed packet
  uint8_t delay = 0;            // round trip of the last processed packet, in packets
  uint8_t seq_num_in_diff = 0;  // peer number step at the last processed packet
};

// Running totals over the processed packets of one link direction (caller-owned; zero it to start).
struct SequenceCounters {
  uint32_t in_order = 0;        // packets with diff == 1
  uint32_t repeated = 0;        // packets with diff == 0 (the peer re-sent its last number)
  uint32_t loss_events = 0;     // packets with diff > 1
  uint32_t lost_packets = 0;    // Σ (diff − 1) over those packets
  uint8_t last_delay = 0;       // delay of the latest packet
  uint8_t max_delay = 0;        // largest delay seen
};

// Agility's process_packet_header: advances `state` for one received header `header_in` and writes
// the header of our reply to `header_out` ({own number, peer number}). Both arrays hold 2 bytes;
// they may be the same array.
void process_packet_header(PacketHeaderState& state, const uint8_t* header_in, uint8_t* header_out);

// The reply header the state calls for: {seq_num_out, seq_num_in_last}. After
// process_packet_header this equals its `header_out`; on a fresh state it is {0, 0}, the
// controller's first packet before it has heard anything.
void write_reply_header(const PacketHeaderState& state, uint8_t* header_out);

// Adds the packet just processed into `state` to `counters` (uses seq_num_in_diff and delay).
void account_sequence(const PacketHeaderState& state, SequenceCounters& counters);

}  // namespace cassie_udp
