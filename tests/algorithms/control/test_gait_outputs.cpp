// algorithms/control: the controller's outputs against the plan's, their Jacobians and rates against
// finite differences, the left/right mirror, and the controller's torques (finite, within limits).
//
// The plan's outputs are the optimizer's own gaits::opt::gait_outputs (gaits/optimizer/gait_model.hpp)
// on each stored node of each baked table, on the table's own model (full or simple) with the node's
// coordinates (springs deflected, tarsus as solved). The controller's path is the firmware's: the
// pelvis orientation as a quaternion, the ten motor angles and rates, on the full model with the
// springs zeroed and the tarsus tied to the knee, in the heading frame. So the test covers the
// undeflection, the Euler angles from the quaternion, the rates from ω_B and the simple model's tree
// against the full model's at zero deflection.
#include <cmath>
#include <limits>

#include "algorithms/control/walking_controller.hpp"
#include "gaits/gait_library.hpp"
#include "gaits/gait_tables.hpp"
#include "gaits/optimizer/gait_model.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using control::StanceMeasurement;
using control::WalkingConfig;
using control::WalkingInput;
using dynamics::CassieModelKind;

struct Models {
  dynamics::CassieFullModel full;
  dynamics::CassieConstraintGeometry geometry;
  WalkingConfig config;
  Models() {
    dynamics::make_cassie_full_model(full);
    geometry = dynamics::make_cassie_constraint_geometry();
    config = control::make_walking_config();
    config.model = &full;
    config.geometry = &geometry;
  }
};
const Models& models() {
  static const Models m;
  return m;
}

// Leg-joint index (table coordinates) of each motor, per model.
int motor_joint_index(gaits::GaitModel model, int motor_in_leg) {
  constexpr int kFull[5] = {cassie::kHipRoll, cassie::kHipYaw, cassie::kHipPitch, cassie::kKnee, cassie::kFoot};
  constexpr int kSimple[5] = {cassie::kSimpleHipRoll, cassie::kSimpleHipYaw, cassie::kSimpleHipPitch,
                              cassie::kSimpleKnee, cassie::kSimpleFoot};
  return model == gaits::GaitModel::kFull ? kFull[motor_in_leg] : kSimple[motor_in_leg];
}

// Quaternion (w x y z) of Rz(ψ) Ry(θ) Rx(φ) and ω_B of the Euler rates (gait_model.hpp's conventions).
void input_from_node(const gaits::GaitTable& table, const gaits::GaitNode& node, WalkingInput& in) {
  in = WalkingInput{};
  gaits::opt::euler_to_quaternion(node.x[3], node.x[4], node.x[5], in.q_WB_wxyz);
  const double cr = std::cos(node.x[3]), sr = std::sin(node.x[3]), cp = std::cos(node.x[4]), sp = std::sin(node.x[4]);
  const double dr = node.xd[3], dp = node.xd[4], dy = node.xd[5];
  in.w_WB_B_rad_s[0] = dr - sp * dy;
  in.w_WB_B_rad_s[1] = cr * dp + sr * cp * dy;
  in.w_WB_B_rad_s[2] = -sr * dp + cr * cp * dy;
  const int per_leg = (table.num_coordinates - 6) / 2;
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < 5; ++k) {
      const int i = 6 + side * per_leg + motor_joint_index(table.model, k);
      in.motor_q_rad[side * 5 + k] = node.x[i];
      in.motor_qd_rad_s[side * 5 + k] = node.xd[i];
    }
  }
  in.request = control::WalkRequest::kStand;
}

// The plan's outputs at a node, rotated into the heading frame (the controller removes the yaw).
template <CassieModelKind kKind, bool kSS>
void plan_outputs(const gaits::GaitNode& node, double* y, double* yd) {
  static const gaits::opt::GaitModel<kKind> gm;
  double zero[gaits::kMaxGaitCoordinates] = {};
  double ydd[gaits::kSsOutputs];
  gaits::opt::gait_outputs<double, kKind, kSS>(gm, node.x, node.xd, zero, y, yd, ydd);
  const double c = std::cos(node.x[5]), s = std::sin(node.x[5]);
  const int vectors[2] = {0, 4};
  for (int v = 0; v < (kSS ? 2 : 1); ++v) {
    const int o = vectors[v];
    const double x = y[o], yy = y[o + 1], xd = yd[o], yyd = yd[o + 1];
    y[o] = c * x + s * yy;
    y[o + 1] = -s * x + c * yy;
    yd[o] = c * xd + s * yyd;
    yd[o + 1] = -s * xd + c * yyd;
  }
}

