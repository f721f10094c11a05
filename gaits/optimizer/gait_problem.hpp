#pragma once
// The HZD gait NLP of paper eq. (opteqs) for Cassie's full or simple model (host-only).
//
// Hybrid periodic gait: double support (DS, both feet) → lift (identity) → single support (SS,
// left stance, right swing) → impact of the right foot → relabel (legs swapped, mirrored) → DS.
// Direct collocation, trapezoidal: per domain N intervals, N + 1 nodes, each node carrying
// (x, ẋ, ẍ, u, λ) (gait_model.hpp for x); defects x_{k+1} − x_k = h/2 (ẋ_k + ẋ_{k+1}) and the same
// for ẋ, ẍ, h = T/N. Why trapezoidal: with ẍ a node variable the defects are bilinear (only T·ẋ),
// the Hessian of the collocation rows is trivial, and the accuracy is checked independently by
// integrating the model (gaits/optimizer/gait_checker.hpp); Hermite–Simpson would add a midpoint
// per interval (2N + 1 nodes) for the same number of intervals.
//
// Constraints (rows, per node unless said):
//  C1  equations of motion of the domain (eq. eom), ḧ_v = 0 (holonomic: stance sole 5 rows per
//      foot, achilles loop Γ_f in the full model, Γ_s in the simple model); h_v = 0, ḣ_v = 0 at the
//      first DS node (landing sole z, pitch, yaw; its loop; J v = 0 — see gait_functors.hpp for why
//      the other foot is not repeated) — lift is the identity, so
//      SS starts from the last DS state; the impact map at the end of SS; periodicity through the
//      relabelling.
//  C2  output dynamics ÿ + k_d ẏ + k_p y = 0 at every node (divided by k_p: residual in m or rad), y = ẏ = 0 at the first node of each
//      domain (gait-design-facts: FROST/cassie_opt form; the paper states y = ẏ = 0 at the nodes,
//      which with a 6th-order Bézier and collocation over-determines α), y = y^a(q) − B_α(t/T).
//  C3  friction pyramid |f_x|, |f_y| ≤ μ f_z, ZMP |M_pitch| ≤ ½ sole length · f_z, torsion
//      |M_yaw| ≤ kTorsionArm · f_z, f_z ≥ 0, lifting foot's f_z = 0 at the last DS node; swing
//      sole clearance; joint, velocity and torque limits of the parameter table (variable bounds).
//  Timing: T_ss = 0.4 s fixed, T_ds ∈ [0.03, 0.08] s free. Small torso motion: roll, pitch, yaw
//  bounds. Swing leg: sole yaw bound, hip yaw bound. Average velocity: each step's frame
//  advances by (v_x T, v_y T) — the next step starts from P(x_end − [v_x T, v_y T, 0 …]), T = T_ds +
//  T_ss, base x = 0 at every step's DS start (the gauge). Stepping in place: v_x = v_y = 0.
//  Objective: Σ_nodes ṗ_bᵀ ṗ_b (eq. opteqs) + w_u Σ_nodes uᵀu, w_u = 1e-4 (seed authors' weight;
//  makes the over-actuated DS torques unique); the simple model adds a pelvis-rate weight
//  (GaitSettings::base_rate_weight).
//
// Lateral speed needs two steps. P negates y, so a one-step orbit (the step is its own mirror
// image) has zero average lateral velocity: its lateral displacement d is undone by the mirrored
// next step's −d. At v_y ≠ 0 the left- and right-stance steps differ (the leading leg opens the
// stance, the trailing one closes it), so the NLP holds two steps: A, left stance at +v_y, and B,
// the right-stance step mirrored into left stance — which is step A of the command −v_y. Closure
// A → P → B → P → A, each with its own frame advance (+v_y T_A, then −v_y T_B): over the two steps
// the world displacement is d_A − d_B = v_y (T_A + T_B). One gauge row replaces what the one-step
// symmetry fixed: the world's lateral translation (y_A0 = y_B0, each step's pelvis starts at the
// same lateral offset in its own frame). The heading needs none: the landing soles' yaw rows (DS
// start) fix it; a mean-heading row (yaw_A0 + yaw_A,end = 0) on top over-constrained the pair
// (measured: the pair without it reached a lower cost, 25.383 against 25.388 at v_y = 0.1).
#include <string>
#include <vector>

