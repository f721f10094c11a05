#pragma once
// Pack and unpack of the 697-byte cassie_out_t payload (facts §1 and appendix), the message Cassie
// sends to the controller. The payload is what follows the 2-byte packet header in a UDP datagram;
// datagram.hpp adds the header, the size check and the counters.
#include <cstdint>

#include "hal/cassie_udp/cassie_out.hpp"

namespace cassie_udp {

// Writes `message` as the packed payload: fields in declaration order, little-endian, no padding,
// every double as the nearest IEEE float32 (finite values beyond the float32 range saturate to
// ±FLT_MAX; NaN and ±inf pass through), bool as 0/1, messages[] as given.
// `payload` must hold kCassieOutPackedBytes bytes; it needs no alignment.
void pack_cassie_out(const CassieOut& message, uint8_t* payload);

// Reads a packed payload as Agility's unpack_cassie_out_t does: float32 widened exactly to double
// (a NaN or inf on the wire arrives as NaN or inf: range and finiteness checks belong to the
// firmware's sensor validation, not to the codec), a bool is true iff its byte is non-zero, and a
// messages[] value that is not a DiagnosticCodes constant becomes 0. Every field of `message` is
// written. `payload` must hold kCassieOutPackedBytes bytes.
void unpack_cassie_out(const uint8_t* payload, CassieOut& message);

// Number of bool bytes in a packed payload that are neither 0 nor 1 (Agility's pack never writes
// such a byte; the datagram decoder rejects a payload for which this is not 0).
int count_non_boolean_bytes_cassie_out(const uint8_t* payload);

}  // namespace cassie_udp
