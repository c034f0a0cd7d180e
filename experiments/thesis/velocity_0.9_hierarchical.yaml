# Thesis ch. 6 on the real CMU salsa clip (lead dancer, 120 fps, 14.1 s).
# The first ~4 frames ramp in from an unrelated pose, so the lead-in is trimmed.
name: thesis_velocity_0.9_hierarchical
description: >-
  Thesis fig. 6.4 (and the hierarchical half of ch. 6.2): velocity limit 0.9x with two refinement
  levels (T = 0.2, 0.1, 0.05 s), angle limit on, no force limit. The thesis reports that on the
  robot only 0.7 could be used: at 0.8 the servo stopped at right JOINT3 with an instantaneous force
  above 2x its limit. Here the replay decides; compare replay.torque_ratio and the stop. Expected
  fail: without a force limit the replay stops (thesis fig. 6.4). Measured on the full clip (odori
  run --no-render, 2026-12-21, default solver ipopt, ipopt refits, with odori's default
  self-collision limit, 1 cm): fail, RMS 0.1049 rad (level 0: 0.1266; level 1 kept, level 2 kept),
  certificate met, closest pair chest|LARM_wrist at 10.0 mm; the replay stops at LARM_JOINT0
  (tracking error, 1.013 of its threshold) at 0.660 s.
expect: fail
motion:
  source: ../../../shared/mocap/cmu_60_12_salsa_lead.bvh
  trim_start_s: 0.05
fit:
  limits:
    velocity: {scale: 0.9, mode: exact}
    torque: {scale: null}
refine:
  levels: 2
  keep_performed_level: false  # the verdict of the finest level (thesis fig. 6.4)
