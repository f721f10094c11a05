#include "host_sim/fidelity/fidelity_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "gaits/bezier.hpp"
#include "host_sim/fidelity/plan_sampler.hpp"

namespace host_sim {

namespace {

constexpr int kWalkModeStep = 2;  // log column walk_mode (docs/simulation.md)

enum Col {
  kTime, kMode, kDomain, kStance, kPhase, kPelvisZ, kContactL, kContactR, kShinL, kHeelL, kShinR, kHeelR,
  kComL, kComR, kKnee, kKneeRate, kHip, kHipRate, kGait, kNumCols
};
const char* const kColumnNames[kNumCols] = {
    "time_s", "walk_mode", "walk_domain", "walk_stance", "walk_phase", "pelvis_p_WB_z_m", "contact_left",
    "contact_right", "true_left_shin_rad", "true_left_heel_spring_rad", "true_right_shin_rad",
    "true_right_heel_spring_rad", "true_left_com_bar_above_foot_m", "true_right_com_bar_above_foot_m",
    "drive_right_knee_q_rad", "drive_right_knee_dq_rad_s", "drive_right_hip_pitch_q_rad",
    "drive_right_hip_pitch_dq_rad_s", "gait_library"};

// An integer-valued column (mode, domain, stance, library); −1 for a value that is not one (a
// non-finite value must not reach the cast).
int as_int(double v) { return std::isfinite(v) && std::fabs(v) < 1e6 ? static_cast<int>(v) : -1; }

struct Rms {
  double sum2 = 0.0, sum = 0.0;
  long n = 0;
  void add(double e) {
    sum2 += e * e;
    sum += e;
    ++n;
  }
  double rms() const { return n ? std::sqrt(sum2 / n) : std::nan(""); }
  double mean() const { return n ? sum / n : std::nan(""); }
};

}  // namespace

bool plan_pelvis_heights(const gaits::GaitTable& plan, double* ds_m, double* ss_m) {
  for (int d = 0; d < 2; ++d) {
    const PlanDomain domain = static_cast<PlanDomain>(d);
    const double t0 = plan_time_s(plan, domain, 0.0), t1 = plan_time_s(plan, domain, 1.0);
    if (!std::isfinite(t0) || !std::isfinite(t1)) return false;
    // Trapezoidal time average over ≥ 1 ms samples.
    const int n = std::max(1, static_cast<int>(std::ceil((t1 - t0) / 1e-3)));
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
      PlanPoint p;
      if (!sample_plan(plan, domain, t0 + (t1 - t0) * i / n, &p)) return false;
      sum += (i == 0 || i == n ? 0.5 : 1.0) * p.pelvis_z_m;
    }
    (d == 0 ? *ds_m : *ss_m) = sum / n;
  }
  return true;
}

