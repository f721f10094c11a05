// Explicit instantiation for the estimator's size (error state [R, p, v, b_a, b_ω, c_L, c_R] of
// issue 5: 21 variables, bounds only): compiles the solver header with the firmware flags, for the
// host libraries and for the target, so a firmware-rule violation in it fails the build here.
#include "algorithms/qp/qp_dual_active_set.hpp"

namespace qp {

template QpStatus solve_qp<21, 0>(const QpProblem<21, 0>&, const QpConfig&,
                                  const QpActiveSet<21, 0>*, QpWorkspace<21, 0>&,
                                  QpSolution<21, 0>&);

}  // namespace qp
