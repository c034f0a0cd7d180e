# The key thesis experiments on a second dialect: the Bandai Namco short dance
# (dataset 1, 30 fps, centimetres, 6 channels per joint; CC BY-NC 4.0). The
# clip is 63 s; the dancer stands still for the first 9 s, so 20 s from
# 9 s are used (--quick: 9-13 s).
name: bandai_defaults
description: >-
  Every default limit (angle 5 deg buffer, velocity 1.0x exact, torque 1.0x at every sample) with
  two refinement levels on the Bandai dance: the configuration a user would ship, on a 30 Hz clip
  of another skeleton dialect. Expected pass, measured with --quick (9-11 s): every limit is
  certified, both levels are kept (RMS 0.030 -> 0.021 -> 0.018 rad) and the replay completes with
  every joint at most 0.63 of its stop threshold.
expect: pass
motion:
  source: ../../../shared/mocap/bandai1_dance-short_normal_001.bvh
  trim_start_s: 9.0
  duration_s: 20

# torque limits with two refinement levels are the expensive fit: CI's
# --quick run uses 2 s of the clip here
quick:
  duration_s: 2
