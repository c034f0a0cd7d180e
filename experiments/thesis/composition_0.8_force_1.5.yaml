# Thesis ch. 6 on the real CMU salsa clip (lead dancer, 120 fps, 14.1 s).
# The first ~4 frames ramp in from an unrelated pose, so the lead-in is trimmed.
name: thesis_composition_0.8_force_1.5
description: >-
  Thesis fig. 6.7 (right): angle limit, velocity limit 0.8x and force limit 1.5x together, the
  composition the thesis could not meet (ch. 7). odori enforces all three in one fit and
  certifies each: limits.*.velocity <= 1 and limits.*.torque <= 1. Expected fail,
  measured on the full clip (odori run --no-render, 2026-12-21, default solver ipopt; CI's --quick
  run is the whole clip too): every imposed limit is certified, plus odori's default
  self-collision limit (closest pair at 10.0 mm, no contact), RMS 0.1329 rad; the replay stops
  where the chest yaw's servo saturates, CHEST_JOINT0 at 6.435 s (1.003 of its threshold): its
  torque limit is 1.5x the effort, which the servo cannot give, so it limits nothing there. Before
  the collision limit the right wrist hit the waist at 1.88 s (self-contact BODY-RARM_LINK5).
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

# a single-level fit of the whole clip takes seconds, and its servo stop
# comes after 4 s: CI's --quick run uses the whole clip
quick:
  duration_s: 15
