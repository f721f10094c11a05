// The independent gait checker (host_sim/gait_check/gait_checker.hpp): its conventions against
// closed forms, its controller against the table's own node 0, and its ability to fail — copies of
// a baked table with a corrupted Bézier coefficient, a reduced friction coefficient, or scaled
// torque limits must each be flagged by the check that measures them.
#include <algorithm>
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <string>

#include "gaits/gait_library.hpp"
#include "gaits/gait_tables.hpp"
#include "host_sim/gait_check/gait_checker.hpp"

#include "CppUTest/TestHarness.h"

namespace {

const host_sim::GaitCheckItem& item(const host_sim::GaitCheckReport& r, const char* name) {
  const host_sim::GaitCheckItem* it = r.find(name);
  CHECK_TEXT(it != nullptr, name);
  return *it;
}

// One check of a table with the default configuration (recomputed per test: a cached report would
// outlive the test and count as a leak; the simple table takes ~0.1 s).
host_sim::GaitCheckReport baseline(const gaits::GaitTable& t) { return host_sim::check_gait(t, {}); }

std::string failing_items(const host_sim::GaitCheckReport& r) {
  std::string s = r.table_name + " (" + host_sim::to_string(r.status) + "):";
  for (const host_sim::GaitCheckItem& it : r.items) {
    if (!it.pass()) s += " [" + it.name + " " + std::to_string(it.value) + " vs " + std::to_string(it.bound) + "]";
  }
  return s;
}

}  // namespace

TEST_GROUP(GaitCheckerConventions){};

TEST(GaitCheckerConventions, EulerToQuaternionMatchesRzRyRxProduct) {
  const double angles[][3] = {{0.1, -0.2, 0.3}, {-0.7, 0.4, 2.5}, {0.0, 0.0, 0.0}, {1.2, -1.3, -3.0}};
  for (const auto& a : angles) {
    double quat[4];
    host_sim::euler_zyx_to_quaternion(a[0], a[1], a[2], quat);
    const Eigen::Matrix3d R_expected = (Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
                                        Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()))
                                           .toRotationMatrix();
    const Eigen::Matrix3d R = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).toRotationMatrix();
    CHECK((R - R_expected).cwiseAbs().maxCoeff() < 1e-14);
    double rpy[3];
    host_sim::quaternion_to_euler_zyx(quat, rpy);
    for (int i = 0; i < 3; ++i) DOUBLES_EQUAL(a[i], rpy[i], 1e-12);
  }
}

TEST(GaitCheckerConventions, RelabelSwapsLegsNegatesLateralCoordinatesAndIsAnInvolution) {
  for (int nv : {18, 22}) {
    const int joints = (nv - 6) / 2;
    double x[22], px[22], ppx[22];
    for (int i = 0; i < nv; ++i) x[i] = 0.1 * (i + 1) + 0.01 * i * i;
    host_sim::relabel_coordinates(x, px, nv);
    host_sim::relabel_coordinates(px, ppx, nv);
    for (int i = 0; i < nv; ++i) DOUBLES_EQUAL(x[i], ppx[i], 0.0);
    DOUBLES_EQUAL(x[0], px[0], 0.0);
    DOUBLES_EQUAL(-x[1], px[1], 0.0);
    DOUBLES_EQUAL(x[2], px[2], 0.0);
    DOUBLES_EQUAL(-x[3], px[3], 0.0);  // roll
    DOUBLES_EQUAL(x[4], px[4], 0.0);   // pitch
    DOUBLES_EQUAL(-x[5], px[5], 0.0);  // yaw
    DOUBLES_EQUAL(-x[6 + joints], px[6], 0.0);          // left hip roll ← −right hip roll
    DOUBLES_EQUAL(-x[6 + joints + 1], px[7], 0.0);      // left hip yaw ← −right hip yaw
    DOUBLES_EQUAL(x[6 + joints + 2], px[8], 0.0);       // hip pitch unchanged
    DOUBLES_EQUAL(x[6 + 3], px[6 + joints + 3], 0.0);   // right knee ← left knee
  }
  // The Euler relabelling is the mirror M R M, M = diag(1, −1, 1).
  double q[4], qm[4];
  host_sim::euler_zyx_to_quaternion(0.3, -0.2, 0.7, q);
  host_sim::euler_zyx_to_quaternion(-0.3, -0.2, -0.7, qm);
  const Eigen::Matrix3d M = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();
  const Eigen::Matrix3d R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
  const Eigen::Matrix3d Rm = Eigen::Quaterniond(qm[0], qm[1], qm[2], qm[3]).toRotationMatrix();
  CHECK((M * R * M - Rm).cwiseAbs().maxCoeff() < 1e-14);
}

