// GaitProblem for the simple model (the definitions: gait_problem_impl.hpp).
// GCC 12 reports a false -Wstringop-overflow ("writing 76 bytes into a region of size 0", 76 =
// sizeof(TapeScalar<8>)) in dynamics::achilles_row's `out.J.row(row) = …` once the tape is
// instantiated in a file of its own: the row is in range (Eigen's bounds assertion is live), the
// inlining differs. Host-only optimizer code, so the warning is off for this file alone.
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#include "gaits/optimizer/gait_problem_impl.hpp"

namespace gaits::opt {

template class GaitProblem<CassieModelKind::kSimple>;

}  // namespace gaits::opt
