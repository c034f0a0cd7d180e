# Thesis ch. 6 on the real CMU salsa clip (lead dancer, 120 fps, 14.1 s).
# The first ~4 frames ramp in from an unrelated pose, so the lead-in is trimmed.
name: thesis_raw_negative_control
description: >-
  Negative control: fit.solver none passes the raw retargeted salsa through (interpolating spline) with the default limits. The clip's arm speeds are far above HRP-2's (README of the mocap: shoulder 7-12 rad/s), so the certificate must fail; a harness that passed this would be broken.
  Re-measured on 2026-12-17 (full clip, with the self-contact stop and the servo's D gain
  as rotor inertia in the fit's torque): fail, RMS 0.0000 rad, certificate not met; the replay stops at RARM_JOINT1 (tracking error) at 0.010 s. Along the
  reference the closest pair is waist|RARM_palm at -132.6 mm (no collision limit: the thesis had none).
expect: fail
motion:
  source: ../../../shared/mocap/cmu_60_12_salsa_lead.bvh
  trim_start_s: 0.05
fit:
  solver: none
refine:
  levels: 0