#include "gaits/gait_tables.hpp"
#include "gaits/optimizer/gait_model.hpp"
#include "gaits/optimizer/ipopt_solver.hpp"
#include "gaits/optimizer/nlp_blocks.hpp"

namespace gaits::opt {

// Named bounds and their sources.
struct GaitSettings {
  double vx_mps = 0.0;              // commanded average forward velocity over the step (0: in place)
  // Commanded average lateral velocity over two steps. 0: the one-step orbit closed through the
  // mirroring relabelling (which makes it zero by construction). Otherwise the two-step orbit of
  // GaitProblem (step A at +v_y, step B the mirrored right-stance step, i.e. step A of −v_y).
  double vy_mps = 0.0;
  // DS 16 intervals (1.9–5 ms), measured with build/host/gait-check: with 4 the closed loop through
  // the baked Bézier pulled on the lifting foot with −31 N at T_ds, with 8 −1.9 N (simple model;
  // with the lift as the event f_z = 0 a ZMP excess of 0.04 N·m remained); with 16 the simple
  // gait passes every check. The full model's springs need the finer DS grid more (8: the right
  // sole unloaded 4.8 ms early, |f_x| − μ f_z 19 N before it; 16: 2.4 ms, 4.7 N).
  int ds_intervals = 16;
  int ss_intervals = 10;
  double ss_duration_s = 0.40;      // gait-design-facts: SS 0.40 s fixed (cassie_opt, C-FROST, dairlib)
  double ds_duration_lo_s = 0.03;   // gait-design-facts: DS free in [0.03, 0.08] s
  double ds_duration_hi_s = 0.08;
  double friction_mu = 0.6;         // gait-design-facts: μ 0.6 pyramid (cassie_opt, C-FROST)
  // Lift margins (off by default; gait-opt --lift UNLOAD_N MU). The lift is the event f_z = 0 of
  // the trailing (right) sole; the optimum lets f_z reach zero tangentially at T_ds (1.5 N one
  // node before) with f_x on the pyramid's edge, so in closed loop the full model's foot unloads
  // 2.4 ms early (build/host/gait-check). With margins the lifting sole unloads at least linearly,
  // f_z(t_k) ≥ lift_unload_N (1 − k/N) at DS node k, inside a narrower pyramid (lift_friction_mu).
  // Measured (full, 60 N and 0.45): 987 instead of 542 iterations, lift 1.3 ms early, the SS
  // ringing it excites unchanged (docs/gaits.md), hence not the default.
  double lift_unload_N = 0.0;
  double lift_friction_mu = 0.6;
  // The lifting (right) sole's ZMP band in DS as a fraction of the half sole (1: the whole sole).
  double lift_zmp_scale = 1.0;
  double torsion_arm_m = 0.04;      // |M_z| ≤ 0.04 m · f_z (conservative; a quarter sole length)
  double min_clearance_mid_m = 0.10;    // swing sole height at mid-step (facts: ≥ 0.12 at N/2 for walking)
  double min_clearance_quarter_m = 0.04;  // facts: ≥ 0.04 at N/4 and 3N/4
  double max_swing_height_m = 0.18;  // facts: swing foot height [0, 0.18] m
  // The collocation enforces bounds at the nodes only; between nodes the swing sole rose 4 mm
  // above them (build/host/gait-check at 0.25 ms), so the node bound is lowered by this margin and
  // the checker checks the physical bound everywhere.
  double swing_height_node_margin_m = 0.01;
  double step_width_lo_m = 0.18;     // facts: step width [0.18, 0.28] m at the first node
  double step_width_hi_m = 0.30;     // facts give 0.28; 0.30 admits the table's hip spacing 0.27 + margin
  double pelvis_z_lo_m = 0.80;       // facts give [0.80, 0.88] for walking; 0.95 admits the standing
  double pelvis_z_hi_m = 0.95;       // height region (with 1.05 the optimum sat at the bound, knees straight)
  double roll_max_rad = 0.05;        // facts: roll ±0.05 rad
  double pitch_lo_rad = -0.05;       // facts: pitch [0, 0.1]; −0.05 margin
  double pitch_hi_rad = 0.10;
  double yaw_max_rad = 0.05;
  double hip_yaw_max_rad = 0.10;     // facts: hip yaw joints 0; small band
  double swing_yaw_max_rad = 0.05;   // facts: swing foot yaw 0
  // facts: swing foot pitch 0; the same band as yaw. Without it the light swing foot flailed
  // (toe −1.6 → −0.6 → −2.1 rad at 11.5 rad/s, its velocity limit, ±380 rad/s²: nothing in the
  // cost resists), and that motion was the largest collocation error of the plan (the checker's
  // "plan output error at nodes": 0.011 in the swing sole pitch, both models).
  double swing_pitch_max_rad = 0.05;
  double kp = 400.0, kd = 60.0;      // gait-design-facts: cassie_opt output dynamics k_p 400, k_d 60
  // Output tube: |y| ≤ output_tube [m or rad] and |ẏ| ≤ output_rate_tube at every node after a
  // domain's first. In continuous time the output dynamics keep y ≡ 0 from y = ẏ = 0; at the nodes of
  // the trapezoidal rule they do not (y = 0 at every node over-determines α, see C2 above), and the
  // optimizer used that freedom: with the swing pitch band, the simple optimum ended SS with the
  // swing sole pitch 0.066 off its Bézier (the executed foot landed pitched; build/host/gait-check's
  // "plan output error at nodes"). The tube keeps the plan on the Bézier it bakes; 0 disables it.
  double output_tube = 2e-3;
  double output_rate_tube = 5e-2;
  // The tube at the last SS node, the landing, × this (1: the same tube). With the touchdown
  // bounds the swing leg brakes in the last interval, and at the full tube the plan there sat up to
  // 2 mm / 0.05 m/s off the Bézier the controller executes, i.e. its accelerations up to
  // k_p · 2e-3 + k_d · 0.05 ≈ 4 m/s² off: the executed torques missed the plan's by 8.8 N·m at
  // touchdown and the stance sole's torsion its bound by 0.6–1.9 N·m (build/host/gait-check,
  // simple library v_x 0.4 and 0.6). Measured and not kept: 0.1 at the last two SS nodes, simple
  // v_x 0.6 cold infeasible (877 iterations); 0.1 at the last node, every simple gait ~110
  // iterations instead of ~25 and costs ×1.4–2.3 (v_x 0: 20.54 against 14.26; 0.6: 65.3 against
  // 28.2). So the library stops below v_x 0.4 (docs/gaits.md).
  double output_tube_landing_scale = 1.0;
  // The impact impulse of each sole inside the contact's friction pyramid, ZMP and torsion bounds
  // (as an impulsive contact force must be). Issue 19: the simple library's v_x 0.4 and 0.6
  // entries failed the checker on the stance sole's torsion at touchdown.
  bool impact_friction = false;
  double torque_weight = 1e-4;       // gait-design-facts: 1e-4 weighted torque²
  // Weight of the pelvis angular rates (roll, pitch, yaw rates²) in the objective, next to the
  // paper's 1 on ṗ_b² (0: the paper's objective). Nothing in the paper's objective resists pelvis
  // roll, the SS zero dynamics: the simple model's optimum swung it bang-bang between its ±0.05 rad
  // bounds at ~1.3 rad/s every step, which the trapezoidal rule at SS 10 resolves badly; in closed
  // loop (build/host/gait-check) the roll then left the plan by 0.050–0.081 rad at the end of SS
  // (tolerance 0.02) for v_x 0.2 and 0.4 with v_y ±0.1, and by 0.024–0.038 at v_x −0.4, 0.6, 0.8.
  // With 0.1 (the simple model's default: default_gait_settings) the roll stays inside the bounds
  // smoothly, every checked library gait left its plan by ≤ 0.0057 rad, and the solves got faster
  // (simple v_x = 0 cold 36 instead of 47 iterations; the v_y = ±0.1 pairs 48–50 instead of
  // 342–463). The full model's springs damp that motion already: its cold solve with 0.1 took 282
  // iterations (55 s) instead of 143, so its default stays 0.
  double base_rate_weight = 0.0;
  double max_base_speed_mps = 2.0;
  double max_base_rate_radps = 5.0;
  double max_passive_rate_radps = 30.0;
  double max_acceleration = 500.0;   // bound on every ẍ entry (keeps early iterates sane)
  // Soft touchdowns (issue 19): the swing sole's velocity at the last SS node, x and y within
  // ±touchdown_vxy_max, z in [touchdown_vz_lo, touchdown_vz_hi] (gaits::kGaitTouchdownBounds, the
  // seed authors' values), and its mean height rate over the last SS interval in
  // [touchdown_mean_rate_lo, touchdown_mean_rate_hi]. Without them every gait dropped the sole
  // 4–8 cm in the last SS interval and landed at −2.0 to −2.4 m/s: the node velocity alone does not
  // stop that, the trapezoidal rule puts the drop between the nodes. Off: touchdown_bounds = false.
  bool touchdown_bounds = true;
  double touchdown_vxy_max_mps = kGaitTouchdownBounds.vxy_max_mps;
  double touchdown_vz_lo_mps = kGaitTouchdownBounds.vz_lo_mps;
  double touchdown_vz_hi_mps = kGaitTouchdownBounds.vz_hi_mps;
  double touchdown_mean_rate_lo_mps = kGaitTouchdownBounds.mean_rate_lo_mps;
  double touchdown_mean_rate_hi_mps = kGaitTouchdownBounds.mean_rate_hi_mps;
  // The node's velocity bounds are the table's shrunk by this margin: the executed sole (which
  // follows the Bézier outputs, not the nodes) landed up to 0.025 m/s off the plan's lateral
  // velocity (build/host/gait-check on the v_y ±0.1 library entries, margin 0: |v_y| 0.072–0.075
  // against 0.05), the error source of the checker's plan velocity tolerances.
  double touchdown_node_margin_mps = 0.02;
  // The motors' torque–speed envelope |u| ≤ τ_stall (1 − |ω| / ω_0) at every node, on top of the
  // peak torque (cassie::available_joint_torque_Nm; four linear rows per motor and node); it
  // replaces the bound |ω| ≤ ω_0 it implies. Off: the separate speed bound at ω_0 (before issue 19).
  bool torque_speed_envelope = true;
  // Joint damping of the parameter table in the equations of motion
  // (cassie::reduced_joint_damping_Nms_per_rad; the leaf springs' own is in F_s either way).
  bool joint_damping = true;
  // Bound on the swing (right) leg's shin and heel spring accelerations at the SS nodes (full
  // model; 0: off). The light, unloaded swing foot on its heel spring (1250 N·m/rad, damping 0 in
  // the parameter table) is a stiff, nearly undamped mode that the trapezoidal rule at h = 20 ms
  // cannot represent: unbounded, the plan's swing spring rate flipped sign from node to node while the
  // executed spring rang at its own phase (docs/gaits.md, finding 7). Bounding ẍ makes the plan's
  // swing springs follow their quasi-static deflection, which a smooth Bézier swing motion does not
  // excite. Measured (build/host/gait-check, full model DS 32 / SS 20): off, the swing tarsus rate
  // 0.542 rad/s off the plan (tolerance 0.5: fails); 20 rad/s², all checks pass, worst plan joint
  // rate 0.37; 5 rad/s², worst 0.27 and base rates 0.31 instead of 0.47, for a cost of 24.87
  // instead of 24.74.
  double swing_spring_max_accel_radps2 = 0.0;
  std::string hash() const;          // FNV-1a of every setting, for the table metadata
};

// The settings a model's gaits are solved with (make gaits, make bench-gaits, gait-opt and
// gait-library start from these). The full model's grid is finer, DS 32 / SS 20 intervals: its
// leg springs carry an 8 Hz mode of the body, which the trapezoidal rule at SS 10 (40 ms) does not
// resolve; measured with build/host/gait-check (docs/gaits.md): plan base rates 2.1 rad/s off at
// SS 10, 0.45 at SS 20; the lifting sole's ZMP excess 1.5 N·m at DS 16, 0.26 at DS 32. DS 48 / SS 24
// found a worse optimum (cost 30.4 against 24.7, 667 s) that was no closer to passing. Its swing
// springs are held quasi-static (swing_spring_max_accel_radps2 = 5).
GaitSettings default_gait_settings(CassieModelKind kind);

// Indices of one node's variables in the NLP vector.
struct NodeVars {
  int x, xd, xdd, u, lambda;
  int num_lambda;
};

// Indices of one step's variables: a contiguous block [first_var, first_var + num_vars) of the NLP
// vector, laid out as per node (x, ẋ, ẍ, u, λ), DS nodes then SS nodes; then α_ds, α_ss, T_ds, T_ss
// and the impact impulse.
struct StepVars {
  std::vector<NodeVars> ds_nodes, ss_nodes;
  int alpha_ds = 0, alpha_ss = 0, t_ds = 0, t_ss = 0, impulse = 0;
  int first_var = 0, num_vars = 0;
  // Its rows: [first_row, first_row + num_rows) every row of the step but its closure, then the
  // closure into the next step (impact and relabelling) [close_first_row, + close_num_rows).
  int first_row = 0, num_rows = 0, close_first_row = 0, close_num_rows = 0;
  double vy_mps = 0.0;  // this step's own lateral command (step B of a pair: −GaitSettings::vy_mps)
};

// The solved gait in plain arrays (what the table writer and the checker need).
struct GaitSolution {
  std::string model;  // "full" or "simple"
  int nv = 0;
  double vx_mps = 0.0, vy_mps = 0.0;  // average pelvis velocity over the step
  int ds_nodes = 0, ss_nodes = 0;
  double ds_duration_s = 0, ss_duration_s = 0;
  std::vector<double> alpha_ds, alpha_ss;  // kDsOutputs × 7, kSsOutputs × 7 (row-major)
  // Per node (DS nodes first, then SS nodes): x, ẋ (nv each), u (10), GRF per foot [fx fy fz] (6,
  // zero for the swing foot), centre of mass p_com (3), spring deflections (4: shin L, heel L, shin R, heel R).
  std::vector<double> x, xd, u, grf, com, springs;
  std::vector<double> impact_impulse;  // 12 (DS rows)
  double step_width_m = 0.0;           // left − right sole y at the DS start (the step width row)
  GaitSettings settings;               // what it was solved with
  std::vector<double> z;               // the raw NLP vector (warm starts)
  // IPOPT's final multipliers of this step (StepVars): of its variables' lower and upper bounds, of
  // its rows and of its closure's rows. They warm the dual point of a solve whose steps have the same
  // layout (GaitProblem::warm_start_multipliers): any speed of the same model and grid, one-step or
  // pair.
  std::vector<double> bound_lo_mult, bound_hi_mult, row_mult, close_row_mult;
  double cost = 0;
  std::string status;
  std::string hessian;  // the step's Hessian model (hessian_model_name)
  int iterations = 0;
  double ipopt_seconds = 0, eval_seconds = 0, total_seconds = 0;
  double max_violation = 0;
  std::string settings_hash;
  bool optimal = false;
};

template <CassieModelKind kKind>
class GaitProblem {
 public:
  using GM = GaitModel<kKind>;
  static constexpr int kNv = GM::kNv;
  // The coordinate of a step's first node that its relabelling rows leave out (−1: none), and how
  // many rows that is: the simple model's right tarsus follows from its linear loop (close_step).
  static constexpr int kRelabelSkipped =
      kKind == CassieModelKind::kSimple ? GM::leg_index(1, dynamics::CassieModelTraits<kKind>::kTarsus) : -1;
  static constexpr int kRelabelRows = kRelabelSkipped < 0 ? kNv : kNv - 1;

