#pragma once
// The plan of a baked gait at any instant of its step (host-only): what the optimizer's nominal
// trajectory says the robot's real, deflected state is, read from the table's stored collocation
// nodes (gaits/gait_table.hpp GaitNode) rather than from the Bézier outputs (which are defined on
// the undeflected leg, so for a full-model plan they are not the height the robot is meant to have).
//
// Interpolation. Within one domain the nodes carry the coordinates x and their rates ẋ, so between
// two nodes k, k+1 (h = t_{k+1} − t_k, u = (t − t_k) / h) each coordinate is the cubic Hermite
//   x(t) = (2u³ − 3u² + 1) x_k + (u³ − 2u² + u) h ẋ_k + (−2u³ + 3u²) x_{k+1} + (u³ − u²) h ẋ_{k+1},
// the cubic that Hermite–Simpson collocation implies; it reproduces x_k exactly at u = 0 and x_{k+1}
// at u = 1, and its rate ẋ(t) is the derivative of the same cubic. The domains are interpolated
// separately (the last DS node and the first SS node are the same instant; the impact at the end of
// SS is a jump in ẋ, never interpolated across).
//
// Kinematics: the firmware's own tree (dynamics::CassieModel of the table's model) on the
// interpolated x (ZYX Euler → quaternion, gaits/gait_table.hpp's convention), nothing restated.
// Everything is LEFT stance, as the table is; a right-stance step is the mirror image, and every
// quantity here (heights, pitch-plane joint angles, spring deflections) is unchanged by the mirror.
#include "gaits/gait_table.hpp"

namespace host_sim {

enum class PlanDomain : int { kDoubleSupport = 0, kSingleSupport = 1 };

// Leg index in PlanPoint: 0 = the table's left leg (stance in SS; in DS the leg that stays), 1 = its
// right leg (the one that lifts at the end of DS and swings).
struct PlanPoint {
  double t_s = 0.0;                                    // time since the step's start (DS start)
  int num_coordinates = 0;
  double x[gaits::kMaxGaitCoordinates] = {};           // coordinates, gaits/gait_table.hpp order
  double xd[gaits::kMaxGaitCoordinates] = {};          // their rates
  double pelvis_z_m = 0.0;                             // p_WB z (world, ground at 0)
  double com_bar_above_foot_m[2] = {0.0, 0.0};         // p̄_com_z − foot origin z per leg, real leg
  double shin_rad[2] = {0.0, 0.0};                     // shin (knee leaf) spring deflection (0: simple)
  double heel_rad[2] = {0.0, 0.0};                     // heel spring deflection (0: simple)
  double knee_rad[2] = {0.0, 0.0}, knee_rate_rad_s[2] = {0.0, 0.0};
  double hip_pitch_rad[2] = {0.0, 0.0}, hip_pitch_rate_rad_s[2] = {0.0, 0.0};
};

// First and last node index of a domain (DS: 0 … num_ds_nodes − 1, SS: num_ds_nodes … end).
void plan_domain_nodes(const gaits::GaitTable& table, PlanDomain domain, int* first, int* last);

// The step time of phase s ∈ [0, 1] of a domain: t_first + s (t_last − t_first) over its nodes;
// s is clamped to [0, 1] (the controller's SS phase runs past 1 when the foot lands late: the plan
// has ended there, its last node is what it asks for). NaN for a non-finite s.
double plan_time_s(const gaits::GaitTable& table, PlanDomain domain, double phase);

// The plan at step time t_s within `domain` (clamped to the domain's node span). False for a table
// this cannot read (no nodes, unknown model, coordinates not 18/22, degenerate quaternion).
bool sample_plan(const gaits::GaitTable& table, PlanDomain domain, double t_s, PlanPoint* out);

// p̄_com_z − foot origin z of each leg (0 left, 1 right) for a full-model configuration q (the
// firmware's layout, cassie_parameters.hpp: p_WB, quat_WB w x y z, left leg, right leg), on the
// leg as it is (springs deflected): the same kinematics the plan side uses, applied to the
// simulator's joint truth. False for a degenerate quaternion.
bool full_model_com_bar_above_feet(const double q[23], double out_m[2]);

}  // namespace host_sim
