#pragma once
// cassie_user_in_t: what the controller sends to Cassie every cycle (facts §5), in memory as
// Agility declares it. torque[] is the joint-side torque command in Nm, in the drive order
// 0 L hipRoll, 1 L hipYaw, 2 L hipPitch, 3 L knee, 4 L foot, 5..9 the same for the right leg
// (= hal::DriveIndex); telemetry[] is shown on the radio on the real robot and ignored by the sim.
#include <cstddef>
#include <cstdint>

namespace cassie_udp {

// Packed size on the wire (no header), facts §1.
constexpr size_t kCassieUserInPackedBytes = 58;

struct CassieUserIn {
  double torque[10] = {};
  int16_t telemetry[9] = {};
};

}  // namespace cassie_udp