TEST_GROUP(GaitChecker){};

// At node 0 the state is the table's own: the controller's (u, λ) must reproduce the table's
// torques and sole forces, which checks the outputs, the constrained dynamics and the torque
// selection against the optimizer's solution without sharing its code. Measured (build/host/gait-check,
// "node 0 ... vs table"): 6.9e-7 N m / 2.7e-6 N (simple), 3.2e-5 N m / 5.5e-5 N (full: the mild
// Baumgarte term acts on the table's loop residuals, ≤ its max violation 9e-8, through stiff rows). Bounds 1e-2 N m / 0.1 N.
TEST(GaitChecker, ControllerReproducesTheTableAtNodeZero) {
  for (const gaits::GaitTable* t : {&gaits::kGaitSteppingSimple, &gaits::kGaitSteppingFull}) {
    const host_sim::GaitCheckReport r = baseline(*t);
    CHECK_TEXT(item(r, "node 0 torque vs table").value < 1e-2, r.table_name.c_str());
    CHECK_TEXT(item(r, "node 0 sole force vs table").value < 1e-1, r.table_name.c_str());
  }
}

TEST(GaitChecker, ReportsABadTable) {
  auto t = std::make_unique<gaits::GaitTable>(gaits::kGaitSteppingSimple);
  t->num_coordinates = 20;
  const host_sim::GaitCheckReport r = host_sim::check_gait(*t, {});
  CHECK(r.status == host_sim::GaitCheckStatus::kBadTable);
  CHECK_FALSE(r.pass);
}

// The baked tables must pass (issue 6 acceptance). The simple table does (DS 16 intervals, the lift
// as the event f_z = 0, the output tube and the swing pitch band).
TEST(GaitChecker, PassesTheBakedSimpleTable) {
  const host_sim::GaitCheckReport r = baseline(gaits::kGaitSteppingSimple);
  CHECK_TEXT(r.pass, failing_items(r).c_str());
  // The lift event falls on the plan's: the optimizer's last DS node has the right f_z = 0.
  DOUBLES_EQUAL(gaits::kGaitSteppingSimple.ds_duration_s, r.lift_time_s, 1e-4);
  DOUBLES_EQUAL(0.0, item(r, "lift force (right f_z at lift)").value, 1e-3);
  // The plan stays on the Bézier it bakes at its own nodes: the NLP's output tube (2e-3), as
  // re-evaluated here with the checker's own outputs.
  CHECK(item(r, "plan output error at nodes").value <= 2e-3 + 1e-6);
}

// Tracking means the output error follows the commanded error dynamics ë + k_d ė + k_p e = 0 from
// its value at the domain's start (closed form, all damping cases, in the checker). Moving the
// SS start coefficient of p̄_com − p_stance x by 1 mm starts SS 1 mm off the Bézier: the start
// error is reported (informational) and the closed loop matches the closed form to integration
// accuracy, so "tracking SS" still passes; the plan checks carry the consequence.
TEST(GaitChecker, TrackingIsTheCommandedErrorDynamicsFromTheStartError) {
  auto t = std::make_unique<gaits::GaitTable>(gaits::kGaitSteppingSimple);
  t->alpha_ss[0][0] += 1e-3;
  const host_sim::GaitCheckReport r = host_sim::check_gait(*t, {});
  CHECK(r.status == host_sim::GaitCheckStatus::kOk);
  DOUBLES_EQUAL(1e-3, item(r, "output error at SS start").value, 5e-5);
  CHECK(item(r, "output error at SS start").where == "com-stance x");
  CHECK(item(r, "tracking SS").value < 1e-6);
  // The baseline's residual is at round-off.
  CHECK(item(baseline(gaits::kGaitSteppingSimple), "tracking SS").value < 1e-9);
}

