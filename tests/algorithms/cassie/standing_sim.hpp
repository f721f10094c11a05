#pragma once
// Test helper: the generated simulation model held standing in double support by a joint PD on
// the 10 motors (targets = the initial configuration of the facts file), run until it settles.
#include <Eigen/Core>
#include <cmath>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "tests/algorithms/cassie/cassie_mujoco_models.hpp"

namespace cassie_test {

struct StandingSim {
  const mjModel* m;
  mjData* d;
  int motor_dof[cassie::kNumMotors];
  double target[cassie::kNumMotors];
};

inline void standing_init(StandingSim* s) {
  s->m = model(Model::kSimulation);
  s->d = mj_makeData(s->m);
  const mjModel* m = s->m;
  mjData* d = s->d;
  mj_resetData(m, d);
  for (cassie::LegSide side : {cassie::LegSide::kLeft, cassie::LegSide::kRight}) {
    const cassie::SimLegConfiguration c = cassie::initial_configuration(side);
    auto set = [&](const char* name, double v) {
      d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, leg_name(side, name).c_str())]] = v;
    };
    set("hip-roll", c.hip_roll_rad);
    set("hip-yaw", c.hip_yaw_rad);
    set("hip-pitch", c.hip_pitch_rad);
    set("knee", c.knee_rad);
    set("shin", c.shin_rad);
    set("tarsus", c.tarsus_rad);
    set("heel-spring", c.heel_spring_rad);
    set("foot-crank", c.foot_crank_rad);
    set("plantar-rod", c.plantar_rod_rad);
    set("foot", c.foot_rad);
    const int a = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, leg_name(side, "achilles-rod").c_str())];
    d->qpos[a] = c.achilles.w;
    d->qpos[a + 1] = c.achilles.x;
    d->qpos[a + 2] = c.achilles.y;
    d->qpos[a + 3] = c.achilles.z;
  }
  for (int i = 0; i < cassie::kNumMotors; ++i) {
    const int jnt = m->actuator_trnid[2 * i];
    s->motor_dof[i] = m->jnt_dofadr[jnt];
    s->target[i] = d->qpos[m->jnt_qposadr[jnt]];
  }
  mj_forward(m, d);
}

// Joint PD on hip roll/yaw/pitch and knee; the foot motors regulate pelvis pitch (ankle strategy:
// a foot torque τ turns everything above the ankle by −τ about the foot axis), plus a weak PD to
// the initial foot angle; the hip-roll motors likewise regulate pelvis roll.
inline void standing_step(StandingSim* s) {
  const double kp[cassie::kNumMotorsPerLeg] = {2000, 2000, 1000, 1000, 20};
  const double kd[cassie::kNumMotorsPerLeg] = {40, 40, 20, 20, 1};
  const double kp_pitch = 300.0, kd_pitch = 30.0;
  const mjModel* m = s->m;
  mjData* d = s->d;
  const double pitch = 2.0 * d->qpos[5] * (d->qpos[3] >= 0 ? 1.0 : -1.0);  // small-angle pitch about y
  const double pitch_rate = d->qvel[4];
  const double roll = 2.0 * d->qpos[4] * (d->qpos[3] >= 0 ? 1.0 : -1.0);
  const double roll_rate = d->qvel[3];
  const double kp_roll = 1500.0, kd_roll = 150.0;
  for (int i = 0; i < cassie::kNumMotors; ++i) {
    const int k = i % cassie::kNumMotorsPerLeg;
    const int jnt = m->actuator_trnid[2 * i];
    const double q = d->qpos[m->jnt_qposadr[jnt]];
    const double qd = d->qvel[s->motor_dof[i]];
    double torque = kp[k] * (s->target[i] - q) - kd[k] * qd;
    if (k == cassie::kNumMotorsPerLeg - 1) {
      const double axis_y = d->xaxis[3 * jnt + 1];  // foot joint axis, world y component
      torque += (kp_pitch * pitch + kd_pitch * pitch_rate) / axis_y;
    }
    if (k == 3) {
      // Pelvis roll: differential leg length through the knees (side_sign +1 left, −1 right).
      const double side_sign = i < cassie::kNumMotorsPerLeg ? 1.0 : -1.0;
      torque -= side_sign * (kp_roll * roll + kd_roll * roll_rate);
    }
    d->ctrl[i] = torque / m->actuator_gear[6 * i];
  }
  mj_step(m, d);
}

inline void standing_free(StandingSim* s) { mj_deleteData(s->d); }

// Sum of contact forces on a geom, world frame, acting ON the geom's body [N].
inline Eigen::Vector3d contact_force_on_geom_W(const mjModel* m, mjData* d, int geom) {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.geom1 != geom && c.geom2 != geom) continue;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    // Frame rows: normal (geom1 → geom2), tangent 1, tangent 2; the force acts on geom2.
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) w[k] += f[r] * c.frame[3 * r + k];
    }
    total += c.geom2 == geom ? w : Eigen::Vector3d(-w);
  }
  return total;
}

}  // namespace cassie_test
