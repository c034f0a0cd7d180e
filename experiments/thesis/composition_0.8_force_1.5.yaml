# Thesis ch. 6 on the real CMU salsa clip (lead dancer, 120 fps, 14.1 s).
# The first ~4 frames ramp in from an unrelated pose, so the lead-in is trimmed.
name: thesis_composition_0.8_force_1.5
description: >-
  Thesis fig. 6.7 (right): angle limit, velocity limit 0.8x and force limit 1.5x together, the
  composition the thesis could not meet (ch. 7). odori enforces all three in one augmented
  Lagrangian and certifies each: limits.*.velocity <= 1 and limits.*.torque <= 1. Expected fail,
  measured on the full clip (odori run --no-render): every imposed limit is certified, but near t =
  1.88 s the right wrist hits the waist (contact BODY-RARM_LINK5, then RARM_LINK4 and LARM_LINK4)
  and the blocked RARM_JOINT2 trips the 2%-of-range stop at about 1.9 s: the fit has no
  self-collision constraint, and the dancer's hands pass where HRP-2's wide waist is.
expect: fail
motion:
  source: ../../../shared/mocap/cmu_60_12_salsa_lead.bvh
  trim_start_s: 0.05
fit:
  limits:
    velocity: {scale: 0.8}
    torque: {scale: 1.5}
refine:
  levels: 0
