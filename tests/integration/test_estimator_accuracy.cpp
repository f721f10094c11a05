// The estimator in the closed loop (issue 20 item 5): the firmware on the in-process simulator,
// its estimate (fw::firmware_estimate) against the simulator's truth from the run's log, for each
// form of the contact drift bound (EkfConfig: off, per update as the paper writes it, from
// touchdown). Measured per estimate: the truth of the state its frame describes (the log row of
// the step before, log decimation 1).
//
// Also the measurement tool of the drift-bound comparison:
//   EST_SCENARIO=host_sim/scenarios/NAME.scn EST_SECONDS=60 [EST_FROM=1] build/host/tests/sim_tests -g EstimatorAccuracy -v
// prints height drift, velocity RMS error and the largest tilt error of every form over that run
// (compared from EST_FROM seconds, default 1).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "firmware/estimator_stage.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/scenario/scenario_run.hpp"

#include "CppUTest/TestHarness.h"

namespace {

struct Accuracy {
  double velocity_rms_m_s = 0.0;
  double velocity_max_m_s = 0.0;
  double height_drift_m = 0.0;  // (estimate − truth) height at the end minus at the start of the window
  double tilt_max_deg = 0.0;    // angle between the estimated and the true pelvis z axis
  double seconds = 0.0;
  int estimates = 0;
  uint32_t constrained = 0;
  bool fell = false;
  double fell_at_s = NAN;       // first time the true pelvis was below kOnFeetHeight_m (comparison ends)
};

// Below this true pelvis height the robot is falling (standing ≈ 1.0 m, the plans 0.9–1.0 m).
constexpr double kOnFeetHeight_m = 0.8;

// Default scenario: the walking scenario once it exists, else the held robot pushed about.
std::string scenario_path() {
  if (const char* env = std::getenv("EST_SCENARIO")) return env;
  for (const char* walking : {"host_sim/scenarios/walking.scn", "host_sim/scenarios/walk.scn"}) {
    if (std::ifstream(walking).good()) return walking;
  }
  return "host_sim/scenarios/push.scn";
}

Accuracy measure(const std::string& path, double seconds, const estimation::EkfConfig& config, double from_s) {
  host_sim::Scenario scenario;
  std::string error;
  CHECK_TEXT(host_sim::load_scenario_file(path, &scenario, &error), error.c_str());
  // make test: at most 10 s of the scenario (three runs); EST_SECONDS for the long comparison.
  scenario.duration_s = seconds > 0.0 ? seconds : std::fmin(scenario.duration_s, 10.0);
  std::string log;
  host_sim::RunOptions options;
  options.log_text = &log;
  options.log_decimation = 1;
  host_sim::RunResult result;
  fw::estimator_configure(config);
  const uint32_t constrained_before = fw::estimator_stats().constrained_updates;
  const bool ok = host_sim::run_scenario(scenario, options, &result, &error);
  Accuracy a;
  a.constrained = fw::estimator_stats().constrained_updates - constrained_before;
  fw::estimator_configure(estimation::EkfConfig{});
  CHECK_TEXT(ok, error.c_str());
  a.fell = result.fell;

  std::istringstream lines(log);
  std::string line;
  std::getline(lines, line);
  std::map<std::string, size_t> column;
  {
    std::istringstream header(line);
    std::string name;
    for (size_t i = 0; std::getline(header, name, ','); ++i) column[name] = i;
  }
  const char* needed[] = {"time_s", "pelvis_p_WB_z_m", "fw_p_WB_z_m", "pelvis_v_WB_W_x_m_s", "fw_v_WB_W_x_m_s",
                          "fw_mode"};
  for (const char* n : needed) CHECK_TEXT(column.count(n) == 1, n);
  const size_t tv = column["pelvis_v_WB_W_x_m_s"], ev = column["fw_v_WB_W_x_m_s"];
  const size_t tq = column["pelvis_q_WB_w"], eq = column["fw_q_WB_w"];
  CHECK(column.count("pelvis_q_WB_w") == 1 && column.count("fw_q_WB_w") == 1);
  // Third column of R(q): the body z axis in the world.
  const auto z_axis = [](const std::vector<double>& r, size_t q, double z[3]) {
    const double w = r[q], x = r[q + 1], y = r[q + 2], k = r[q + 3];
    z[0] = 2 * (x * k + w * y);
    z[1] = 2 * (y * k - w * x);
    z[2] = 1 - 2 * (x * x + y * y);
  };
  std::vector<double> previous, row;
  double e2 = 0.0, offset_start = NAN, offset = 0.0, t0 = NAN, t1 = 0.0;
  while (std::getline(lines, line)) {
    row.clear();
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
    // Compared while the robot is on its feet: once its true pelvis is below kOnFeetHeight_m it is
    // falling (feet slide, contacts are lost), which is not what the estimator is specified for.
    if (row[column["pelvis_p_WB_z_m"]] < kOnFeetHeight_m) {
      a.fell_at_s = row[column["time_s"]];
      break;
    }
    const bool new_estimate = !previous.empty() && (row[ev] != previous[ev] || row[ev + 1] != previous[ev + 1]);
    if (new_estimate && row[column["time_s"]] >= from_s && row[column["fw_mode"]] >= 0) {
      double d2 = 0.0;
      for (int i = 0; i < 3; ++i) d2 += std::pow(row[ev + i] - previous[tv + i], 2);
      if (std::isfinite(d2)) {
        e2 += d2;
        a.velocity_max_m_s = std::fmax(a.velocity_max_m_s, std::sqrt(d2));
        double ze[3], zt[3];
        z_axis(row, eq, ze);
        z_axis(previous, tq, zt);
        const double dot = std::fmin(1.0, ze[0] * zt[0] + ze[1] * zt[1] + ze[2] * zt[2]);
        a.tilt_max_deg = std::fmax(a.tilt_max_deg, std::acos(dot) * 180.0 / M_PI);
        ++a.estimates;
        offset = row[column["fw_p_WB_z_m"]] - previous[column["pelvis_p_WB_z_m"]];
        if (std::isnan(offset_start)) {
          offset_start = offset;
          t0 = row[column["time_s"]];
        }
        t1 = row[column["time_s"]];
      }
    }
    previous.swap(row);
  }
  a.velocity_rms_m_s = a.estimates > 0 ? std::sqrt(e2 / a.estimates) : NAN;
  a.height_drift_m = offset - offset_start;
  a.seconds = t1 - t0;
  return a;
}

estimation::EkfConfig variant(int k) {
  estimation::EkfConfig c;
  c.drift_constraint = k != 0;
  c.drift_reference = k == 1 ? estimation::EkfConfig::DriftReference::kPreviousUpdate
                             : estimation::EkfConfig::DriftReference::kTouchdown;
  return c;
}

}  // namespace

