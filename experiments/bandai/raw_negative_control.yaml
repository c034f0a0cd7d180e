# The key thesis experiments on a second dialect: the Bandai Namco short dance
# (dataset 1, 30 fps, centimetres, 6 channels per joint; CC BY-NC 4.0). The
# clip is 63 s; the dancer stands still for the first 9 s, so 20 s from
# 9 s are used (--quick: 9-13 s).
name: bandai_raw_negative_control
description: >-
  Negative control on the Bandai dance: fit.solver none replays the raw retargeted motion; its arm speeds exceed HRP-2's limits, so the certificate must fail.
expect: fail
motion:
  source: ../../../shared/mocap/bandai1_dance-short_normal_001.bvh
  trim_start_s: 9.0
  duration_s: 20
fit:
  solver: none
refine:
  levels: 0
