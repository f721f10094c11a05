#pragma once
// Independent checker of a baked gait (issue 6, deliverable 3): from a gaits::GaitTable alone and
// the firmware's own rigid-body model (algorithms/dynamics/), it closes the loop on one step of
// the hybrid periodic orbit of paper Sec. II-B and measures how physical and how periodic it is.
// Nothing of gaits/optimizer/ is included: its NLP functors are what this checks.
//
// One step, integrated with classical RK4 at a fixed step (the table's node instants fall on steps):
//   DS  (both soles held)   t ∈ [0, t_lift]             10 motors, 6 outputs
//   SS  (left sole held)    t ∈ [t_lift, t_lift + T_ss]  9 motors (left toe unpowered), 9 outputs
// with t_lift = T_ds unless the right sole's normal force reaches zero earlier: the lift is the
// state-dependent event f_z = 0 (paper Sec. II-B), so the foot is never pulled on the ground;
// how early it lifts is itself checked. SS outputs run on their own clock from t_lift.
//   right-foot impact (perfectly inelastic, into DS), left/right relabelling → compared with node 0
//   (of the next step's table for a two-step lateral orbit, check_gait's `next`).
// At each instant the controller solves for (v̇, u, λ) from
//   D(q) v̇ + h(q, v) − F_s(q, v) = B u + J_cᵀ λ               (paper eq. eom)
//   J_c v̇ + J̇_c v = −2 ω_b J_c v − ω_b² (Γ − Γ*)             (holonomic, mild Baumgarte)
//   J_y v̇ + J̇_y v = B̈_α − k_d (ẏ − Ḃ_α) − k_p (y − B_α)       (output dynamics, paper eq. fcl)
// with J_c the domain's rows of dynamics::cassie_domain_constraints (sole contacts and the loop
// rows) and y the domain's outputs of gaits/gait_table.hpp (undeflected leg). In SS the system is
// square; in DS u is the torque closest to the table's (linearly interpolated between nodes), each
// motor's change measured against its torque limit, that satisfies the 6 output rows
// (equality-constrained weighted least squares) and, in the full model, a 7th
// row: the right sole's normal force follows the plan's (linearly interpolated), so the load
// leaves the lifting foot as planned (see evaluate() for why not in the simple model).
//
// Every integration step re-evaluates the constraints of the NLP (friction pyramid, f_z ≥ 0, ZMP,
// torsion, torque and joint limits, swing sole height and clearances, output tracking); at the
// nodes the executed state is compared with the planned one; at the end, periodicity.
//
// Each result is a GaitCheckItem: the worst value over the step of one checked quantity, the bound
// it must respect (pass if value ≤ bound, or ≥ for a lower bound), and when it happened.
#include <cstdio>
#include <string>
#include <vector>

#include "gaits/gait_library.hpp"
#include "gaits/gait_table.hpp"

