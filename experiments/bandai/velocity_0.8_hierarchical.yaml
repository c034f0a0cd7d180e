# The key thesis experiments on a second dialect: the Bandai Namco short dance
# (dataset 1, 30 fps, centimetres, 6 channels per joint; CC BY-NC 4.0). The
# clip is 63 s; the dancer stands still for the first 9 s, so 20 s from
# 9 s are used (--quick: 9-13 s).
name: bandai_velocity_0.8_hierarchical
description: >-
  Thesis fig. 6.4 on the Bandai dance: velocity 0.8x with two refinement levels, no force limit;
  the replay decides whether the servos keep up. Expected fail, measured with --quick (9-13 s,
  2026-12-17, solver alm, with odori's default self-collision limit, 1 cm): both levels are kept
  (RMS 0.232 -> 0.209 -> 0.202 rad), and at t = 2.835 s the right shoulder pitch (RARM_JOINT0)
  passes its 2%-of-range stop (0.0864 > 0.0838 rad): without a force limit its servo saturates. On
  the full 20 s window (odori run --no-render, 2026-12-21, default solver ipopt, ipopt refits) it
  fails too: RMS 0.3198 rad (level 0: 0.3343; level 1 kept, level 2 kept), certificate met, closest
  pair waist|LARM_palm at 10.0 mm, and the replay stops at LARM_JOINT4 (tracking error, 1.014 of
  its threshold) at 2.455 s.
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
  keep_performed_level: false  # the verdict of the finest level (thesis fig. 6.4)
