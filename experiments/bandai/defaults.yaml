# The key thesis experiments on a second dialect: the Bandai Namco short dance
# (dataset 1, 30 fps, centimetres, 6 channels per joint; CC BY-NC 4.0). The
# clip is 63 s; the dancer stands still for the first 9 s, so 20 s from
# 9 s are used (--quick: 9-13 s).
name: bandai_defaults
description: >-
  Every default limit (angle 5 deg buffer, velocity 1.0x exact, torque 1.0x at every sample) with
  two refinement levels on the Bandai dance: the configuration a user would ship, on a 30 Hz clip
  of another skeleton dialect. Expected pass, measured with --quick (9-11 s): every limit is
  certified, both levels are kept (RMS 0.030 -> 0.021 -> 0.020 rad) and the replay completes with
  every joint at most 0.83 of its stop threshold (the left wrist yaw, LARM_JOINT4). On the full
  20 s window (not CI) every limit is certified too, but that wrist's servo saturates at 2.33 s and
  trips the stop, as in byebye_defaults.
expect: pass
motion:
  source: ../../../shared/mocap/bandai1_dance-short_normal_001.bvh
  trim_start_s: 9.0
  duration_s: 20

# torque limits with two refinement levels are the expensive fit: CI's
# --quick run uses 2 s of the clip here
quick:
  duration_s: 2
