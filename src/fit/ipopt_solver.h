// The interior-point fit (solver `ipopt`, DESIGN.md §4), private to fit/:
// the problem of fit/problem.h handed to IPOPT.
#pragma once

#include <vector>

#include "fit/problem_layout.h"
#include "fit/solver_io.h"

namespace odori::fit_internal {

// @pre as SolveAlm.
SolverOutput SolveIpopt(const SolverInput& input, const ProblemLayout& layout, std::vector<double> x0);

}  // namespace odori::fit_internal
