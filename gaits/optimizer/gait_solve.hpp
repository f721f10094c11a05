#pragma once
// One call: build the NLP of a model, solve it with IPOPT, extract the gait (host-only).
#include "gaits/optimizer/gait_problem.hpp"
#include "gaits/optimizer/ipopt_solver.hpp"

namespace gaits::opt {

// Solves the stepping-in-place gait of `kind` from a cold start (or from `warm` if given and of
// the same size). The solution carries the solver statistics and the settings hash.
GaitSolution solve_gait(CassieModelKind kind, const GaitSettings& settings, const SolverOptions& options,
                        const GaitSolution* warm = nullptr);

}  // namespace gaits::opt