namespace host_sim {

enum class GaitCheckStatus {
  kOk,
  kBadTable,           // node counts, durations or model kind out of range
  kModelFailed,        // the rigid-body model could not be built
  kDynamicsFailed,     // degenerate quaternion, vertical sole line, singular mass matrix or constraints
  kOutputsSingular,    // the output-to-torque map is rank deficient (controller not defined)
};

const char* to_string(GaitCheckStatus status);

struct GaitCheckConfig {
  double step_s = 0.25e-3;              // RK4 step (rounded so each domain is a whole number of steps)
  double baumgarte_rate_radps = 10.0;   // ω_b of the holonomic stabilisation (0 disables it)
  double torque_limit_scale = 1.0;      // × cassie::joint_torque_limit_Nm (negative tests)
  double clearance_window = 0.1;        // ± fraction of SS around 1/4, 1/2, 3/4 for the clearances
  // Tolerances. The NLP enforces its constraints only at the collocation nodes (trapezoidal rule,
  // DS 16 intervals, SS 10 intervals of 40 ms); between nodes and in closed loop the executed motion
  // differs by the collocation error, O(h²): per coordinate ≈ T h²/12 · max|x⃛| over the step
  // (h = 40 ms, T ≈ 0.45 s: 6e-5 s³ × |x⃛|, i.e. ~3 mm or 3e-3 rad for |x⃛| ~ 50 /s³ of the swing
  // leg), and for rates the same with x⁗ (~0.05–0.1 rad/s). In SS 9 outputs fix 9 of the 12 free
  // coordinates of the left-stance robot; the rest (pelvis roll/pitch/yaw about the stance foot,
  // the zero dynamics) are not corrected and carry that error to the end of the step.
  // Measured on kGaitSteppingSimple (DS 16 intervals of 1.9 ms): positions 0.8 mm, angles
  // 0.0185 rad, base rates 0.044 rad/s, joint rates 0.13 rad/s, COM height 0.8 mm (plan).
  double contact_force_tol_N = 1.0;         // f_z ≥ −1 N, friction/ZMP/torsion excess ≤ 1 N (× arm):
                                            // 0.3 % of body weight, the NLP's force residual scale
  double swing_angle_tol_rad = 1e-2;        // swing sole yaw/pitch beyond their band between nodes
  double swing_ground_tol_m = 1e-3;         // swing sole (capsule bottom) ≥ −1 mm, except in the
                                            // last SS interval, the landing, where the sole comes
                                            // down at 0.1–0.4 m/s and arriving early is the
                                            // touchdown sole height's business (its tolerance)
  double tracking_tol = 1e-3;               // |y − B_α| ≤ 1 mm / 1 mrad: the PD (k_p 400, k_d 60)
                                            // only corrects the DS→SS state mismatch (≤ plan error)
  double periodic_pos_tol_m = 5e-3;         // O(h²) estimate ×~2; a step-to-step controller absorbs
  double periodic_angle_tol_rad = 2e-2;     // 1.1°: 18 mm at the 0.9 m leg, a foot-placement
                                            // correction the walking controller makes every step
  double periodic_lin_vel_tol_mps = 5e-2;   // 5 cm/s: 10 % of the swing-foot speed scale
  double periodic_rate_tol_radps = 0.5;     // joint rates reach ~5 rad/s in swing: 10 %
  double lift_early_tol_s = 2.5e-3;         // the right sole may unload before T_ds (the lift is
                                            // the event f_z = 0): up to half the 5 ms hold of the
                                            // firmware's contact classifier, which cannot see less
  double touchdown_height_tol_m = 5e-3;     // the impact is applied at T_ss wherever the sole is
  double touchdown_velocity_tol_mps = 1e-2; // executed touchdown velocity beyond the table's bounds
                                            // (gaits::kGaitTouchdownBounds; the NLP solves its
                                            // nodes 0.02 m/s inside them)
  double plan_pos_tol_m = 5e-3;             // as the periodicity tolerances (same error source)
  double plan_angle_tol_rad = 2e-2;
  double plan_lin_vel_tol_mps = 5e-2;
  double plan_rate_tol_radps = 0.5;
  double plan_com_height_tol_m = 5e-3;
  double plan_spring_tol_rad = 1e-2;        // spring deflections are ~0.02–0.05 rad under load
};

struct GaitCheckItem {
  std::string group;   // "constraint", "periodicity", "plan" or "info"
  std::string name;
  std::string unit;
  std::string where;   // the foot, joint, motor or output where the worst value happened
  double value = 0.0;  // worst measured value
  double bound = 0.0;  // limit or tolerance
  bool upper = true;   // pass if value ≤ bound (else value ≥ bound)
  double t_s = -1.0;   // time of the worst value since DS start (−1: not time resolved)
  bool informational = false;  // reported, not part of the verdict
  double margin() const { return upper ? bound - value : value - bound; }
  bool pass() const { return informational || margin() >= 0.0; }
};

struct GaitCheckReport {
  std::string table_name;
  GaitCheckStatus status = GaitCheckStatus::kOk;
  double failure_time_s = -1.0;  // where the integration stopped, if status ≠ kOk
  bool pass = false;
  int steps = 0;
  double lift_time_s = -1.0;     // where DS ended: T_ds, or earlier at the lift event f_z = 0
  double ds_step_s = 0.0, ss_step_s = 0.0;
  std::vector<GaitCheckItem> items;
  // The item named `name` (nullptr if absent).
  const GaitCheckItem* find(const std::string& name) const;
};

// Checks one table (see the file comment). Host code: allocates its workspace once per call.
// `next` is the step the impact leads into: null for the one-step orbit (the table itself); for a
// lateral gait, the table of the mirrored next step, the library's entry at (v_x, −v_y)
// (gaits/optimizer/gait_problem.hpp: the two-step orbit).
GaitCheckReport check_gait(const gaits::GaitTable& table, const GaitCheckConfig& config,
                           const gaits::GaitTable* next = nullptr);

// The table a library plan's impact leads into (check_gait's `next`): the plan itself at v_y = 0,
// else the plan at (v_x, −v_y), the other step of its two-step orbit; nullptr if the library has
// no such plan (a malformed library: the caller reports it as a failure).
const gaits::GaitTable* next_step_plan(const gaits::GaitLibraryPlans& plans, const gaits::GaitTable& table);

// Human-readable report (one line per item, FAIL marked) to `out` (stdout if null).
void print_gait_check_report(const GaitCheckReport& report, std::FILE* out);

// --- Conventions of gaits/gait_table.hpp, implemented here from its prose (also for the tests) ---

// Quaternion (w x y z) of R_WB = Rz(yaw) Ry(pitch) Rx(roll).
void euler_zyx_to_quaternion(double roll, double pitch, double yaw, double quat_wxyz[4]);
// (roll, pitch, yaw) of a unit quaternion, pitch ∈ [−π/2, π/2].
void quaternion_to_euler_zyx(const double quat_wxyz[4], double rpy[3]);
// Left/right relabelling of table coordinates (or rates) x ∈ R^nv: legs swapped; base y, roll, yaw
// and each leg's hip roll and hip yaw negated. `joints_per_leg` = (nv − 6) / 2. An involution.
void relabel_coordinates(const double* in, double* out, int nv);

}  // namespace host_sim
