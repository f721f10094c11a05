#pragma once
// A baked gait (firmware-grade, no heap): what the trajectory optimizer (gaits/optimizer/) solved,
// as plain constant data the walking controller and the plan-versus-execution figures read.
//
// One gait is one step of the hybrid periodic orbit of paper Sec. II-B: double support (DS, both
// feet) → lift → single support (SS, LEFT stance, right swing) → impact → relabelled DS. A right-
// stance step is the same gait mirrored (gait_model.hpp's relabelling). Desired outputs (paper eq.
// fcl) are 6th-order Bézier polynomials in the phase s = t / T of each domain:
//   DS outputs (kDsOutputs): p̄_com − p_stance (x, y, z) [m], stance hip yaw [rad], pelvis roll,
//                            pitch [rad];
//   SS outputs (kSsOutputs): p̄_com − p_stance (x, y, z) [m], stance hip yaw [rad],
//                            p̄_com − p_swing (x, y, z) [m], swing hip yaw [rad], swing sole pitch
//                            (sine of the sole line's inclination, z of its unit heel→toe axis),
// with p̄_com = p_WB + R_WB [0, 0, −0.125]ᵀ (world axes), evaluated on the undeflected leg: spring
// deflections zeroed and the tarsus at its rigid value θ_t = c − θ_k (c: the simple model's Γ_s
// constant, dynamics::CassieConstraintGeometry::knee_plus_tarsus_rad), so that the outputs are
// functions of the pelvis pose and the motor angles only and the springs stay passive.
//
// The nominal trajectory is stored at the collocation nodes (DS nodes first, then SS nodes; the
// last DS node and the first SS node are the same instant): the optimizer's coordinates x = [p_WB
// (3) m; roll, pitch, yaw (ZYX, R_WB = Rz Ry Rx) rad; leg joints in the model's order, left leg
// first], their rates, the joint-side motor torques, the ground reaction forces, the centre of mass
// and the spring deflections. `bounds` are the constraint bounds the gait was solved with, so the
// independent checker (host_sim/gait_check/) re-checks them from the table alone.
#include "gaits/bezier.hpp"

namespace gaits {

constexpr int kDsOutputs = 6;
constexpr int kSsOutputs = 9;
constexpr int kMaxGaitNodes = 64;
constexpr int kMaxGaitCoordinates = 22;  // the full model's velocity dimension
constexpr int kGaitMotors = 10;          // left hip roll, hip yaw, hip pitch, knee, toe; right same

enum class GaitModel : int { kFull = 0, kSimple = 1 };

struct GaitNode {
  double t_s;                          // time since the start of the step (DS start)
  double x[kMaxGaitCoordinates];       // coordinates (first `num_coordinates` used)
  double xd[kMaxGaitCoordinates];      // their time derivatives
  double u_Nm[kGaitMotors];            // joint-side motor torques
  double f_left_W_N[3];                // left sole contact force, world axes
  double f_right_W_N[3];               // right sole contact force, world axes (0 in SS: swing)
  double p_com_W_m[3];                 // centre of mass, world frame
  double spring_rad[4];                // shin L, heel L, shin R, heel R (0 in the simple model)
};

// The named constraint bounds of the NLP (gaits/optimizer/gait_problem.hpp, GaitSettings).
struct GaitBounds {
  double friction_mu;
  double torsion_arm_m;
  double half_sole_length_m;
  double min_clearance_mid_m;
  double min_clearance_quarter_m;
  double max_swing_height_m;
  double kp, kd;                       // output dynamics ÿ + k_d ẏ + k_p y = 0 of the NLP
  double swing_yaw_max_rad;            // |swing sole yaw| band
  double swing_pitch_max_rad;          // |swing sole pitch| band (the NLP bounds its sine)
};

struct GaitTable {
  const char* name;
  GaitModel model;
  int num_coordinates;                 // 22 (full) or 18 (simple)
  double vx_mps, vy_mps;               // average pelvis velocity over the step (the command)
  double ds_duration_s, ss_duration_s;
  double alpha_ds[kDsOutputs][kBezierCoefficients];
  double alpha_ss[kSsOutputs][kBezierCoefficients];
  int num_ds_nodes, num_ss_nodes;
  GaitNode nodes[kMaxGaitNodes];
  GaitBounds bounds;
  // Solver metadata (what produced the table).
  double cost;
  const char* solver_status;
  int iterations;
  double ipopt_seconds, eval_seconds, total_seconds;
  double max_violation;
  const char* settings_hash;
};

}  // namespace gaits
