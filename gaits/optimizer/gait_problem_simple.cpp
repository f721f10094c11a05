// GaitProblem for the simple model (the definitions: gait_problem_impl.hpp).
// GCC 12 reports a false -Wstringop-overflow ("writing N bytes into a region of size 0") in
// dynamics::achilles_row's writes to the constraint rows when instantiated with TapeScalar in a
// file of its own: the row is in range (Eigen's bounds assertion is live), the inlining differs.
// Host-only optimizer code, so the warning is off for this file alone.
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#include "gaits/optimizer/gait_problem_impl.hpp"

namespace gaits::opt {

template class GaitProblem<CassieModelKind::kSimple>;

}  // namespace gaits::opt
