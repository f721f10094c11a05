// Fuzz target: what the UDP sim server (build/host/cassie-sim, host_sim/udp_server/) does with
// the bytes it receives: each datagram is decoded as cassie_user_in (wrong sizes and non-boolean
// bytes rejected by the codec, as in the server's drain), a valid one is applied to the MuJoCo
// Cassie for a step, and the reply is encoded. The input is cut into up to 8 datagrams at the
// 60-byte size (the remainder is offered as one more, usually wrong-size, datagram). Properties
// (a violation traps): a rejected datagram is counted and never applied; the simulated robot
// stays finite whatever torques arrive (the drive model clamps like Agility's core: NaN → 0,
// ±torque limit); every reply encodes. The simulator is created once and reset per input.
// tools/fuzz.sh builds it with libFuzzer; the unit tests replay tests/fuzz/corpus/sim_server_datagram/.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "hal/cassie_udp/cassie_out_codec.hpp"
#include "hal/cassie_udp/cassie_user_in_codec.hpp"
#include "hal/cassie_udp/datagram.hpp"
#include "host_sim/model/cassie_mjcf.hpp"
#include "host_sim/sim/cassie_sim.hpp"

namespace {

void require(bool condition) {
  if (!condition) __builtin_trap();
}

host_sim::CassieSim& simulator() {
  static std::unique_ptr<host_sim::CassieSim> sim = [] {
    std::string error;
    std::unique_ptr<host_sim::CassieSim> s =
        host_sim::CassieSim::create(host_sim::cassie_simulation_mjcf(), host_sim::SimOptions{}, &error);
    require(s != nullptr);
    return s;
  }();
  return *sim;
}

bool finite_out(const cassie_udp::CassieOut& out) {
  const cassie_udp::LegOut* legs[] = {&out.left_leg, &out.right_leg};
  for (const cassie_udp::LegOut* leg : legs) {
    const cassie_udp::ElmoOut* drives[] = {&leg->hip_roll_drive, &leg->hip_yaw_drive, &leg->hip_pitch_drive,
                                           &leg->knee_drive, &leg->foot_drive};
    for (const cassie_udp::ElmoOut* d : drives) {
      if (!std::isfinite(d->position) || !std::isfinite(d->velocity) || !std::isfinite(d->torque)) return false;
    }
  }
  for (double q : out.pelvis.vector_nav.orientation) {
    if (!std::isfinite(q)) return false;
  }
  return true;
}

}  // namespace

int fuzz_sim_server_datagram(const uint8_t* data, size_t size) {
  host_sim::CassieSim& sim = simulator();
  sim.reset();
  cassie_udp::PacketHeaderState header;
  cassie_udp::CodecCounters counters;
  cassie_udp::CassieOut out{};
  size_t offset = 0;
  for (int k = 0; k < 9 && offset < size; ++k) {
    const size_t length = k < 8 && size - offset >= cassie_udp::kCassieUserInDatagramBytes
                              ? cassie_udp::kCassieUserInDatagramBytes
                              : size - offset;
    cassie_udp::CassieUserIn command{};
    const uint32_t accepted_before = counters.accepted;
    const cassie_udp::DatagramStatus status =
        cassie_udp::decode_cassie_user_in_datagram(data + offset, length, header, command, counters);
    offset += length;
    if (status != cassie_udp::DatagramStatus::kOk) {
      require(counters.accepted == accepted_before);
      continue;
    }
    sim.step(command, out);
    require(finite_out(out));
    require(std::isfinite(sim.time_s()));
    uint8_t reply[cassie_udp::kCassieOutDatagramBytes];
    require(cassie_udp::encode_cassie_out_datagram(out, header, reply, sizeof reply) == cassie_udp::DatagramStatus::kOk);
  }
  return 0;
}

#if defined(CASSIE_FUZZ_ENTRY)
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return fuzz_sim_server_datagram(data, size); }
#endif
