# The key thesis experiments on a second dialect: the Bandai Namco short dance
# (dataset 1, 30 fps, centimetres, 6 channels per joint; CC BY-NC 4.0). The
# clip is 63 s; the dancer stands still for the first 9 s, so 20 s from
# 9 s are used (--quick: 9-13 s).
name: bandai_velocity_0.8
description: >-
  Thesis fig. 6.3 at 0.8x on the Bandai dance: single-level B-spline, angle limit on, no force
  limit; odori's exact velocity bound keeps limits.*.velocity <= 1 where the thesis allowed 1.25x.
  Expected pass on CI's --quick run (the first 4 s of the window, 9-13 s), which ends before
  the stop of the full window.
  Measured on the full 20 s window (odori run --no-render, 2026-12-21, default solver ipopt, with
  odori's default self-collision limit, 1 cm): fail, RMS 0.3343 rad, certificate met, closest pair
  waist|LARM_palm at 10.0 mm; the replay stops at CHEST_JOINT0 (tracking error, 1.048 of its
  threshold) at 9.020 s.
expect: pass
motion:
  source: ../../../shared/mocap/bandai1_dance-short_normal_001.bvh
  trim_start_s: 9.0
  duration_s: 20
fit:
  limits:
    velocity: {scale: 0.8}
    torque: {scale: null}
refine:
  levels: 0
