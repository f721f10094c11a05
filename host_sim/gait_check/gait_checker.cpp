// Independent checker of a baked gait: see gait_checker.hpp for what is integrated and checked.
#include "host_sim/gait_check/gait_checker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace host_sim {

// One instantiation of the checker per model, each in a file of its own (gait_checker_impl.hpp).
GaitCheckReport check_full_model_gait(const gaits::GaitTable& table, const GaitCheckConfig& config,
                                      const gaits::GaitTable* next);
GaitCheckReport check_simple_model_gait(const gaits::GaitTable& table, const GaitCheckConfig& config,
                                        const gaits::GaitTable* next);

const char* to_string(GaitCheckStatus status) {
  switch (status) {
    case GaitCheckStatus::kOk: return "ok";
    case GaitCheckStatus::kBadTable: return "bad table";
    case GaitCheckStatus::kModelFailed: return "model failed";
    case GaitCheckStatus::kDynamicsFailed: return "dynamics failed";
    case GaitCheckStatus::kOutputsSingular: return "outputs singular";
  }
  return "?";
}

const GaitCheckItem* GaitCheckReport::find(const std::string& name) const {
  for (const GaitCheckItem& it : items) {
    if (it.name == name) return &it;
  }
  return nullptr;
}

// R = Rz(ψ) Ry(θ) Rx(φ) is the product of three half-angle quaternions qz ⊗ qy ⊗ qx.
void euler_zyx_to_quaternion(double roll, double pitch, double yaw, double quat_wxyz[4]) {
  const double cr = std::cos(0.5 * roll), sr = std::sin(0.5 * roll);
  const double cp = std::cos(0.5 * pitch), sp = std::sin(0.5 * pitch);
  const double cy = std::cos(0.5 * yaw), sy = std::sin(0.5 * yaw);
  quat_wxyz[0] = cy * cp * cr + sy * sp * sr;
  quat_wxyz[1] = cy * cp * sr - sy * sp * cr;
  quat_wxyz[2] = cy * sp * cr + sy * cp * sr;
  quat_wxyz[3] = sy * cp * cr - cy * sp * sr;
}

// From the rotation matrix of the quaternion: R20 = −sin θ, R21/R22 = tan φ, R10/R00 = tan ψ.
void quaternion_to_euler_zyx(const double quat_wxyz[4], double rpy[3]) {
  const double w = quat_wxyz[0], x = quat_wxyz[1], y = quat_wxyz[2], z = quat_wxyz[3];
  const double n2 = w * w + x * x + y * y + z * z;
  const double s = n2 > 0.0 ? 2.0 / n2 : 0.0;
  const double r00 = 1.0 - s * (y * y + z * z), r10 = s * (x * y + w * z), r20 = s * (x * z - w * y);
  const double r21 = s * (y * z + w * x), r22 = 1.0 - s * (x * x + y * y);
  rpy[0] = std::atan2(r21, r22);
  rpy[1] = std::asin(std::clamp(-r20, -1.0, 1.0));
  rpy[2] = std::atan2(r10, r00);
}

void relabel_coordinates(const double* in, double* out, int nv) {
  const int joints = (nv - 6) / 2;
  for (int i = 0; i < 6; ++i) out[i] = (i == 1 || i == 3 || i == 5) ? -in[i] : in[i];
  for (int s = 0; s < 2; ++s) {
    for (int j = 0; j < joints; ++j) {
      const double src = in[6 + (1 - s) * joints + j];
      out[6 + s * joints + j] = (j == 0 || j == 1) ? -src : src;  // hip roll, hip yaw
    }
  }
}


GaitCheckReport check_gait(const gaits::GaitTable& table, const GaitCheckConfig& config, const gaits::GaitTable* next) {
  GaitCheckReport report;
  if (table.model == gaits::GaitModel::kFull) {
    report = check_full_model_gait(table, config, next);
  } else if (table.model == gaits::GaitModel::kSimple) {
    report = check_simple_model_gait(table, config, next);
  } else {
    report.status = GaitCheckStatus::kBadTable;
  }
  report.pass = report.status == GaitCheckStatus::kOk && !report.items.empty();
  for (const GaitCheckItem& it : report.items) report.pass = report.pass && it.pass();
  return report;
}

const gaits::GaitTable* next_step_plan(const gaits::GaitLibraryPlans& plans, const gaits::GaitTable& table) {
  if (table.vy_mps == 0.0) return &table;
  for (int i = 0; i < plans.num_tables; ++i) {
    const gaits::GaitTable* t = plans.tables[i];
    if (t->model == table.model && t->vx_mps == table.vx_mps && t->vy_mps == -table.vy_mps) return t;
  }
  return nullptr;
}

void print_gait_check_report(const GaitCheckReport& report, std::FILE* out) {
  if (out == nullptr) out = stdout;
  std::fprintf(out, "gait check %s: %s (status %s", report.table_name.c_str(), report.pass ? "PASS" : "FAIL",
               to_string(report.status));
  if (report.status != GaitCheckStatus::kOk) std::fprintf(out, " at t = %.4f s", report.failure_time_s);
  std::fprintf(out, "), %d RK4 steps (DS %.3g ms, SS %.3g ms)\n", report.steps, 1e3 * report.ds_step_s,
               1e3 * report.ss_step_s);
  std::fprintf(out, "  %-4s %-12s %-34s %13s %3s %11s %11s %8s  %-22s %s\n", "", "group", "check", "worst", "", "bound",
               "margin", "t [s]", "where", "unit");
  for (const GaitCheckItem& it : report.items) {
    const char* mark = it.informational ? "    " : (it.pass() ? "ok  " : "FAIL");
    std::fprintf(out, "  %s %-12s %-34s %13.6g %3s %11.6g %11.4g %8.4f  %-22s %s\n", mark, it.group.c_str(),
                 it.name.c_str(), it.value, it.upper ? "<=" : ">=", it.bound, it.margin(), it.t_s, it.where.c_str(),
                 it.unit.c_str());
  }
}

}  // namespace host_sim
