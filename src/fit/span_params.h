// SpanParams: the Ceres parameter blocks of one span over some joints, and
// ParallelFor, the deterministic two-thread loop; shared by the constraint
// families of the augmented Lagrangian fit, private to fit/.
#pragma once

#include <algorithm>
#include <array>
#include <thread>
#include <vector>

#include "fit/problem_layout.h"

namespace odori::fit_internal {

// The parameter blocks of one span over some joints: unknowns in layout
// order, and for each joint and control point either its block or its
// fixed value.
struct SpanParams {
  std::vector<int> joints;
  std::vector<int> vars;
  std::vector<std::array<int, 4>> slot;      // index into vars, -1 = fixed
  std::vector<std::array<double, 4>> fixed;  // value where slot == -1
};

inline SpanParams MakeSpanParams(const ProblemLayout& layout, const std::vector<int>& joints, int span,
                          bool only_with_vars) {
  SpanParams sp;
  for (int j : joints) {
    std::array<int, 4> s{};
    std::array<double, 4> f{};
    bool any = false;
    for (int c = 0; c < 4; ++c) {
      const int v = layout.var(span + c, j);
      f[c] = layout.start.control_points()(span + c, j);
      s[c] = -1;
      if (v < 0) continue;
      any = true;
      auto it = std::find(sp.vars.begin(), sp.vars.end(), v);
      if (it == sp.vars.end()) {
        sp.vars.push_back(v);
        s[c] = static_cast<int>(sp.vars.size()) - 1;
      } else {
        s[c] = static_cast<int>(it - sp.vars.begin());
      }
    }
    if (only_with_vars && !any) continue;
    sp.joints.push_back(j);
    sp.slot.push_back(s);
    sp.fixed.push_back(f);
  }
  return sp;
}

// Control points of joint jj of a SpanParams from Ceres parameter blocks.
inline std::array<double, 4> PointsFrom(const SpanParams& sp, int jj, double const* const* parameters) {
  std::array<double, 4> p{};
  for (int c = 0; c < 4; ++c) p[c] = sp.slot[jj][c] >= 0 ? parameters[sp.slot[jj][c]][0] : sp.fixed[jj][c];
  return p;
}

// Runs f(thread, i) for i in [0, n) on `threads` threads, contiguous chunks
// (deterministic: every i writes only its own outputs).
template <typename F>
void ParallelFor(int n, int threads, const F& f) {
  threads = std::max(1, std::min(threads, n));
  if (threads == 1) {
    for (int i = 0; i < n; ++i) f(0, i);
    return;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    const int begin = static_cast<int>(static_cast<long long>(n) * t / threads);
    const int end = static_cast<int>(static_cast<long long>(n) * (t + 1) / threads);
    pool.emplace_back([&f, t, begin, end] {
      for (int i = begin; i < end; ++i) f(t, i);
    });
  }
  for (std::thread& th : pool) th.join();
}

}  // namespace odori::fit_internal
