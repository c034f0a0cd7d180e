// Refine: hierarchical refinement (thesis ch. 5.3-5.6). Where the fit misses
// the motion (error detector, eq. 5.23) or the motion swings faster than the
// knot period can follow (density detector, ch. 5.4), subdivide the spline
// exactly (mask 1/8{1,4,6,4,1}, eq. 5.27) and re-optimize only there.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fit/detectors.h"
#include "fit/fit.h"
#include "fit/violation.h"

namespace odori {

struct RefineOptions {
  int levels = 2;                      // refine.levels; 0 = off
  double error_threshold_rad = 0.035;  // refine.error_threshold_rad, thErr of (5.23)
  bool density = true;                 // refine.density: run the density detector
  int min_window_control_points = 6;   // refine.min_window_control_points (thesis 5.6)
  // refine.refit_solver: who re-fits the windows of an alm or ipopt fit.
  //  kAuto: the winner for the case (RefitSolverFor): the fit's own solver.
  //    With the collision limit too: since IPOPT's refits end there
  //    (ipopt_solver.cc RowTolerance, ipopt_stall.h), the salsa lead at
  //    every default limit refines to RMS 0.0986 rad with torque optimized,
  //    against 0.1115 by alm + blend (360 s against 183 s; odori run
  //    --no-render, 2026-12-21): a squared error 28% higher is no winner at 2x.
  //  kAlm: alm without torque, blended back (its torque refits did not
  //    converge at T/4), after either fit.
  //  kIpopt: ipopt with torque optimized, after either fit (lower RMS,
  //    0.1122 against 0.1141 rad on the lead at velocity 0.8, torque 1.0,
  //    bench/solver_bench BM_Refine: 11.2 s against 13.1 s on 2026-12-25,
  //    21.8 s against 22.5 s on 2026-12-21 after a refit's split rows, 56 s
  //    against 19 s before them).
  enum class RefitSolver { kAuto, kAlm, kIpopt };
  RefitSolver refit_solver = RefitSolver::kAuto;
  // refine.refit_iterations: IPOPT iterations an ipopt refit may take, over
  // all its passes (FitStart::ipopt_iterations). A refit starts at a spline
  // that meets every limit, and what IPOPT gains late is small and dear: on
  // the Bandai dance at every default limit (20 s) the level-2 refit's first
  // pass found its best feasible objective 5628.62 at iteration 443 and
  // 5628.17 (8e-5 lower) at 1173, ran on to 1657 iterations (706 s), and the
  // run did not finish in 47 min. What a refit stopped by it breaks is
  // blended back, as an alm refit's torque is. At 600 the salsa lead's
  // level-2 refit (velocity 0.8, torque 1.0; bench/solver_bench BM_Refine)
  // stopped in its first pass (747 of its 1,036 iterations) and the blend
  // ended 1.8% higher in objective (575.38 against 565.28); at 1000 only
  // its last pass (39 iterations, 28 torque samples joined) is cut short.
  int refit_iterations = 1000;
  // refine.keep_performed_level: where the finest level's spline fails its
  // replay, the run keeps the finest level (or the level-0 fit) HRP-2
  // performs. Read by the pipeline (experiment/performed_level.h), not by
  // Refine; false for experiments that ask whether the finest is performed
  // (the thesis's hierarchical replays, fig. 6.4).
  bool keep_performed_level = true;
};

struct RefineWindow {
  std::string joint;
  double start_s = 0.0;
  double end_s = 0.0;
  int free_control_points = 0;
  std::string cause;  // "error", "density" or "error+density"
  // the freed control points of the refined spline, inclusive (start_s/end_s
  // are their support, clamped to the spline: t0 + (first-3)T .. t0 + (last+1)T)
  int first_control_point = 0;
  int last_control_point = -1;
};

struct RefineLevel {
  int level = 0;                 // 1, 2, ...
  double knot_period_s = 0.0;    // after subdivision
  std::vector<RefineWindow> windows;
  int free_control_points = 0;   // summed over windows
  double rms_error_before_rad = 0.0, max_error_before_rad = 0.0;
  double rms_error_after_rad = 0.0, max_error_after_rad = 0.0;
  double time_s = 0.0;           // wall time of this level
  // false when the re-optimized spline was rejected (a limit the level-start
  // spline met was broken, the blend kept none of it, or the RMS error rose)
  // and the level kept the subdivided spline unchanged; `note` says why, or,
  // for a kept level, how the re-fit was blended back; and, for either, when
  // the refit stopped at refine.refit_iterations.
  bool accepted = true;
  std::string note;
};

struct RefineResult {
  FitResult fit;                    // at the finest period, certificate recomputed
  std::vector<RefineLevel> levels;  // one per level run (may stop early: nothing flagged)
  // the fit after each level run (level_fits.back() is `fit`), for a caller
  // that steps back to a coarser one (the pipeline, when HRP-2 does not
  // perform the finest: experiment/performed_level.h)
  std::vector<FitResult> level_fits;
};

// A limit lost from `before` to `after` (certificates of the same joints):
// one that held and is broken, or one that did not hold and peaks higher
// (`was`: its ratio, or for a pair its min distance, in `before`). A pair
// absent from `before` was farther than the certificate's query radius, so
// it held. Refinement keeps a refit, or a blend piece, only where none is.
struct LostLimit {
  std::string subject;         // the joint, or the pair "A|B"
  LimitKind kind = LimitKind::kAngle;  // a joint's kAngle .. kTorque, or a pair's kCollision
  double value = 0.0;          // ratio to the limit, or the pair's min distance [m]
  double time_s = 0.0;         // where
  std::optional<double> was;
};

std::vector<LostLimit> LostLimits(const Certificate& before, const Certificate& after);

// For a level's note: "RARM_JOINT0 torque 1.02x limit at t=3.2 s (was
// 1.01x); self-collision A|B 0.009 m at t=1.9 s", "; "-separated.
std::string LostLimitsText(const std::vector<LostLimit>& lost);

// Refines `base` (the level-0 fit of `reference`). Every limit of `options`
// is enforced on every span the freed control points touch: angle, velocity,
// acceleration and (ipopt re-fits) torque in the re-fit; what a re-fit left
// over (torque of an alm re-fit, a kinematic peak a hair over) by
// BlendPieces towards the re-fit.
//
// Level L = 1 .. refine.levels: flag intervals (error detector on the current
// spline, plus density intervals of level >= L from the raw reference at the
// base knot period), subdivide the current spline exactly (T -> T/2), free the
// control points whose support covers a flagged interval (RefineWindows), and
// re-fit with FitTrajectory(..., &start) by RefineOptions::refit_solver; an
// alm re-fit leaves the torque limit out. A re-fit that
// breaks a limit the previous spline met, or peaks
// higher on one it did not, is blended back by BlendPieces. Stops early when
// nothing is flagged. A level whose result still breaks one, keeps none of
// the re-fit, or raises the RMS error is rejected (the subdivided spline, the
// same curve, is kept), so refinement never loses a certified limit and
// never raises the RMS error.
// solver `none` is returned unrefined.
// @throws std::invalid_argument for refine.levels < 0, error_threshold_rad <= 0,
// min_window_control_points < 1 or refit_iterations < 1, naming the config key.
RefineResult Refine(const JointTrajectory& reference, const HandTargets* hands, const RobotModel& robot,
                    InverseDynamics& dynamics, const FitOptions& options, const RefineOptions& refine,
                    const FitResult& base);

// The solver that re-fits the windows of a fit by `options` under
// refine.refit_solver `refit` (RefineOptions::RefitSolver says why): alm or
// ipopt for an alm or ipopt fit, the fit's own solver otherwise (thesis keeps
// its projection, none is not refined).
SolverKind RefitSolverFor(const FitOptions& options, RefineOptions::RefitSolver refit);

// Windows of free control points on the refined spline `fine` (period T',
// m' control points) for flagged intervals: control point i is freed when its
// support [t0 + (i-3)T', t0 + (i+1)T'] overlaps a flagged interval of its
// joint (spans floor((a-t0)/T') .. floor((b-t0)/T'), their points k .. k+3).
// Each window is widened symmetrically to at least min_window_control_points
// (thesis 5.6), to the whole tied group when it reaches one of the first or
// last three control points, and overlapping or adjacent windows of a joint
// merge. Windows are ordered by joint (as in `fine`), then by time.
std::vector<RefineWindow> MapWindows(const std::vector<JointInterval>& errors,
                                     const std::vector<JointInterval>& density, const CubicSpline& fine,
                                     int min_window_control_points);

// Blends `refit` into `base` (same knot period and layout) piece by piece:
// each window is split into pieces of at least `min_piece_points` control
// points (and at least a tied group of three, so none is split), and each
// piece, in order, takes a step alpha in [0, 1] (1, else bisection to
// 2^-12) from base towards refit such that the spans its control points
// touch keep every limit they met and peak no higher on those they did not,
// certified on those spans (from one on the 200 Hz grid) with every joint
// and the other pieces as they stand. Up to three passes: a later one tries
// to lengthen the steps of the pieces held back, from where they are. Angle, velocity and acceleration are
// convex in the control points, so for them the step is the largest one;
// torque is not, and the bisection finds a feasible step. `steps` gets each
// piece's alpha. Control points outside the windows are base's, bit for bit.
CubicSpline BlendPieces(const CubicSpline& base, const CubicSpline& refit, const std::vector<RefineWindow>& windows,
                        int min_piece_points, const RobotModel& robot, InverseDynamics& dynamics,
                        const LimitOptions& limits, double rate_hz, std::vector<double>* steps);

}  // namespace odori