TEST_GROUP(EstimatorAccuracy){};

// Every form of the drift bound on the same run; the default form meets the goal (pelvis
// velocity RMS error < 0.05 m/s while walking) and does not ratchet the height.
TEST(EstimatorAccuracy, VelocityAndHeightAgainstTheSimulatorTruthForEachDriftBoundForm) {
  const std::string path = scenario_path();
  const double seconds = std::getenv("EST_SECONDS") != nullptr ? std::atof(std::getenv("EST_SECONDS")) : 0.0;
  const char* names[3] = {"no bound", "per update (paper)", "from touchdown"};
  Accuracy a[3];
  const double from_s = std::getenv("EST_FROM") != nullptr ? std::atof(std::getenv("EST_FROM")) : 1.0;
  for (int k = 0; k < 3; ++k) a[k] = measure(path, seconds, variant(k), from_s);
  std::printf("\n  %s, %.1f s compared from t = %.1f s (%d estimates), default: %s\n", path.c_str(), a[0].seconds,
              from_s, a[0].estimates, estimation::EkfConfig{}.drift_constraint ? "bound on" : "bound off");
  for (int k = 0; k < 3; ++k) {
    std::printf("    %-20s height drift %+.4f m  velocity RMS %.4f m/s (max %.3f)  tilt max %.2f deg  "
                "constrained updates %u%s",
                names[k], a[k].height_drift_m, a[k].velocity_rms_m_s, a[k].velocity_max_m_s, a[k].tilt_max_deg,
                a[k].constrained, a[k].fell ? "  FELL" : "");
    if (std::isfinite(a[k].fell_at_s)) std::printf(" (compared until t = %.2f s)", a[k].fell_at_s);
    std::printf("\n");
  }
  const estimation::EkfConfig defaults;
  const int chosen = !defaults.drift_constraint ? 0
                     : defaults.drift_reference == estimation::EkfConfig::DriftReference::kPreviousUpdate ? 1 : 2;
  CHECK(a[chosen].estimates > 100);
  CHECK(a[chosen].seconds > 2.0);  // at least 2 s on its feet: standing and the first steps
  CHECK(a[chosen].velocity_rms_m_s < 0.05);
  CHECK(std::fabs(a[chosen].height_drift_m) < 0.02);
}
