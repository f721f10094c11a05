// gait_outputs (gaits/optimizer/gait_model.hpp): the outputs y^a of the gait NLP on the undeflected
// leg. The full model's outputs must not see its springs or its measured tarsus, and with the
// springs at zero and the tarsus at its rigid value θ_t = c − θ_k they must be the simple model's
// outputs — two rigid-body models built separately from the parameter table, compared number by
// number.
#include "gaits/optimizer/gait_model.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using gaits::opt::CassieModelKind;
using gaits::opt::GaitModel;
using Full = GaitModel<CassieModelKind::kFull>;
using Simple = GaitModel<CassieModelKind::kSimple>;

// A left-stance-like pose of the simple model (x, ẋ, ẍ) with its loop Γ_s held (θ_t = c − θ_k).
void simple_state(const Simple& gs, double* x, double* xd, double* xdd) {
  const double base[6] = {0.01, -0.02, 0.9, 0.02, 0.05, -0.03};
  const double base_rate[6] = {0.1, -0.05, 0.02, 0.3, -0.2, 0.1};
  const double base_acc[6] = {0.5, 0.2, -1.0, 1.0, 2.0, -0.5};
  for (int i = 0; i < 6; ++i) {
    x[i] = base[i];
    xd[i] = base_rate[i];
    xdd[i] = base_acc[i];
  }
  for (int side = 0; side < 2; ++side) {
    const double sgn = side == 0 ? 1.0 : -1.0;
    const double q[6] = {0.05 * sgn, 0.02 * sgn, 0.5 + 0.3 * side, -1.2 - 0.2 * side, 0.0, -1.5 + 0.1 * side};
    const double v[6] = {0.2, -0.1, 1.5, -2.0, 0.0, 0.7};
    const double a[6] = {3.0, 1.0, -5.0, 8.0, 0.0, -2.0};
    for (int j = 0; j < 6; ++j) {
      const int i = Simple::leg_index(side, j);
      x[i] = q[j];
      xd[i] = v[j];
      xdd[i] = a[j];
    }
    const int ik = Simple::leg_index(side, cassie::kSimpleKnee), it = Simple::leg_index(side, cassie::kSimpleTarsus);
    x[it] = gs.geometry.knee_plus_tarsus_rad[side] - x[ik];
    xd[it] = -xd[ik];
    xdd[it] = -xdd[ik];
  }
}

// The same pose in the full model with deflected springs and a tarsus away from its rigid value
// (as a loaded heel spring would turn it), all with their own rates and accelerations.
void full_state(const double* xs, const double* xsd, const double* xsdd, double* x, double* xd, double* xdd) {
  for (int i = 0; i < 6; ++i) {
    x[i] = xs[i];
    xd[i] = xsd[i];
    xdd[i] = xsdd[i];
  }
  for (int side = 0; side < 2; ++side) {
    for (int j = 0; j < cassie::kNumSimpleLegJoints; ++j) {
      const int i = Full::leg_index(side, cassie::kSimpleToFull[j]);
      x[i] = xs[Simple::leg_index(side, j)];
      xd[i] = xsd[Simple::leg_index(side, j)];
      xdd[i] = xsdd[Simple::leg_index(side, j)];
    }
    const int shin = Full::leg_index(side, cassie::kShin), heel = Full::leg_index(side, cassie::kHeelSpring);
    const int tarsus = Full::leg_index(side, cassie::kTarsus);
    x[shin] = -0.04;
    xd[shin] = 1.5;
    xdd[shin] = 40.0;
    x[heel] = 0.06;
    xd[heel] = -2.0;
    xdd[heel] = -60.0;
    x[tarsus] += 0.05;
    xd[tarsus] += 0.8;
    xdd[tarsus] += 25.0;
  }
}

template <bool kSingleSupport>
void check_outputs_agree() {
  static const Full gf;
  static const Simple gs;
  CHECK(gf.ok && gs.ok);
  double xs[Simple::kNv], xsd[Simple::kNv], xsdd[Simple::kNv];
  double xf[Full::kNv], xfd[Full::kNv], xfdd[Full::kNv];
  simple_state(gs, xs, xsd, xsdd);
  full_state(xs, xsd, xsdd, xf, xfd, xfdd);
  constexpr int n = kSingleSupport ? gaits::kSsOutputs : gaits::kDsOutputs;
  double ys[n], yds[n], ydds[n], yf[n], ydf[n], yddf[n];
  gaits::opt::gait_outputs<double, CassieModelKind::kSimple, kSingleSupport>(gs, xs, xsd, xsdd, ys, yds, ydds);
  gaits::opt::gait_outputs<double, CassieModelKind::kFull, kSingleSupport>(gf, xf, xfd, xfdd, yf, ydf, yddf);
  for (int o = 0; o < n; ++o) {
    DOUBLES_EQUAL(ys[o], yf[o], 1e-12);
    DOUBLES_EQUAL(yds[o], ydf[o], 1e-11);
    DOUBLES_EQUAL(ydds[o], yddf[o], 1e-9);
  }
  // Not vacuous: the pose is away from zero and moving.
  CHECK(std::fabs(ys[2]) > 0.5);
  CHECK(std::fabs(yds[0]) + std::fabs(yds[1]) + std::fabs(yds[2]) > 0.05);
}

}  // namespace

TEST_GROUP(GaitOutputs){};

TEST(GaitOutputs, SingleSupportOutputsOfTheFullModelAreTheSimpleModelsOnTheUndeflectedLeg) {
  check_outputs_agree<true>();
}

TEST(GaitOutputs, DoubleSupportOutputsOfTheFullModelAreTheSimpleModelsOnTheUndeflectedLeg) {
  check_outputs_agree<false>();
}
