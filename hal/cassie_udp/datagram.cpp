#include "hal/cassie_udp/datagram.hpp"

#include "hal/cassie_udp/cassie_out_codec.hpp"
#include "hal/cassie_udp/cassie_user_in_codec.hpp"

namespace cassie_udp {
namespace {

// The header part of accepting a datagram: Agility processes the header before the payload.
void accept_header(const uint8_t* bytes, PacketHeaderState& header, CodecCounters& counters) {
  uint8_t reply_header[kPacketHeaderBytes];
  process_packet_header(header, bytes, reply_header);
  account_sequence(header, counters.sequence);
  ++counters.accepted;
}

}  // namespace

DatagramStatus decode_cassie_out_datagram(const uint8_t* bytes, size_t length,
                                          PacketHeaderState& header, CassieOut& message,
                                          CodecCounters& counters) {
  if (bytes == nullptr) {
    ++counters.null_buffer;
    return DatagramStatus::kNullBuffer;
  }
  if (length != kCassieOutDatagramBytes) {
    ++counters.wrong_size;
    return DatagramStatus::kWrongSize;
  }
  const uint8_t* payload = bytes + kPacketHeaderBytes;
  if (count_non_boolean_bytes_cassie_out(payload) != 0) {
    ++counters.non_boolean;
    return DatagramStatus::kNonBooleanByte;
  }
  accept_header(bytes, header, counters);
  unpack_cassie_out(payload, message);
  return DatagramStatus::kOk;
}

DatagramStatus encode_cassie_user_in_datagram(const CassieUserIn& message,
                                              const PacketHeaderState& header, uint8_t* buffer,
                                              size_t capacity) {
  if (buffer == nullptr) return DatagramStatus::kNullBuffer;
  if (capacity < kCassieUserInDatagramBytes) return DatagramStatus::kBufferTooSmall;
  write_reply_header(header, buffer);
  pack_cassie_user_in(message, buffer + kPacketHeaderBytes);
  return DatagramStatus::kOk;
}

DatagramStatus decode_cassie_user_in_datagram(const uint8_t* bytes, size_t length,
                                              PacketHeaderState& header, CassieUserIn& message,
                                              CodecCounters& counters) {
  if (bytes == nullptr) {
    ++counters.null_buffer;
    return DatagramStatus::kNullBuffer;
  }
  if (length != kCassieUserInDatagramBytes) {
    ++counters.wrong_size;
    return DatagramStatus::kWrongSize;
  }
  accept_header(bytes, header, counters);
  unpack_cassie_user_in(bytes + kPacketHeaderBytes, message);
  return DatagramStatus::kOk;
}

DatagramStatus encode_cassie_out_datagram(const CassieOut& message, const PacketHeaderState& header,
                                          uint8_t* buffer, size_t capacity) {
  if (buffer == nullptr) return DatagramStatus::kNullBuffer;
  if (capacity < kCassieOutDatagramBytes) return DatagramStatus::kBufferTooSmall;
  write_reply_header(header, buffer);
  pack_cassie_out(message, buffer + kPacketHeaderBytes);
  return DatagramStatus::kOk;
}

}  // namespace cassie_udp
