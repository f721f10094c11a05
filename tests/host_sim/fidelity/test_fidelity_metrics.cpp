// Plan versus execution (host_sim/fidelity/fidelity_metrics.hpp) on synthetic logs whose truth is
// the plan itself, the plan with a known offset, and known contact patterns: the numbers are then
// known in closed form.
#include <cmath>
#include <string>
#include <vector>

#include "gaits/bezier.hpp"
#include "gaits/gait_tables.hpp"
#include "host_sim/fidelity/fidelity_metrics.hpp"
#include "host_sim/fidelity/log_table.hpp"
#include "host_sim/fidelity/plan_sampler.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using host_sim::PlanDomain;

const char* const kNames[] = {
    "time_s", "walk_mode", "walk_domain", "walk_stance", "walk_phase", "pelvis_p_WB_z_m", "contact_left",
    "contact_right", "true_left_shin_rad", "true_left_heel_spring_rad", "true_right_shin_rad",
    "true_right_heel_spring_rad", "true_left_com_bar_above_foot_m", "true_right_com_bar_above_foot_m",
    "drive_right_knee_q_rad", "drive_right_knee_dq_rad_s", "drive_right_hip_pitch_q_rad",
    "drive_right_hip_pitch_dq_rad_s", "gait_library", "walk_y2", "walk_yd2"};

struct Synthetic {
  double height_offset_m = 0.0;  // added to the stance leg's true height
  double shin_offset_rad = 0.0;  // added to the stance shin deflection
  int both_contact_rows = 10;    // rows at each step's start with both feet in contact (2 ms each)
  int standing_rows = 100;
  int steps = 8;                 // complete steps; one more is started and left incomplete
  bool fall_after = false;       // the stepping mode ends during the last complete step instead
  double desired_offset_m = 0.0;  // the controller's desired p̄_com − p_st z over the plan's Bézier
  double tracking_offset_m = 0.0; // its actual over its desired
};

// 2 ms rows (the log's 500 Hz), the domains as the controller runs them: DS for the plan's T_ds,
// then SS for T_ss, stance alternating; the truth is the plan at the row's phase (+ offsets).
host_sim::LogTable make_log(const gaits::GaitTable& plan, const Synthetic& c) {
  host_sim::LogTable log;
  for (const char* n : kNames) log.names.push_back(n);
  const double dt = 0.002;
  double t = 0.0;
  auto add = [&](int mode, int domain, int stance, double phase, bool both) {
    std::vector<double> row(log.names.size(), 0.0);
    row[0] = t;
    row[1] = mode;
    row[2] = domain;
    row[3] = stance;
    row[4] = phase;
    host_sim::PlanPoint p;
    const PlanDomain d = domain == 0 ? PlanDomain::kDoubleSupport : PlanDomain::kSingleSupport;
    host_sim::sample_plan(plan, d, host_sim::plan_time_s(plan, d, phase), &p);
    row[5] = p.pelvis_z_m;
    row[6] = (both || stance == 0) ? 1.0 : 0.0;
    row[7] = (both || stance == 1) ? 1.0 : 0.0;
    const int st = stance, sw = 1 - stance;
    row[8 + 2 * st] = p.shin_rad[0] + c.shin_offset_rad;
    row[9 + 2 * st] = p.heel_rad[0];
    row[8 + 2 * sw] = p.shin_rad[1];
    row[9 + 2 * sw] = p.heel_rad[1];
    row[12 + st] = p.com_bar_above_foot_m[0] + c.height_offset_m;
    row[12 + sw] = p.com_bar_above_foot_m[1];
    row[18] = static_cast<double>(plan.model);
    const double b = gaits::bezier_value(domain == 0 ? plan.alpha_ds[2] : plan.alpha_ss[2], phase);
    row[20] = b + c.desired_offset_m;
    row[19] = row[20] + c.tracking_offset_m;
    log.rows.push_back(row);
    t += dt;
  };
  for (int i = 0; i < c.standing_rows; ++i) add(1, 0, 0, 0.0, true);
  const int ds_rows = static_cast<int>(std::lround(plan.ds_duration_s / dt));
  const int ss_rows = static_cast<int>(std::lround(plan.ss_duration_s / dt));
  for (int k = 0; k <= c.steps; ++k) {
    const int stance = k % 2;
    const bool last = k == c.steps;
    for (int i = 0; i < ds_rows; ++i) add(2, 0, stance, static_cast<double>(i) / ds_rows, i < c.both_contact_rows);
    for (int i = 0; i < ss_rows; ++i) {
      const bool falls = c.fall_after && k == c.steps - 1 && i > ss_rows / 2;
      add(falls ? 3 : 2, 1, stance, static_cast<double>(i) / ss_rows,
          ds_rows + i < c.both_contact_rows);
    }
    if (last) break;
  }
  return log;
}

}  // namespace

TEST_GROUP(FidelityMetrics){};