// Every gait of the baked library (gaits/gait_library.hpp) passes too: the walking controller
// blends these. A lateral gait's periodicity is checked into the other step of its two-step orbit
// (the plan at (v_x, −v_y)), which must exist.
TEST(GaitChecker, PassesEveryBakedLibraryGait) {
  const gaits::GaitLibraryPlans& plans = gaits::kGaitLibraryPlans;
  CHECK(plans.num_tables > 0);
#if defined(__SANITIZE_ADDRESS__)
  // The sanitised build runs the checker's code on the grid's two corners (2.5 s a plan there, 30 s
  // for all twelve); the plain build checks every plan.
  const int stride = std::max(1, plans.num_tables - 1);
#else
  const int stride = 1;
#endif
  for (int i = 0; i < plans.num_tables; i += stride) {
    const gaits::GaitTable* next = host_sim::next_step_plan(plans, *plans.tables[i]);
    CHECK_TEXT(next != nullptr, plans.tables[i]->name);
    const host_sim::GaitCheckReport r = host_sim::check_gait(*plans.tables[i], {}, next);
    CHECK_TEXT(r.pass, failing_items(r).c_str());
  }
}

// A lateral gait is one step of a two-step orbit: closed into itself (the one-step periodicity,
// next = null) its impact state misses its own start by the lateral advance and the asymmetry of
// the two steps, so the periodicity checks fail; into the mirrored step they pass (above). Also
// the partner lookup: the plan at (v_x, −v_y), and the table itself at v_y = 0. (The closed-loop
// self-check runs on the first lateral plan only: 3 s each under ASan.) Both libraries' plans,
// whichever the build selects: the lateral entries are the simple library's today.
TEST(GaitChecker, ChecksALateralGaitIntoTheOtherStepOfItsOrbit) {
  int lateral = 0;
  for (const gaits::GaitLibraryPlans* library : {&gaits::kGaitLibraryFullPlans, &gaits::kGaitLibrarySimplePlans}) {
    const gaits::GaitLibraryPlans& plans = *library;
    for (int i = 0; i < plans.num_tables; ++i) {
      const gaits::GaitTable& t = *plans.tables[i];
      const gaits::GaitTable* next = host_sim::next_step_plan(plans, t);
      if (t.vy_mps == 0.0) {
        CHECK(next == &t);
        continue;
      }
      CHECK(next != nullptr && next != &t);
      DOUBLES_EQUAL(-t.vy_mps, next->vy_mps, 0.0);
      DOUBLES_EQUAL(t.vx_mps, next->vx_mps, 0.0);
      if (lateral++ > 0) continue;
      const host_sim::GaitCheckReport self = host_sim::check_gait(t, {});
      CHECK(self.status == host_sim::GaitCheckStatus::kOk);
      CHECK_TEXT(!self.pass, t.name);
      CHECK_TEXT(!item(self, "periodic base position").pass() || !item(self, "periodic base velocity").pass() ||
                     !item(self, "periodic joint angles").pass(),
                 t.name);
    }
  }
  UT_PRINT(StringFromFormat("%d lateral plans", lateral).asCharString());
  CHECK(lateral > 0);
}

// The full table (DS 32 / SS 20) passes with its swing springs held quasi-static (the NLP bounds
// their accelerations; without that the swing tarsus rate was 0.54 rad/s off the plan against
// 0.5: docs/gaits.md, findings 7 and 8). Its lift falls on the plan's too (the checker's DS law
// makes the right sole's f_z follow the plan's).
TEST(GaitChecker, PassesTheBakedFullTable) {
  const host_sim::GaitCheckReport r = baseline(gaits::kGaitSteppingFull);
  CHECK_TEXT(r.pass, failing_items(r).c_str());
  DOUBLES_EQUAL(gaits::kGaitSteppingFull.ds_duration_s, r.lift_time_s, 1e-4);
  DOUBLES_EQUAL(0.0, item(r, "lift force (right f_z at lift)").value, 1e-3);
  CHECK(item(r, "plan output error at nodes").value <= 2e-3 + 1e-6);
}

