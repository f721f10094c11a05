// Fuzz target: arbitrary bytes as a scenario file (host_sim/scenario/scenario.hpp). Besides the
// sanitizers, every accepted scenario must hold the parser's promises (a violation traps): a
// plain name, a finite duration in (0, 3600] s, every value inside the range the parser
// documents, and faults that start within the run. tools/fuzz.sh builds it with libFuzzer; the
// unit tests replay tests/fuzz/corpus/scenario_parser/.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "host_sim/scenario/scenario.hpp"

namespace {
void require(bool condition) {
  if (!condition) __builtin_trap();
}
bool finite_in(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }
}  // namespace

int fuzz_scenario_parser(const uint8_t* data, size_t size) {
  if (size > 1 << 16) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  host_sim::Scenario s;
  s.name = "fuzz";
  std::string error;
  if (!host_sim::parse_scenario(text, "fuzz.scn", &s, &error)) {
    require(error.rfind("fuzz.scn", 0) == 0);  // every error names its source
    return 0;
  }
  require(host_sim::is_plain_name(s.name));
  require(finite_in(s.duration_s, 5e-4, 3600.0));
  require(s.log_decimation >= 1 && s.log_decimation <= 2000);
  require(s.terrain.floor_friction < 0.0 || finite_in(s.terrain.floor_friction, 0.01, 5.0));
  require(finite_in(std::fabs(s.terrain.slope_rad), 0.0, 0.7854));
  require(finite_in(s.terrain.rough_amplitude_m, 0.0, 0.2) && finite_in(s.terrain.step_height_m, 0.0, 0.5));
  for (const host_sim::Push& p : s.pushes) {
    const double f = std::sqrt(p.force_W_N[0] * p.force_W_N[0] + p.force_W_N[1] * p.force_W_N[1] +
                               p.force_W_N[2] * p.force_W_N[2]);
    require(finite_in(f, 0.0, 2000.0) && finite_in(f * p.duration_s, 0.0, 500.0) && p.time_s >= 0.0);
  }
  for (const host_sim::RadioEvent& r : s.radio_events) {
    require(r.channel >= 0 && r.channel < 16 && finite_in(r.value, -1.0, 1.0));
  }
  require(s.faults.size() <= 32);
  for (const host_sim::SensorFault& f : s.faults) {
    require(f.start_s >= 0.0 && f.start_s < s.duration_s && f.duration_s > 0.0 && std::isfinite(f.duration_s));
    require(finite_in(std::fabs(f.offset_rad), 0.0, 10.0));
  }
  require(finite_in(s.mismatch.mass_scale, 0.5, 2.0) && finite_in(s.mismatch.spring_scale, 0.25, 4.0) &&
          finite_in(s.mismatch.friction_scale, 0.1, 10.0));
  require(finite_in(s.udp.loss_fraction, 0.0, 1.0) && finite_in(s.udp.latency_s, 0.0, 1.0));
  return 0;
}

#if defined(CASSIE_FUZZ_ENTRY)
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return fuzz_scenario_parser(data, size); }
#endif
