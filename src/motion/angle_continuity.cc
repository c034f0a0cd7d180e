#include "motion/angle_continuity.h"

#include <algorithm>
#include <cmath>

namespace odori {
namespace {

constexpr double kTurn = 2.0 * M_PI;
constexpr double kCostTie = 1e-9;  // [rad] summed excess below which two branches tie

}  // namespace

double WrapToPi(double angle) {
  double wrapped = std::remainder(angle, kTurn);  // in [-pi, pi]
  if (wrapped <= -M_PI) wrapped += kTurn;
  return wrapped;
}

double SmoothStep(double x) {
  const double s = std::clamp(x, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

void Unwrap(std::vector<double>* angle) {
  for (size_t k = 1; k < angle->size(); ++k) {
    (*angle)[k] = (*angle)[k - 1] + WrapToPi((*angle)[k] - (*angle)[k - 1]);
  }
}

double RangeExcess(double angle, const AngleRange& range) {
  return std::max({0.0, range.lower - angle, angle - range.upper});
}

void HoldWhereIllDefined(const std::vector<double>& weight, const AngleRange& range,
                         const CoaxialJoint* coaxial, const std::vector<double>* guide,
                         std::vector<double>* angle) {
  const int n = static_cast<int>(angle->size());
  if (n == 0) return;
  const std::vector<double> raw = *angle;
  std::vector<double>& out = *angle;
  const bool choose_branch = range.bounded() || (coaxial != nullptr && coaxial->range.bounded());
  // the held value: a base plus w times sin(raw - base), periodic in the raw
  // angle, so a raw angle that whirls near the singularity moves it by at
  // most w [rad]
  auto blend = [&](int i, double base) { return base + weight[i] * std::sin(raw[i] - base); };
  // the guide lifted continuously over frames [from, to] (either order),
  // into path[]; false (path zero) where some frame lacks a guide value
  std::vector<double> path(n, 0.0);
  auto lift_guide = [&](int from, int to) {
    const int step = to >= from ? 1 : -1;
    bool known = guide != nullptr;
    for (int i = from; known && i != to + step; i += step) known = std::isfinite((*guide)[i]);
    for (int i = from; i != to + step; i += step) {
      path[i] =
          !known ? 0.0 : (i == from ? (*guide)[i] : path[i - step] + WrapToPi((*guide)[i] - path[i - step]));
    }
    return known;
  };

  // runs at the start: held at the first well-defined value (0 if none is),
  // along the guide
  int first = 0;
  while (first < n && weight[first] < 1.0) ++first;
  if (first == n) {
    lift_guide(n - 1, 0);
    for (int i = 0; i < n; ++i) out[i] = blend(i, path[i] - path[n - 1]);
    return;
  }
  out[first] = raw[first];
  lift_guide(first, 0);
  for (int i = 0; i < first; ++i) out[i] = blend(i, raw[first] + path[i] - path[first]);
  // the coaxial joint's angle for the held values so far, lifted continuously
  // from the first frame as its series will be
  double coaxial_lifted = 0.0;
  auto follow_coaxial = [&](int from, int to) {
    if (!coaxial) return;
    for (int i = from; i <= to; ++i) {
      const double value = coaxial->angle(i, out[i]);
      coaxial_lifted = i == 0 ? WrapToPi(value) : coaxial_lifted + WrapToPi(value - coaxial_lifted);
    }
  };
  follow_coaxial(0, first);

  int k = first + 1;
  while (k < n) {
    if (weight[k] >= 1.0) {
      out[k] = out[k - 1] + WrapToPi(raw[k] - out[k - 1]);
      follow_coaxial(k, k);
      ++k;
      continue;
    }
    // a run [begin, end) of frames where the angle is not fully defined
    const int begin = k;
    while (k < n && weight[k] < 1.0) ++k;
    const int end = k;
    const double left = out[begin - 1];
    if (end == n) {
      // a run at the end: held at the last well-defined value, along the guide
      lift_guide(begin - 1, n - 1);
      for (int i = begin; i < end; ++i) out[i] = blend(i, left + path[i] - path[begin - 1]);
      break;
    }
    // the base: the guide's path (or a constant) through L, corrected
    // linearly to end on T
    const bool guided = lift_guide(begin - 1, end);
    const double turned = path[end] - path[begin - 1];
    const double span = static_cast<double>(end - begin + 1);
    auto held = [&](int i, double target) {
      const double s = static_cast<double>(i - begin + 1) / span;
      return blend(i, left + path[i] - path[begin - 1] + s * (target - left - turned));
    };
    // the branch: T within pi of L plus the guide's turn, or a turn further
    // either way when unguided
    const double nearest = left + turned + WrapToPi(raw[end] - left - turned);
    double target = nearest;
    if (choose_branch && !guided) {
      int next_run = end;
      while (next_run < n && weight[next_run] >= 1.0) ++next_run;
      // both joints on the turns their continuous series have reached, so a
      // branch can also undo an earlier winding
      const AngleRange& near = range;
      const double coaxial_left = coaxial_lifted;
      const AngleRange coaxial_near = coaxial ? coaxial->range : AngleRange();
      double best_cost = std::numeric_limits<double>::infinity();
      for (double turns : {0.0, -1.0, 1.0}) {
        const double candidate = nearest + kTurn * turns;
        double cost = 0.0;
        double other = coaxial_left;
        auto add = [&](int i, double v) {
          cost += RangeExcess(v, near);
          if (coaxial) {
            other = other + WrapToPi(coaxial->angle(i, v) - other);
            cost += RangeExcess(other, coaxial_near);
          }
        };
        for (int i = begin; i < end; ++i) add(i, held(i, candidate));
        double after = candidate;
        for (int i = end; i < next_run; ++i) {
          if (i > end) after = after + WrapToPi(raw[i] - after);
          add(i, after);
        }
        if (cost < best_cost - kCostTie) {
          best_cost = cost;
          target = candidate;
        }
      }
    }
    for (int i = begin; i < end; ++i) out[i] = held(i, target);
    out[end] = target;
    follow_coaxial(begin, end);
    k = end + 1;
  }
}

void HoldWhereIllDefined(const std::vector<double>& weight, const AngleRange& range,
                         const CoaxialJoint* coaxial, std::vector<double>* angle) {
  HoldWhereIllDefined(weight, range, coaxial, nullptr, angle);
}

void HoldWhereIllDefined(const std::vector<double>& weight, std::vector<double>* angle) {
  HoldWhereIllDefined(weight, AngleRange(), nullptr, nullptr, angle);
}

int TurnOffsetIntoRange(const Eigen::Ref<const Eigen::VectorXd>& series, const AngleRange& range) {
  if (!range.bounded() || series.size() == 0) return 0;
  const int lowest = static_cast<int>(std::floor((range.lower - series.maxCoeff()) / kTurn));
  const int highest = static_cast<int>(std::ceil((range.upper - series.minCoeff()) / kTurn));
  int best = 0;
  double best_sum = std::numeric_limits<double>::infinity();
  int best_outside = std::numeric_limits<int>::max();
  for (int turns = lowest; turns <= highest; ++turns) {
    double sum = 0.0;
    int outside = 0;
    for (int i = 0; i < series.size(); ++i) {
      const double e = RangeExcess(series[i] + kTurn * turns, range);
      sum += e;
      outside += e > 0.0 ? 1 : 0;
    }
    // fewest samples outside, then least summed excess, then the smaller |k|
    const bool better =
        outside < best_outside ||
        (outside == best_outside &&
         (sum < best_sum - kCostTie || (sum <= best_sum + kCostTie && std::abs(turns) < std::abs(best))));
    if (better) {
      best = turns;
      best_sum = sum;
      best_outside = outside;
    }
  }
  return best;
}

int CountTurnSteps(const Eigen::Ref<const Eigen::VectorXd>& series) {
  int steps = 0;
  for (int i = 1; i < series.size(); ++i) steps += std::abs(series[i] - series[i - 1]) > M_PI ? 1 : 0;
  return steps;
}

}  // namespace odori