double max_output_difference(const gaits::GaitTable& table, double* worst_rate) {
  double worst = 0.0;
  *worst_rate = 0.0;
  const int n = table.num_ds_nodes + table.num_ss_nodes;
  for (int i = 0; i < n; ++i) {
    const gaits::GaitNode& node = table.nodes[i];
    const bool ss = i >= table.num_ds_nodes;
    WalkingInput in;
    input_from_node(table, node, in);
    StanceMeasurement m;
    CHECK(control::measure_stance(models().config, in, 0, m));
    double y[gaits::kSsOutputs], yd[gaits::kSsOutputs];
    const bool full = table.model == gaits::GaitModel::kFull;
    if (ss) {
      full ? plan_outputs<CassieModelKind::kFull, true>(node, y, yd) : plan_outputs<CassieModelKind::kSimple, true>(node, y, yd);
    } else {
      full ? plan_outputs<CassieModelKind::kFull, false>(node, y, yd)
           : plan_outputs<CassieModelKind::kSimple, false>(node, y, yd);
    }
    const int no = ss ? gaits::kSsOutputs : gaits::kDsOutputs;
    for (int k = 0; k < no; ++k) {
      const double a = ss ? m.y_ss[k] : m.y_ds[k];
      const double ad = ss ? m.yd_ss[k] : m.yd_ds[k];
      worst = std::fmax(worst, std::fabs(a - y[k]));
      *worst_rate = std::fmax(*worst_rate, std::fabs(ad - yd[k]));
    }
  }
  return worst;
}

WalkingInput nominal_input() {
  WalkingInput in;
  input_from_node(gaits::kGaitSteppingFull, gaits::kGaitSteppingFull.nodes[gaits::kGaitSteppingFull.num_ds_nodes + 3], in);
  return in;
}

}  // namespace

TEST_GROUP(ControlOutputs){};

TEST(ControlOutputs, EveryStoredNodeOfEveryBakedTableMatchesThePlanTo1e9) {
  double worst = 0.0, worst_rate = 0.0;
  const gaits::GaitTable* tables[] = {&gaits::kGaitSteppingFull, &gaits::kGaitSteppingSimple};
  for (const gaits::GaitTable* t : tables) {
    double r;
    worst = std::fmax(worst, max_output_difference(*t, &r));
    worst_rate = std::fmax(worst_rate, r);
  }
  for (int i = 0; i < gaits::kGaitLibraryPlans.num_tables; ++i) {
    double r;
    worst = std::fmax(worst, max_output_difference(*gaits::kGaitLibraryPlans.tables[i], &r));
    worst_rate = std::fmax(worst_rate, r);
  }
  DOUBLES_EQUAL(0.0, worst, 1e-9);
  DOUBLES_EQUAL(0.0, worst_rate, 1e-9);
}

TEST(ControlOutputs, MotorJacobiansMatchCentralDifferences) {
  const WalkingInput base = nominal_input();
  StanceMeasurement m;
  CHECK(control::measure_stance(models().config, base, 0, m));
  const double h = 1e-6;
  double worst = 0.0;
  for (int j = 0; j < control::kNumMotors; ++j) {
    WalkingInput p = base, n = base;
    p.motor_q_rad[j] += h;
    n.motor_q_rad[j] -= h;
    StanceMeasurement mp, mn;
    CHECK(control::measure_stance(models().config, p, 0, mp));
    CHECK(control::measure_stance(models().config, n, 0, mn));
    const int leg = j / 5, k = j % 5;
    for (int r = 0; r < 3; ++r) {
      // p̄_com − p_st (rows 0..2) and p̄_com − p_sw (rows 4..6): −∂p_foot/∂θ.
      const double fd = (mp.y_ss[(leg == 0 ? 0 : 4) + r] - mn.y_ss[(leg == 0 ? 0 : 4) + r]) / (2 * h);
      worst = std::fmax(worst, std::fabs(fd + m.J.J_foot[leg](r, k)));
    }
    if (leg == 1) {
      const double fd = (mp.y_ss[8] - mn.y_ss[8]) / (2 * h);
      worst = std::fmax(worst, std::fabs(fd - m.J.J_pitch[1](0, k)));
    }
    const double fd_yaw = (mp.y_ss[leg == 0 ? 3 : 7] - mn.y_ss[leg == 0 ? 3 : 7]) / (2 * h);
    worst = std::fmax(worst, std::fabs(fd_yaw - (k == 1 ? 1.0 : 0.0)));
  }
  DOUBLES_EQUAL(0.0, worst, 1e-7);
}

