#include "hal/cassie_udp/packet_header.hpp"

namespace cassie_udp {

void process_packet_header(PacketHeaderState& state, const uint8_t* header_in, uint8_t* header_out) {
  const uint8_t peer_number = header_in[0];
  const uint8_t peer_loop_back = header_in[1];
  state.seq_num_out = static_cast<uint8_t>(state.seq_num_out + 1u);
  state.delay = static_cast<uint8_t>(state.seq_num_out - peer_loop_back);
  state.seq_num_in_diff = static_cast<uint8_t>(peer_number - state.seq_num_in_last);
  state.seq_num_in_last = peer_number;
  write_reply_header(state, header_out);
}

void write_reply_header(const PacketHeaderState& state, uint8_t* header_out) {
  header_out[0] = state.seq_num_out;
  header_out[1] = state.seq_num_in_last;
}

void account_sequence(const PacketHeaderState& state, SequenceCounters& counters) {
  const uint8_t diff = state.seq_num_in_diff;
  if (diff == 0u) {
    ++counters.repeated;
  } else if (diff == 1u) {
    ++counters.in_order;
  } else {
    ++counters.loss_events;
    counters.lost_packets += static_cast<uint32_t>(diff - 1u);
  }
  counters.last_delay = state.delay;
  if (state.delay > counters.max_delay) counters.max_delay = state.delay;
}

}  // namespace cassie_udp
