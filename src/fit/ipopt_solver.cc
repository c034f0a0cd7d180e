#include "fit/ipopt_solver.h"

#include <stdexcept>

namespace odori::fit_internal {

// PLACEHOLDER while the IPOPT solver is being written (issue 14).
SolverOutput SolveIpopt(const SolverInput&, const ProblemLayout&, std::vector<double>) {
  throw std::logic_error("fit.solver ipopt: not built yet");
}

}  // namespace odori::fit_internal
