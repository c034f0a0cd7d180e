#include "render/frame_schedule.h"

#include <algorithm>
#include <cmath>

namespace odori {

FrameSchedule MakeFrameSchedule(const Eigen::VectorXd& time_s, std::optional<double> stop_time_s, double fps,
                                double max_duration_s) {
  FrameSchedule schedule;
  const int n = static_cast<int>(time_s.size());
  const double t0 = time_s(0);
  const double t_last = time_s(n - 1);

  // the last instant: end of data, or one second after the stop
  double end = stop_time_s ? *stop_time_s + kHoldAfterStopS : t_last;
  if (max_duration_s >= 0.0) end = std::min(end, t0 + max_duration_s);
  schedule.end_time_s = end;
  const int num_frames = static_cast<int>(std::floor((end - t0) * fps + kFrameTimeSlackS)) + 1;
  schedule.frames.reserve(std::max(num_frames, 0));

  // each frame interpolates between the samples around it
  const double* begin = time_s.data();
  for (int k = 0; k < num_frames; ++k) {
    FrameSample frame;
    frame.time_s = t0 + k / fps;
    frame.after_stop = stop_time_s && frame.time_s >= *stop_time_s;
    // after a stop the robot holds the pose it had at the stop
    const double pose_time = frame.after_stop ? *stop_time_s : frame.time_s;
    if (pose_time >= t_last) {
      frame.sample = frame.next = n - 1;
    } else {
      const int after = static_cast<int>(std::upper_bound(begin, begin + n, pose_time) - begin);
      frame.sample = std::max(after - 1, 0);
      frame.next = std::min(after, n - 1);
      const double span = time_s(frame.next) - time_s(frame.sample);
      frame.weight = span > 0.0 ? std::clamp((pose_time - time_s(frame.sample)) / span, 0.0, 1.0) : 0.0;
    }
    schedule.frames.push_back(frame);
  }
  return schedule;
}

std::vector<int> EvenlySpacedFrames(int num_frames, int count) {
  std::vector<int> indices;
  if (num_frames <= 0 || count <= 0) return indices;
  if (count >= num_frames) {
    for (int i = 0; i < num_frames; ++i) indices.push_back(i);
    return indices;
  }
  if (count == 1) return {0};
  // rounded positions of count points from the first to the last frame
  for (int i = 0; i < count; ++i) {
    indices.push_back(static_cast<int>(std::lround(static_cast<double>(i) * (num_frames - 1) / (count - 1))));
  }
  return indices;
}

}  // namespace odori
