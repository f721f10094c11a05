#pragma once
// One call: build the NLP of a model, solve it with IPOPT, extract the gait (host-only).
#include <vector>

#include "gaits/optimizer/gait_problem.hpp"
#include "gaits/optimizer/ipopt_solver.hpp"

namespace gaits::opt {

// Solves the gait of `kind` at settings.vx_mps, settings.vy_mps from a cold start, or warm from
// `warm` (per step; null entries stay cold). Returns one solution per step of the orbit
// (GaitProblem): one at v_y = 0; two otherwise, step A (left stance at +v_y) and step B (the
// mirrored right-stance step, i.e. the left-stance step of −v_y). Every solution carries the
// solve's statistics and its own settings hash; its cost is its step's share of the objective
// (which is separable over the variables, so the shares add up to the solve's objective).
//
// Newton finish (Gauss-Newton Hessian): the Gauss-Newton step drops the constraints' curvature, so
// it converges linearly, and next to the optimum it crawls or stalls (measured: on the two-step
// orbit, simple model at v_y = 0.1 cold, the objective 25.38306 by iteration 80, the dual
// infeasibility then stuck near 0.1 until restoration failed at iteration 781; on the full model at
// v_y = 0 the objective final to 1e-9 by iteration 38 of 65, the rest spent on the dual error). So
// the solve stops at IPOPT's acceptable level (10 iterates feasible to constr_viol_tol with a
// relative objective change ≤ 1e-8) and finishes with the exact Hessian from that primal-dual
// point (warm_start_init_point): Newton's local convergence certifies the optimum (the full model:
// 51 + 4 iterations, 8.8 s, against 65 and 10.0 s). A solve that is optimal before the acceptable
// level needs no finish. The Gauss-Newton stage stops after at most 400 iterations either way.
std::vector<GaitSolution> solve_gait_steps(CassieModelKind kind, const GaitSettings& settings,
                                           const SolverOptions& options,
                                           const std::vector<const GaitSolution*>& warm = {});

// The one-step gait (settings.vy_mps must be 0), from a cold start or from `warm`.
GaitSolution solve_gait(CassieModelKind kind, const GaitSettings& settings, const SolverOptions& options,
                        const GaitSolution* warm = nullptr);

// The secant predictor of a continuation along a line of speeds (the library's warm start,
// docs/gaits.md): from the solutions a, b at two speeds, the point at the next speed,
// b + r (b − a) with r = (v − v_b) / (v_b − v_a), primal and dual (the bound multipliers kept ≥ 0).
// Both must have one layout (one model and grid); otherwise b itself.
GaitSolution secant_prediction(const GaitSolution& a, const GaitSolution& b, double r);

}  // namespace gaits::opt
