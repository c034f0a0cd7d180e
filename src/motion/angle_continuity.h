// Continuity of joint-angle series (period 2 pi): unwrapping, holding an
// angle continuous where it is ill-defined, and the one whole-turn offset
// that brings a series into a joint's range. The policy that keeps every
// retargeted joint free of 2 pi jumps (issue #3):
//  (a) every series is continuous: each sample within pi of the previous one,
//      never a whole-turn step (Unwrap, and HoldWhereIllDefined's output);
//  (b) where an angle is ill-defined (a singularity of the arm's IK, see
//      motion/arm_ik.h) it follows a guide if one is known, else its value
//      is free, so the held path chooses the branch (the whole turn it ends
//      on) that keeps it, and the joint that takes up the difference,
//      closest to the range;
//  (c) the whole series is then shifted by the ONE multiple of 2 pi that
//      minimises its range excess (TurnOffsetIntoRange: fewest samples
//      outside, then least summed excess).
// Winding that remains (the human really circles, e.g. an arm windmilling
// about the shoulder's pitch axis) stays continuous and shows as range excess.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace odori {

// Wraps an angle into (-pi, pi].
double WrapToPi(double angle);

// smoothstep(clamp(x, 0, 1)) = s^2 (3 - 2 s).
double SmoothStep(double x);

// Removes 2 pi jumps: each sample is moved by a multiple of 2 pi to within pi
// of the previous one.
void Unwrap(std::vector<double>* angle);

// A joint's range [rad]; the default is unlimited.
struct AngleRange {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool bounded() const { return std::isfinite(lower) && std::isfinite(upper); }
};

// How far `angle` lies outside [range.lower, range.upper], 0 inside [rad].
double RangeExcess(double angle, const AngleRange& range);

// The joint that is coaxial with a held one at its singularity and so takes
// up whatever turn the held angle does not make (see SolveArmIk): its raw
// angle (any multiple of 2 pi) in frame `frame` when the held angle there is
// `held` [rad], and its range.
struct CoaxialJoint {
  std::function<double(int frame, double held)> angle;
  AngleRange range;
};

// The hold-continuous step on one angle series. Input: raw angles (any
// multiple of 2 pi) and per-frame weights in [0, 1], 1 = well-defined. The
// output is continuous (unwrapped) over the whole series. In each run of
// frames with weight < 1 between the well-defined values L (frame before)
// and T (frame after), with s the fraction of the run (0 at L, 1 at T):
//   c = L + s (T - L),   angle = c + w sin(raw - c),
// i.e. the chord from L to T pulled toward the raw angle by w: the chord
// where w = 0, near the raw angle where w is near 1 and the two agree, and
// continuous whatever the raw angle does (sin is periodic, so a raw angle
// whirling at the singularity moves the held one by at most w rad). T is
// the value after the run modulo 2 pi; the branch (T within pi of L, or one
// turn further either way) is the one whose held run and following
// well-defined stretch have the least summed RangeExcess, plus, with a
// `coaxial` joint, its excess: its angle for the held values lifted
// continuously from the first frame, as its own series will be. Both
// ranges are taken as they are (not modulo 2 pi), so a branch also undoes
// an earlier winding when it can. Ties keep the shortest path.
// With a `guide` (per frame, any multiple of 2 pi, NaN where unknown) known
// over a run and the frames around it, the chord follows the guide instead:
//   c = L + (G - G_L) + s (T - L - (G_T - G_L)),
// G the guide lifted continuously and T within pi of L + G_T - G_L (no
// branch choice: the guide says which way round). Runs at the ends are held
// alike at the nearest well-defined value (at 0 if none is), along the
// guide where it is known.
// @pre weight.size() == angle->size() (== guide->size()).
void HoldWhereIllDefined(const std::vector<double>& weight, const AngleRange& range,
                         const CoaxialJoint* coaxial, const std::vector<double>* guide,
                         std::vector<double>* angle);

// The same without a guide.
void HoldWhereIllDefined(const std::vector<double>& weight, const AngleRange& range,
                         const CoaxialJoint* coaxial, std::vector<double>* angle);

// The same with an unlimited range and no coaxial joint: every run takes
// the shortest path.
void HoldWhereIllDefined(const std::vector<double>& weight, std::vector<double>* angle);

// The multiple k of 2 pi that brings series + 2 pi k into the range for the
// most samples (the share outside is what a fit clamped to the range cannot
// follow), ties broken by the least summed excess, then the smaller |k|; 0
// for an unlimited range or an empty series.
int TurnOffsetIntoRange(const Eigen::Ref<const Eigen::VectorXd>& series, const AngleRange& range);

// Number of sample-to-sample steps larger than pi (0 for a continuous series).
int CountTurnSteps(const Eigen::Ref<const Eigen::VectorXd>& series);

}  // namespace odori
