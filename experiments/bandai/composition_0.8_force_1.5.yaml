# The key thesis experiments on a second dialect: the Bandai Namco short dance
# (dataset 1, 30 fps, centimetres, 6 channels per joint; CC BY-NC 4.0). The
# clip is 63 s; the dancer stands still for the first 9 s, so 20 s from
# 9 s are used (--quick: 9-13 s).
name: bandai_composition_0.8_force_1.5
description: >-
  Thesis fig. 6.7 (right) on the Bandai dance: angle, velocity 0.8x and force 1.5x together, each certified.
expect: pass
motion:
  source: ../../../shared/mocap/bandai1_dance-short_normal_001.bvh
  trim_start_s: 9.0
  duration_s: 20
fit:
  limits:
    velocity: {scale: 0.8}
    torque: {scale: 1.5}
refine:
  levels: 0
