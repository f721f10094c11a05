// Fuzz target: external bytes through the firmware's whole input path. The input is cut into
// 699-byte cassie_out datagrams (at most 4, cycled over 96 ticks at 2 kHz, their sequence byte
// advancing every tick); each tick's datagram
// goes through the Agility codec (a rejected one is a lost packet), hal/cassie_udp's frame
// conversion, sensor validation, the frozen-frame, encoder-continuity, robot-status, e-stop and
// mode-switch checks, the estimator and the supervisor, on the deterministic replay backend. The
// properties, checked on every command the gate writes (a violation traps):
//   - every torque is finite and within its drive's limit;
//   - STARTUP and FAULT_STOP send exactly zero, DAMPING at most the damping limit.
// tools/fuzz.sh builds it with libFuzzer (CASSIE_FUZZ_ENTRY); the unit tests replay its corpus
// (tests/fuzz/corpus/firmware_input/) through fuzz_firmware_input().
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "firmware/firmware.hpp"
#include "firmware/firmware_config.hpp"
#include "hal/cassie_udp/cassie_out_codec.hpp"
#include "hal/cassie_udp/datagram.hpp"
#include "hal/cassie_udp/frame_conversion.hpp"
#include "hal/hal.hpp"
#include "hal/replay/replay_backend.hpp"

namespace {

constexpr int kMaxDatagrams = 4;
constexpr uint64_t kTicks = 96;
const uint8_t* g_data = nullptr;
size_t g_count = 0;
cassie_udp::PacketHeaderState g_header;
cassie_udp::CodecCounters g_counters;

void require(bool condition) {
  if (!condition) __builtin_trap();
}

bool datagram_source(uint64_t tick, hal::SensorFrame& frame) {
  // The robot's sequence number (byte 0) advances every tick, as a live robot's does; the rest is
  // the fuzzer's.
  uint8_t datagram[cassie_udp::kCassieOutDatagramBytes];
  std::memcpy(datagram, g_data + (tick % g_count) * sizeof datagram, sizeof datagram);
  datagram[0] = static_cast<uint8_t>(datagram[0] + tick);
  cassie_udp::CassieOut message{};
  if (cassie_udp::decode_cassie_out_datagram(datagram, sizeof datagram, g_header, message,
                                             g_counters) != cassie_udp::DatagramStatus::kOk) {
    return false;
  }
  cassie_udp::to_sensor_frame(message, frame);
  frame.link_counter = g_header.seq_num_in_last;
  frame.has_link_counter = true;
  return true;
}

}  // namespace

int fuzz_firmware_input(const uint8_t* data, size_t size) {
  const size_t count = size / cassie_udp::kCassieOutDatagramBytes;
  if (count == 0) return 0;
  g_data = data;
  g_count = count < kMaxDatagrams ? count : kMaxDatagrams;
  g_header = cassie_udp::PacketHeaderState{};
  g_counters = cassie_udp::CodecCounters{};
  hal::replay::Options options;
  options.source = datagram_source;
  options.stop_after_ticks = kTicks;
  hal::replay::configure(options);
  hal::init();
  fw::firmware_init();
  const fw::CommandGateConfig& gate = fw::firmware_config().gate;
  while (!hal::should_stop()) {
    hal::wait_next_tick();
    fw::firmware_tick();
    const hal::CommandFrame& sent = hal::replay::last_command();
    const fw::Mode mode = fw::firmware_supervisor().mode;
    for (int i = 0; i < hal::kNumDrives; ++i) {
      const double t = sent.torque_Nm[i];
      require(std::isfinite(t) && std::fabs(t) <= gate.torque_limit_Nm[i]);
      if (mode == fw::Mode::kStartup || mode == fw::Mode::kFaultStop) require(t == 0.0);
      if (mode == fw::Mode::kDamping) require(std::fabs(t) <= gate.damping_torque_limit_Nm[i]);
    }
  }
  return 0;
}

#if defined(CASSIE_FUZZ_ENTRY)
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return fuzz_firmware_input(data, size); }
#endif
