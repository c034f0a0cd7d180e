# Thesis ch. 6 on the real CMU salsa clip (lead dancer, 120 fps, 14.1 s).
# The first ~4 frames ramp in from an unrelated pose, so the lead-in is trimmed.
name: thesis_raw_negative_control
description: >-
  Negative control: fit.solver none passes the raw retargeted salsa through (interpolating spline)
  with the default limits. The clip's arm speeds are far above HRP-2's (README of the mocap:
  shoulder 7-12 rad/s), so the certificate must fail; a harness that passed this would be broken.
  Measured on the full clip (odori run --no-render, 2026-12-17, with odori's default
  self-collision limit, 1 cm): fail, RMS 0.0000 rad, certificate not met (78: CHEST_JOINT0
  velocity 1.26897274x limit; CHEST_JOINT1 angle 1.60426416x limit; CHEST_JOINT1 velocity
  1.23174448x limit; ...), closest pair waist|RARM_palm at -132.6 mm; the replay stops at
  RARM_JOINT1 (tracking error, 1.043 of its threshold) at 0.010 s.
expect: fail
motion:
  source: ../../../shared/mocap/cmu_60_12_salsa_lead.bvh
  trim_start_s: 0.05
fit:
  solver: none
refine:
  levels: 0