bool compute_fidelity(const LogTable& log, const gaits::GaitTable& plan, int skip_steps, FidelityResult* out,
                      std::string* error) {
  *out = FidelityResult{};
  out->skip_steps = skip_steps;
  int col[kNumCols];
  for (int c = 0; c < kNumCols; ++c) {
    col[c] = log.column(kColumnNames[c]);
    if (col[c] < 0) {
      *error = std::string("the log has no column ") + kColumnNames[c];
      return false;
    }
  }
  if (!plan_pelvis_heights(plan, &out->plan_pelvis_height_ds_m, &out->plan_pelvis_height_ss_m)) {
    *error = std::string("cannot sample the plan ") + plan.name;
    return false;
  }
  out->plan_double_support_s = plan_time_s(plan, PlanDomain::kSingleSupport, 0.0) - plan_time_s(plan, PlanDomain::kDoubleSupport, 0.0);
  const size_t n = log.rows.size();
  if (n > 0) out->gait_model = as_int(log.rows[0][col[kGait]]);
  auto v = [&](size_t r, Col c) { return log.rows[r][col[c]]; };

  // Steps: start rows of every DS entered while stepping; the last one started is incomplete.
  std::vector<size_t> starts;
  size_t end_row = n;  // rows from here on are not stepping any more
  bool stepping = false;
  for (size_t r = 0; r < n; ++r) {
    const bool step_mode = as_int(v(r, kMode)) == kWalkModeStep;
    if (!step_mode) {
      if (stepping) {
        out->stepping_ended = true;
        end_row = r;
        break;
      }
      continue;
    }
    const bool ds = as_int(v(r, kDomain)) == 0;
    if (ds && (!stepping || as_int(v(r - 1, kDomain)) == 1)) starts.push_back(r);
    stepping = true;
  }
  const int complete = starts.empty() ? 0 : static_cast<int>(starts.size()) - 1;
  out->steps = complete;

  const int col_y2 = log.column("walk_y2"), col_yd2 = log.column("walk_yd2");
  Rms com, shin, heel, springs, tracking, desired, deflection;
  double ds_sum = 0.0, ss_sum = 0.0;
  long ds_n = 0, ss_n = 0;
  double both_contact_s = 0.0;
  out->trace.reserve(n);
  int step = -1;
  for (size_t r = 0; r < n; ++r) {
    while (step + 1 < complete && r >= starts[step + 1]) ++step;
    const bool in_step = step >= 0 && r >= starts[step] && r < starts[step + 1] && r < end_row;
    FidelityTraceRow t;
    t.time_s = v(r, kTime);
    t.step = in_step ? step : -1;
    t.counted = in_step && step >= skip_steps;
    t.domain = as_int(v(r, kDomain));
    t.stance = as_int(v(r, kStance)) == 1 ? 1 : 0;
    t.phase = v(r, kPhase);
    const bool contact_l = v(r, kContactL) > 0.5, contact_r = v(r, kContactR) > 0.5;
    t.double_support = contact_l && contact_r;
    t.pelvis_z_m = v(r, kPelvisZ);
    const int st = t.stance;
    t.com_bar_above_stance_m = v(r, st == 0 ? kComL : kComR);
    t.stance_shin_rad = v(r, st == 0 ? kShinL : kShinR);
    t.stance_heel_rad = v(r, st == 0 ? kHeelL : kHeelR);
    t.right_knee_rad = v(r, kKnee);
    t.right_knee_rate_rad_s = v(r, kKneeRate);
    t.right_hip_pitch_rad = v(r, kHip);
    t.right_hip_pitch_rate_rad_s = v(r, kHipRate);
    const double nan = std::nan("");
    t.plan_t_s = t.plan_pelvis_z_m = t.plan_com_bar_above_stance_m = t.plan_stance_shin_rad = t.plan_stance_heel_rad = nan;
    t.plan_right_knee_rad = t.plan_right_knee_rate_rad_s = t.plan_right_hip_pitch_rad = t.plan_right_hip_pitch_rate_rad_s = nan;
    const bool step_mode = as_int(v(r, kMode)) == kWalkModeStep && r < end_row;
    if (step_mode) {
      const PlanDomain domain = t.domain == 0 ? PlanDomain::kDoubleSupport : PlanDomain::kSingleSupport;
      PlanPoint p;
      t.plan_t_s = plan_time_s(plan, domain, t.phase);
      if (std::isfinite(t.plan_t_s) && sample_plan(plan, domain, t.plan_t_s, &p)) {
        // Stance (this row's stance leg) is the table's left leg, leg 0; the right leg is leg 0 in
        // right stance and leg 1 (lifting / swing) in left stance.
        const int right = st == 1 ? 0 : 1;
        t.plan_pelvis_z_m = p.pelvis_z_m;
        t.plan_com_bar_above_stance_m = p.com_bar_above_foot_m[0];
        t.plan_stance_shin_rad = p.shin_rad[0];
        t.plan_stance_heel_rad = p.heel_rad[0];
        t.plan_right_knee_rad = p.knee_rad[right];
        t.plan_right_knee_rate_rad_s = p.knee_rate_rad_s[right];
        t.plan_right_hip_pitch_rad = p.hip_pitch_rad[right];
        t.plan_right_hip_pitch_rate_rad_s = p.hip_pitch_rate_rad_s[right];
      }
    }
    if (t.counted) {
      const double dt = r + 1 < n ? v(r + 1, kTime) - t.time_s : (r > 0 ? t.time_s - v(r - 1, kTime) : 0.0);
      com.add(t.com_bar_above_stance_m - t.plan_com_bar_above_stance_m);
      shin.add(t.stance_shin_rad - t.plan_stance_shin_rad);
      heel.add(t.stance_heel_rad - t.plan_stance_heel_rad);
      springs.add(t.stance_shin_rad - t.plan_stance_shin_rad);
      springs.add(t.stance_heel_rad - t.plan_stance_heel_rad);
      if (col_y2 >= 0 && col_yd2 >= 0) {
        const double y2 = log.rows[r][col_y2], yd2 = log.rows[r][col_yd2];
        const double b = gaits::bezier_value(t.domain == 0 ? plan.alpha_ds[2] : plan.alpha_ss[2], t.phase);
        tracking.add(y2 - yd2);
        desired.add(yd2 - b);
        deflection.add((t.com_bar_above_stance_m - y2) - (t.plan_com_bar_above_stance_m - b));
      }
      if (t.double_support) {
        ds_sum += t.pelvis_z_m;
        ++ds_n;
        both_contact_s += dt;
      } else if (contact_l || contact_r) {
        ss_sum += t.pelvis_z_m;
        ++ss_n;
      }
    }
    out->trace.push_back(t);
  }
  for (int k = 0; k < complete; ++k) {
    FidelityStep s;
    s.index = k;
    s.t_start_s = v(starts[k], kTime);
    s.duration_s = v(starts[k + 1], kTime) - s.t_start_s;
    s.counted = k >= skip_steps;
    for (size_t r = starts[k]; r < starts[k + 1]; ++r) {
      if (v(r, kContactL) > 0.5 && v(r, kContactR) > 0.5) s.double_support_s += v(r + 1, kTime) - v(r, kTime);
    }
    out->step_list.push_back(s);
  }
  out->steps_counted = complete > skip_steps ? complete - skip_steps : 0;
  if (out->steps_counted > 0) {
    out->counted_from_s = v(starts[skip_steps], kTime);
    out->counted_to_s = v(starts[complete], kTime);
  }
  const double nan = std::nan("");
  out->com_height_rms_error_m = com.rms();
  out->com_height_mean_error_m = com.mean();
  out->stance_shin_rms_error_rad = shin.rms();
  out->stance_heel_rms_error_rad = heel.rms();
  out->spring_deflection_rms_error_rad = springs.rms();
  out->com_tracking_mean_m = tracking.mean();
  out->com_tracking_rms_m = tracking.rms();
  out->com_desired_vs_plan_mean_m = desired.mean();
  out->com_desired_vs_plan_rms_m = desired.rms();
  out->com_deflection_mean_m = deflection.mean();
  out->com_deflection_rms_m = deflection.rms();
  out->pelvis_height_ds_m = ds_n ? ds_sum / ds_n : nan;
  out->pelvis_height_ss_m = ss_n ? ss_sum / ss_n : nan;
  out->double_support_s = out->steps_counted ? both_contact_s / out->steps_counted : nan;
  return true;
}

}  // namespace host_sim