TEST(FidelityMetrics, TruthEqualToThePlanGivesZeroErrors) {
  for (const gaits::GaitTable* plan : {&gaits::kGaitSteppingFull, &gaits::kGaitSteppingSimple}) {
    Synthetic c;
    const host_sim::LogTable log = make_log(*plan, c);
    host_sim::FidelityResult r;
    std::string error;
    CHECK_TEXT(host_sim::compute_fidelity(log, *plan, 2, &r, &error), error.c_str());
    CHECK_EQUAL(static_cast<int>(plan->model), r.gait_model);
    CHECK_EQUAL(c.steps, r.steps);
    CHECK_EQUAL(c.steps - 2, r.steps_counted);
    CHECK_FALSE(r.stepping_ended);
    DOUBLES_EQUAL(0.0, r.com_height_rms_error_m, 1e-12);
    DOUBLES_EQUAL(0.0, r.spring_deflection_rms_error_rad, 1e-12);
    DOUBLES_EQUAL(plan->ds_duration_s, r.plan_double_support_s, 1e-12);
    // 10 rows of 2 ms with both feet down per step.
    DOUBLES_EQUAL(0.020, r.double_support_s, 1e-9);
    for (const host_sim::FidelityStep& s : r.step_list) DOUBLES_EQUAL(0.020, s.double_support_s, 1e-9);
  }
}

TEST(FidelityMetrics, KnownOffsetsAndContactsGiveTheirClosedFormNumbers) {
  const gaits::GaitTable& plan = gaits::kGaitSteppingFull;
  Synthetic c;
  c.height_offset_m = -0.012;
  c.shin_offset_rad = 0.02;
  c.both_contact_rows = 40;  // 80 ms: longer than the plan's DS (into SS: unplanned contact)
  c.desired_offset_m = 0.003;
  c.tracking_offset_m = -0.005;
  const host_sim::LogTable log = make_log(plan, c);
  host_sim::FidelityResult r;
  std::string error;
  CHECK_TEXT(host_sim::compute_fidelity(log, plan, 3, &r, &error), error.c_str());
  CHECK_EQUAL(c.steps - 3, r.steps_counted);
  DOUBLES_EQUAL(0.012, r.com_height_rms_error_m, 1e-12);
  DOUBLES_EQUAL(-0.012, r.com_height_mean_error_m, 1e-12);
  DOUBLES_EQUAL(0.02, r.stance_shin_rms_error_rad, 1e-12);
  DOUBLES_EQUAL(0.0, r.stance_heel_rms_error_rad, 1e-12);
  DOUBLES_EQUAL(0.02 / std::sqrt(2.0), r.spring_deflection_rms_error_rad, 1e-12);  // both springs pooled
  DOUBLES_EQUAL(0.080, r.double_support_s, 1e-9);
  // The parts of the height error: −0.012 = −0.005 (tracking) + 0.003 (desired) − 0.010 (deflection).
  DOUBLES_EQUAL(-0.005, r.com_tracking_mean_m, 1e-12);
  DOUBLES_EQUAL(0.003, r.com_desired_vs_plan_mean_m, 1e-12);
  DOUBLES_EQUAL(-0.010, r.com_deflection_mean_m, 1e-12);
  DOUBLES_EQUAL(0.010, r.com_deflection_rms_m, 1e-12);
  // The first counted step starts after the standing rows and three steps.
  const double step_s = 0.002 * (std::lround(plan.ds_duration_s / 0.002) + std::lround(plan.ss_duration_s / 0.002));
  DOUBLES_EQUAL(0.002 * c.standing_rows + 3 * step_s, r.counted_from_s, 1e-9);
  // Pelvis heights: the plan's own in the synthetic truth, split by contact.
  CHECK(std::fabs(r.pelvis_height_ss_m - r.plan_pelvis_height_ss_m) < 0.01);
}

TEST(FidelityMetrics, StepsEndWhereSteppingEnds) {
  Synthetic c;
  c.fall_after = true;
  const host_sim::LogTable log = make_log(gaits::kGaitSteppingSimple, c);
  host_sim::FidelityResult r;
  std::string error;
  CHECK(host_sim::compute_fidelity(log, gaits::kGaitSteppingSimple, 2, &r, &error));
  CHECK(r.stepping_ended);
  // The step the mode left is incomplete: one fewer complete step than without the fall.
  CHECK_EQUAL(c.steps - 1, r.steps);
}

TEST(FidelityMetrics, AMissingColumnIsAnError) {
  host_sim::LogTable log = make_log(gaits::kGaitSteppingSimple, Synthetic{});
  log.names[5] = "something_else";
  host_sim::FidelityResult r;
  std::string error;
  CHECK_FALSE(host_sim::compute_fidelity(log, gaits::kGaitSteppingSimple, 2, &r, &error));
  CHECK(error.find("pelvis_p_WB_z_m") != std::string::npos);
}

TEST(FidelityMetrics, TheLogReaderReadsBackWhatWasWritten) {
  const std::string path = "build/fidelity_log_reader_test.csv";
  std::FILE* f = std::fopen(path.c_str(), "w");
  CHECK(f != nullptr);
  std::fputs("a_s,b_m\n0,1.5\n0.002,nan\n", f);
  std::fclose(f);
  host_sim::LogTable log;
  std::string error;
  CHECK_TEXT(host_sim::read_log_table(path, &log, &error), error.c_str());
  CHECK_EQUAL(1, log.column("b_m"));
  CHECK_EQUAL(-1, log.column("c"));
  CHECK_EQUAL(2u, log.rows.size());
  DOUBLES_EQUAL(1.5, log.rows[0][1], 0.0);
  CHECK(std::isnan(log.rows[1][1]));
  f = std::fopen(path.c_str(), "w");
  std::fputs("a_s,b_m\n0,1.5\n0.002\n", f);
  std::fclose(f);
  CHECK_FALSE(host_sim::read_log_table(path, &log, &error));
  CHECK(error.find(":3:") != std::string::npos);
  std::remove(path.c_str());
}
