#pragma once
// Whole UDP datagrams of the Agility protocol (facts §1-2): a 2-byte packet header followed by a
// packed payload.
//   Cassie -> controller: 2 + 697 = 699 bytes, cassie_out_t
//   controller -> Cassie: 2 +  58 =  60 bytes, cassie_user_in_t
// Both directions are here because both ends use this codec: the firmware decodes cassie_out and
// encodes user_in; our simulator server decodes user_in and encodes cassie_out.
//
// A decoder accepts a datagram only if its length is exactly the expected one (Agility's receiver
// discards every other size) and, for cassie_out, every bool byte is 0 or 1 (Agility's pack never
// writes anything else, so another value marks a same-size datagram that is not a packed message;
// Agility would accept it, we reject it). There is no checksum, so any other 699-byte or 60-byte
// datagram decodes. Only an accepted datagram advances the header state, is counted as accepted
// and its sequence accounted, and writes the message; a rejected one changes nothing but its
// rejection counter.
//
// Decoded floats are not range-checked: a NaN or inf on the wire arrives as NaN or inf in the
// message (the firmware's sensor validation rejects them); the codec itself never makes a finite
// value non-finite (see pack_cassie_out).
#include <cstddef>
#include <cstdint>

#include "hal/cassie_udp/cassie_out.hpp"
#include "hal/cassie_udp/cassie_user_in.hpp"
#include "hal/cassie_udp/packet_header.hpp"

namespace cassie_udp {

constexpr size_t kCassieOutDatagramBytes = kPacketHeaderBytes + kCassieOutPackedBytes;        // 699
constexpr size_t kCassieUserInDatagramBytes = kPacketHeaderBytes + kCassieUserInPackedBytes;  // 60

enum class DatagramStatus : uint8_t {
  kOk,              // decoded / encoded
  kNullBuffer,      // the byte pointer was null
  kWrongSize,       // decode: length is not the datagram size of that direction
  kNonBooleanByte,  // decode: right size, but a bool byte is neither 0 nor 1
  kBufferTooSmall,  // encode: capacity below the datagram size
};

// Receive-side totals for one link direction, owned by the caller (zero it to start).
struct CodecCounters {
  uint32_t accepted = 0;
  uint32_t null_buffer = 0;
  uint32_t wrong_size = 0;
  uint32_t non_boolean = 0;
  SequenceCounters sequence;  // over accepted datagrams
};

// Controller side: decodes a Cassie -> controller datagram into `message`, running the header
// through `header` (process_packet_header) and the counters. `bytes` may be unaligned.
DatagramStatus decode_cassie_out_datagram(const uint8_t* bytes, size_t length,
                                          PacketHeaderState& header, CassieOut& message,
                                          CodecCounters& counters);

// Controller side: writes the 60-byte reply datagram, header {header.seq_num_out,
// header.seq_num_in_last} (write_reply_header) then the packed command. Returns kOk after writing
// exactly kCassieUserInDatagramBytes bytes, or an error having written nothing.
DatagramStatus encode_cassie_user_in_datagram(const CassieUserIn& message,
                                              const PacketHeaderState& header, uint8_t* buffer,
                                              size_t capacity);

// Simulator side: decodes a controller -> Cassie datagram (every 60-byte datagram is accepted).
DatagramStatus decode_cassie_user_in_datagram(const uint8_t* bytes, size_t length,
                                              PacketHeaderState& header, CassieUserIn& message,
                                              CodecCounters& counters);

// Simulator side: writes the 699-byte datagram, header from `header` as above.
DatagramStatus encode_cassie_out_datagram(const CassieOut& message, const PacketHeaderState& header,
                                          uint8_t* buffer, size_t capacity);

}  // namespace cassie_udp
