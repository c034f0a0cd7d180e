# The key thesis experiments on a second dialect: the Bandai Namco short dance
# (dataset 1, 30 fps, centimetres, 6 channels per joint; CC BY-NC 4.0). The
# clip is 63 s; the dancer stands still for the first 9 s, so 20 s from
# 9 s are used (--quick: 9-13 s).
name: bandai_velocity_0.8_hierarchical
description: >-
  Thesis fig. 6.4 on the Bandai dance: velocity 0.8x with two refinement levels, no force limit;
  the replay decides whether the servos keep up. Expected fail, measured with --quick (9-13 s):
  both levels are kept (RMS 0.232 -> 0.209 -> 0.201 rad), and at t = 2.455 s the left wrist yaw
  (LARM_JOINT4) reaches its 2%-of-range stop by a hair (0.06423 rad, 1.00002 of the threshold),
  the servo saturation byebye_defaults shows, here on a knife edge:
  a change that moves this fit slightly can flip the verdict.
expect: fail
motion:
  source: ../../../shared/mocap/bandai1_dance-short_normal_001.bvh
  trim_start_s: 9.0
  duration_s: 20
fit:
  limits:
    velocity: {scale: 0.8}
    torque: {scale: null}
refine:
  levels: 2
