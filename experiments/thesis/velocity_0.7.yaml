# Thesis ch. 6 on the real CMU salsa clip (lead dancer, 120 fps, 14.1 s).
# The first ~4 frames ramp in from an unrelated pose, so the lead-in is trimmed.
name: thesis_velocity_0.7
description: >-
  Thesis fig. 6.3: velocity limit 0.7x on a single-level B-spline (T = 0.2 s), angle limit on (5
  deg buffer), no force limit. The thesis checks only the begin and middle of each period, so its
  peaks reach 1.25x the limit; odori bounds the exact span peak, so limits.*.velocity must stay <=
  1. Expected fail, measured on the full clip (odori run --no-render): every imposed limit is
  certified, but near t = 1.88 s the right wrist hits the waist (contact BODY-RARM_LINK5, then
  RARM_LINK4 and LARM_LINK4) and the blocked RARM_JOINT2 trips the 2%-of-range stop at about 1.9 s:
  the fit has no self-collision constraint, and the dancer's hands pass where HRP-2's wide waist
  is.
expect: fail
motion:
  source: ../../../shared/mocap/cmu_60_12_salsa_lead.bvh
  trim_start_s: 0.05
fit:
  limits:
    velocity: {scale: 0.7, mode: exact}
    torque: {scale: null}
refine:
  levels: 0
