// FrameSchedule: which instant each video frame shows and which control
// samples it interpolates, including the second held after a servo stop.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace odori {

inline constexpr double kHoldAfterStopS = 1.0;    // video continues this long after a stop [s]
inline constexpr double kFrameTimeSlackS = 1e-9;  // a frame exactly at the end is kept [s]

struct FrameSample {
  double time_s = 0.0;      // t0 + k / fps [s]
  int sample = 0;           // control sample at or before time_s (clamped to the data)
  int next = 0;             // the sample after it (== sample at the end)
  double weight = 0.0;      // pose = (1 - weight) * row(sample) + weight * row(next)
  bool after_stop = false;  // time_s >= the servo stop time
};

struct FrameSchedule {
  double end_time_s = 0.0;  // last instant shown [s]
  std::vector<FrameSample> frames;
};

// Frames at t0 + k / fps (t0 = time_s(0)) for k = 0, 1, ... while t <= end,
// end = time_s(last) or, with a stop, stop_time_s + kHoldAfterStopS; from the
// stop on the pose is the one at stop_time_s, and past the last sample the
// last one. max_duration_s >= 0 cuts end to t0 + max_duration_s.
// @pre time_s non-empty and strictly increasing, fps > 0 (checked by the
// caller, RenderReplay).
FrameSchedule MakeFrameSchedule(const Eigen::VectorXd& time_s, std::optional<double> stop_time_s, double fps,
                                double max_duration_s);

// `count` frame indices spread evenly over [0, num_frames - 1], first and last
// included (fewer when there are fewer frames), in increasing order.
std::vector<int> EvenlySpacedFrames(int num_frames, int count);

}  // namespace odori