TEST(ControlOutputs, RatesMatchCentralDifferencesAlongTheMotion) {
  // Motors move at their rates, the pelvis turns at ω_B (no yaw rate: the heading frame is fixed).
  WalkingInput base = nominal_input();
  base.w_WB_B_rad_s[0] = 0.3;
  base.w_WB_B_rad_s[1] = -0.2;
  base.w_WB_B_rad_s[2] = 0.0;
  StanceMeasurement m;
  CHECK(control::measure_stance(models().config, base, 0, m));
  const double dt = 1e-6;
  auto moved = [&](double t) {
    WalkingInput in = base;
    for (int j = 0; j < control::kNumMotors; ++j) in.motor_q_rad[j] += base.motor_qd_rad_s[j] * t;
    const Eigen::Quaterniond q(base.q_WB_wxyz[0], base.q_WB_wxyz[1], base.q_WB_wxyz[2], base.q_WB_wxyz[3]);
    const Eigen::Vector3d w(base.w_WB_B_rad_s[0], base.w_WB_B_rad_s[1], base.w_WB_B_rad_s[2]);
    const Eigen::Quaterniond dq(Eigen::AngleAxisd(w.norm() * t, w.normalized()));
    const Eigen::Quaterniond qt = q * dq;
    in.q_WB_wxyz[0] = qt.w();
    in.q_WB_wxyz[1] = qt.x();
    in.q_WB_wxyz[2] = qt.y();
    in.q_WB_wxyz[3] = qt.z();
    StanceMeasurement out;
    CHECK(control::measure_stance(models().config, in, 0, out));
    return out;
  };
  const StanceMeasurement p = moved(dt), n = moved(-dt);
  double worst = 0.0;
  for (int k = 0; k < gaits::kSsOutputs; ++k) {
    // Positions in the heading frame: with a yaw change ψ̇ ≠ 0 they would also turn with it.
    if (k == 0 || k == 1 || k == 4 || k == 5) continue;
    worst = std::fmax(worst, std::fabs((p.y_ss[k] - n.y_ss[k]) / (2 * dt) - m.yd_ss[k]));
  }
  for (int k = 0; k < gaits::kDsOutputs; ++k) {
    worst = std::fmax(worst, std::fabs((p.y_ds[k] - n.y_ds[k]) / (2 * dt) - m.yd_ds[k]) * (k < 2 ? 0.0 : 1.0));
  }
  DOUBLES_EQUAL(0.0, worst, 1e-6);
}

TEST(ControlOutputs, RightStanceIsTheMirroredLeftStance) {
  const WalkingInput in = nominal_input();
  // The mirror image: legs swapped, hip roll and yaw negated, roll and yaw negated (q → (w, −x, y, −z)).
  WalkingInput mir = in;
  mir.q_WB_wxyz[1] = -in.q_WB_wxyz[1];
  mir.q_WB_wxyz[3] = -in.q_WB_wxyz[3];
  mir.w_WB_B_rad_s[0] = -in.w_WB_B_rad_s[0];
  mir.w_WB_B_rad_s[2] = -in.w_WB_B_rad_s[2];
  for (int k = 0; k < 5; ++k) {
    const double s = k < 2 ? -1.0 : 1.0;
    mir.motor_q_rad[k] = s * in.motor_q_rad[5 + k];
    mir.motor_q_rad[5 + k] = s * in.motor_q_rad[k];
    mir.motor_qd_rad_s[k] = s * in.motor_qd_rad_s[5 + k];
    mir.motor_qd_rad_s[5 + k] = s * in.motor_qd_rad_s[k];
  }
  StanceMeasurement a, b;
  CHECK(control::measure_stance(models().config, in, 0, a));
  CHECK(control::measure_stance(models().config, mir, 1, b));
  for (int k = 0; k < gaits::kSsOutputs; ++k) {
    DOUBLES_EQUAL(a.y_ss[k], b.y_ss[k], 1e-12);
    DOUBLES_EQUAL(a.yd_ss[k], b.yd_ss[k], 1e-12);
  }
  for (int k = 0; k < gaits::kDsOutputs; ++k) DOUBLES_EQUAL(a.y_ds[k], b.y_ds[k], 1e-12);
}

