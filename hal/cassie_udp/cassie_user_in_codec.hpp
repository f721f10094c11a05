#pragma once
// Pack and unpack of the 58-byte cassie_user_in_t payload (facts §1 and appendix), the controller's
// command. The payload follows the 2-byte packet header; datagram.hpp handles whole datagrams.
#include <cstdint>

#include "hal/cassie_udp/cassie_user_in.hpp"

namespace cassie_udp {

// Writes torque[10] as float32 (same rounding and saturation as pack_cassie_out) then
// telemetry[9] as int16, little-endian. `payload` must hold kCassieUserInPackedBytes bytes.
void pack_cassie_user_in(const CassieUserIn& message, uint8_t* payload);

// Reads a packed payload; every 58-byte payload is a valid message (NaN/inf torques arrive as
// NaN/inf: the receiver decides what to do with them). `payload` must hold
// kCassieUserInPackedBytes bytes.
void unpack_cassie_user_in(const uint8_t* payload, CassieUserIn& message);

}  // namespace cassie_udp
