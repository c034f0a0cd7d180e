# Thesis ch. 6 on the real CMU salsa clip (lead dancer, 120 fps, 14.1 s).
# The first ~4 frames ramp in from an unrelated pose, so the lead-in is trimmed.
name: thesis_velocity_0.9
description: >-
  Thesis fig. 6.3: velocity limit 0.9x on a single-level B-spline (T = 0.2 s), angle limit on (5
  deg buffer), no force limit. The thesis checks only the begin and middle of each period, so its
  peaks reach 1.25x the limit; odori bounds the exact span peak, so limits.*.velocity must stay <=
  1. Expected fail, measured on the full clip (odori run --no-render, 2026-12-21, default solver
  ipopt; CI's --quick run is the whole clip too): every imposed limit is certified, plus odori's
  default self-collision limit (closest pair at 10.0 mm, no contact), RMS 0.1266 rad; the replay
  stops where the chest yaw's servo saturates, CHEST_JOINT0 at 6.435 s (1.058 of its threshold):
  with no force limit the chest's inverse dynamics torque reaches the effort, where the saturated
  servo cannot win back its lag (the thesis's fig. 6.4 pattern). Before the collision limit the
  right wrist hit the waist at 1.88 s (self-contact BODY-RARM_LINK5).
expect: fail
motion:
  source: ../../../shared/mocap/cmu_60_12_salsa_lead.bvh
  trim_start_s: 0.05
fit:
  limits:
    velocity: {scale: 0.9, mode: exact}
    torque: {scale: null}
refine:
  levels: 0

# a single-level fit of the whole clip takes seconds, and its servo stop
# comes after 4 s: CI's --quick run uses the whole clip
quick:
  duration_s: 15
