# The key thesis experiments on a second dialect: the Bandai Namco short dance
# (dataset 1, 30 fps, centimetres, 6 channels per joint; CC BY-NC 4.0). The
# clip is 63 s; the dancer stands still for the first 9 s, so 20 s from
# 9 s are used (--quick: 9-13 s).
name: bandai_raw_negative_control
description: >-
  Negative control on the Bandai dance: fit.solver none replays the raw retargeted motion; its arm
  speeds exceed HRP-2's limits, so the certificate must fail. Measured on the full clip (odori run
  --no-render, 2026-12-17, with odori's default self-collision limit, 1 cm): fail, RMS 0.0000 rad,
  certificate not met (56: CHEST_JOINT0 velocity 1.15009104x limit; CHEST_JOINT1 angle 2.18245941x
  limit; CHEST_JOINT1 velocity 3.60297798x limit; ...), closest pair waist|LARM_palm at -50.5 mm;
  the replay stops at HEAD_JOINT1 (tracking error, 1.040 of its threshold) at 0.015 s.
expect: fail
motion:
  source: ../../../shared/mocap/bandai1_dance-short_normal_001.bvh
  trim_start_s: 9.0
  duration_s: 20
fit:
  solver: none
refine:
  levels: 0
