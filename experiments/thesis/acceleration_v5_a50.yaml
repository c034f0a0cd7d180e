# Thesis ch. 6 on the real CMU salsa clip (lead dancer, 120 fps, 14.1 s).
# The first ~4 frames ramp in from an unrelated pose, so the lead-in is trimmed.
name: thesis_acceleration_v5_a50
description: >-
  Thesis fig. 6.5: composition of angle (the model's own range, no buffer), velocity and
  acceleration 50 rad/s^2 limits, no force limit. The thesis's velocity limit of 5 rad/s is above
  every HRP-2 arm limit (2.24-4.73 rad/s), so odori keeps the model's limits (scale 1.0), which
  imply it; the acceleration limit is exact at the knots (q'' is piecewise linear). Expected fail,
  measured on the full clip (odori run --no-render, 2026-12-21, default solver ipopt; CI's --quick
  run is the whole clip too): every imposed limit is certified, plus odori's default
  self-collision limit (closest pair at 10.0 mm, no contact), RMS 0.1172 rad; the replay stops
  where the chest yaw's servo saturates, CHEST_JOINT0 at 6.640 s (1.039 of its threshold): with no
  force limit the chest's inverse dynamics torque reaches the effort, where the saturated servo
  cannot win back its lag (the thesis's fig. 6.4 pattern). Before the collision limit the right
  wrist hit the waist at 1.88 s (self-contact BODY-RARM_LINK5).
expect: fail
motion:
  source: ../../../shared/mocap/cmu_60_12_salsa_lead.bvh
  trim_start_s: 0.05
fit:
  limits:
    angle_buffer_rad: 0
    velocity: {scale: 1.0}
    acceleration: {limit: 50}
    torque: {scale: null}
refine:
  levels: 0

# a single-level fit of the whole clip takes seconds, and its servo stop
# comes after 4 s: CI's --quick run uses the whole clip
quick:
  duration_s: 15