TEST_GROUP(WalkingController){};

TEST(WalkingController, TorquesAreFiniteAndWithinLimitsForAnyInput) {
  const WalkingConfig& config = models().config;
  control::WalkingState state;
  control::walking_reset(state);
  control::WalkingOutput out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double bad[] = {nan, inf, -inf, 1e300, -1e300, 0.0};
  uint32_t seed = 12345;
  auto rnd = [&]() {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) * (1.0 / 16777216.0) * 2.0 - 1.0;
  };
  const control::WalkRequest requests[] = {control::WalkRequest::kStand, control::WalkRequest::kStep,
                                           control::WalkRequest::kDamp};
  for (int it = 0; it < 3000; ++it) {
    WalkingInput in = nominal_input();
    for (int j = 0; j < control::kNumMotors; ++j) {
      in.motor_q_rad[j] += 0.3 * rnd();
      in.motor_qd_rad_s[j] = 5.0 * rnd();
    }
    if (it % 7 == 0) in.motor_q_rad[it % 10] = bad[it % 6];
    if (it % 11 == 0) in.motor_qd_rad_s[it % 10] = bad[(it / 11) % 6];
    if (it % 13 == 0) in.q_WB_wxyz[it % 4] = bad[(it / 13) % 6];
    if (it % 17 == 0) in.w_WB_B_rad_s[it % 3] = bad[(it / 17) % 6];
    if (it % 19 == 0) in.v_H_m_s[0] = bad[(it / 19) % 6];
    in.contact[0] = rnd() > 0.0;
    in.contact[1] = rnd() > 0.0;
    in.estimate_valid = true;
    in.request = requests[(it / 500) % 3];
    in.vx_command_mps = (it % 23 == 0) ? nan : 0.5 * rnd();
    in.vy_command_mps = 0.2 * rnd();
    control::walking_step(config, in, state, out);
    for (int j = 0; j < control::kNumMotors; ++j) {
      CHECK(std::isfinite(out.torque_Nm[j]));
      CHECK(std::fabs(out.torque_Nm[j]) <= config.torque_limit_Nm[j]);
    }
  }
}

TEST(WalkingController, StartsAtZeroTorqueAndRampsUp) {
  const WalkingConfig& config = models().config;
  control::WalkingState state;
  control::walking_reset(state);
  control::WalkingOutput out;
  WalkingInput in = nominal_input();  // at rest in that pose
  for (double& v : in.motor_qd_rad_s) v = 0.0;
  for (double& w : in.w_WB_B_rad_s) w = 0.0;
  control::walking_step(config, in, state, out);
  double first = 0.0;
  for (double t : out.torque_Nm) first = std::fmax(first, std::fabs(t));
  const int ramp_ticks = static_cast<int>(config.torque_ramp_s / config.tick_s);
  for (int i = 1; i < ramp_ticks; ++i) control::walking_step(config, in, state, out);
  double after = 0.0;
  for (double t : out.torque_Nm) after = std::fmax(after, std::fabs(t));
  CHECK(out.mode == control::WalkMode::kStand);
  // First tick: 1/ramp_ticks of a command bounded by the torque limits (< 200 N·m): below 0.5 N·m,
  // no step in the motor torques when RUN begins; by the end of the ramp it carries the weight.
  CHECK(first < 200.0 / ramp_ticks);
  CHECK(after > 10.0);
}

TEST(WalkingController, DampModeIsJointDampingOnly) {
  const WalkingConfig& config = models().config;
  control::WalkingState state;
  control::walking_reset(state);
  control::WalkingOutput out;
  WalkingInput in = nominal_input();
  in.request = control::WalkRequest::kDamp;
  for (int j = 0; j < control::kNumMotors; ++j) in.motor_qd_rad_s[j] = 0.1 * (j + 1);
  control::walking_step(config, in, state, out);
  CHECK(out.mode == control::WalkMode::kDamp);
  for (int j = 0; j < control::kNumMotors; ++j) {
    DOUBLES_EQUAL(-config.damp_mode_Nms_rad[j % 5] * 0.1 * (j + 1), out.torque_Nm[j], 1e-12);
  }
}