  explicit GaitProblem(const GaitSettings& settings);
  const GaitSettings& settings() const { return settings_; }
  BlockNlp& nlp() { return nlp_; }
  const GM& model() const { return gm_; }
  // One step (v_y = 0) or two (A, then B: the two-step orbit of a lateral command).
  std::vector<StepVars> steps;

  // Fills the double-valued parts of step `step`'s GaitSolution from an NLP vector; its z is that
  // step's block of variables (what warms a one-step problem or either step of a pair).
  void extract(const std::vector<double>& z, GaitSolution& out, int step = 0) const;
  // Sets step `step`'s initial guess from a previous solution (of this model and grid, or of the
  // simple model on the same grid when this is the full model).
  void warm_start(const GaitSolution& s, int step = 0);
  // The dual point of a warm start: every step's multipliers from warm[step] (the pair's gauge row
  // 0). False, and `out` untouched, unless every step has a source of its own layout with
  // multipliers (a solution of this model and grid, at any speed).
  bool warm_start_multipliers(const std::vector<const GaitSolution*>& warm, SolveResult& out) const;
  // Copies step `step`'s multipliers out of a whole solve's (r) into `out`.
  void extract_multipliers(const SolveResult& r, GaitSolution& out, int step) const;

 private:
  void build();
  void standing_guess(std::vector<double>& x_stand) const;
  GaitSettings settings_;
  GM gm_;
  BlockNlp nlp_;
};

extern template class GaitProblem<CassieModelKind::kFull>;
extern template class GaitProblem<CassieModelKind::kSimple>;

}  // namespace gaits::opt