// The lift is the event f_z = 0 of the right sole: pitching the pelvis 0.02 rad further forward
// in DS (the interior Bézier coefficients, so DS still meets SS) unloads the right foot early;
// the checker lifts it there (f_z = 0 to the bisection's precision, never a pull on the ground)
// and reports how early (measured: 4.2 ms on the current table; with 0.01 rad 4.3 ms before issue
// 19's soft touchdowns, 6.8 ms before the simple model's pelvis-rate weight, and under 2.5 ms
// since): beyond the 2.5 ms tolerance, below the 9 ms a gross error would give.
TEST(GaitChecker, LiftsAtTheForceZeroCrossingAndReportsAnEarlyLift) {
  auto t = std::make_unique<gaits::GaitTable>(gaits::kGaitSteppingSimple);
  for (int c = 1; c + 1 < gaits::kBezierCoefficients; ++c) t->alpha_ds[5][c] += 0.02;
  const host_sim::GaitCheckReport r = host_sim::check_gait(*t, {});
  CHECK(r.status == host_sim::GaitCheckStatus::kOk);
  CHECK_FALSE(r.pass);
  const host_sim::GaitCheckItem& early = item(r, "lift before plan");
  CHECK_FALSE(early.pass());
  DOUBLES_EQUAL(t->ds_duration_s - r.lift_time_s, early.value, 1e-12);
  UT_PRINT(StringFromFormat("lift %.4g ms before the plan", 1e3 * early.value).asCharString());
  CHECK(early.value > host_sim::GaitCheckConfig{}.lift_early_tol_s && early.value < 9e-3);
  DOUBLES_EQUAL(0.0, item(r, "lift force (right f_z at lift)").value, 1e-3);
}

// Negative tests on the simple table (the one that integrates to the end). Each perturbation must
// make its own check fail and move its margin well past the baseline's.
TEST(GaitChecker, DetectsReducedFriction) {
  auto t = std::make_unique<gaits::GaitTable>(gaits::kGaitSteppingSimple);
  t->bounds.friction_mu = 0.05;
  const host_sim::GaitCheckReport r = host_sim::check_gait(*t, {});
  CHECK_FALSE(r.pass);
  const host_sim::GaitCheckItem& fy = item(r, "friction y");
  CHECK_FALSE(fy.pass());
  // The stance foot's lateral force in SS (~25 N at f_z ≈ 330 N, 0.6 would hold it) is what
  // μ = 0.05 cannot: the worst excess is in SS, on the stance foot, several newtons.
  CHECK(fy.t_s > t->ds_duration_s);
  CHECK(fy.where == "left foot");
  CHECK(fy.value > 5.0);
}

TEST(GaitChecker, DetectsTorqueLimits) {
  const host_sim::GaitCheckReport base = baseline(gaits::kGaitSteppingSimple);
  CHECK(item(base, "torque limit").pass());
  host_sim::GaitCheckConfig config;
  config.torque_limit_scale = 0.4;
  const host_sim::GaitCheckReport r = host_sim::check_gait(gaits::kGaitSteppingSimple, config);
  CHECK_FALSE(r.pass);
  CHECK_FALSE(item(r, "torque limit").pass());
}

TEST(GaitChecker, DetectsACorruptedComHeightCoefficient) {
  const host_sim::GaitCheckReport base = baseline(gaits::kGaitSteppingSimple);
  CHECK(item(base, "plan base position").pass());
  auto t = std::make_unique<gaits::GaitTable>(gaits::kGaitSteppingSimple);
  t->alpha_ss[2][3] += 0.02;  // p̄_com − p_stance z, middle coefficient: +6 mm at mid SS
  const host_sim::GaitCheckReport r = host_sim::check_gait(*t, {});
  CHECK_FALSE(r.pass);
  const host_sim::GaitCheckItem& pos = item(r, "plan base position");
  CHECK_FALSE(pos.pass());
  CHECK(pos.where == "base z");
}

TEST(GaitChecker, DetectsACorruptedSwingHeightCoefficient) {
  // Lower p̄_com − p_swing z's middle coefficient so that the swing sole rises 5 mm beyond the
  // baseline's margin to the height bound: at mid-SS the coefficient weighs b_{3,6}(½) = 20/64.
  const double base_margin = item(baseline(gaits::kGaitSteppingSimple), "swing height max").margin();
  CHECK(base_margin > 0.0);
  auto t = std::make_unique<gaits::GaitTable>(gaits::kGaitSteppingSimple);
  t->alpha_ss[6][3] -= (base_margin + 0.005) / (20.0 / 64.0);
  const host_sim::GaitCheckReport r = host_sim::check_gait(*t, {});
  CHECK_FALSE(r.pass);
  const host_sim::GaitCheckItem& h = item(r, "swing height max");
  CHECK_FALSE(h.pass());
  CHECK(h.margin() < base_margin - 3e-3);
}
