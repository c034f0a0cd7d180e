# Thesis ch. 6 on the real CMU salsa clip (lead dancer, 120 fps, 14.1 s).
# The first ~4 frames ramp in from an unrelated pose, so the lead-in is trimmed.
name: thesis_acceleration_v5_a50
description: >-
  Thesis fig. 6.5: composition of angle (the model's own range, no buffer), velocity and
  acceleration 50 rad/s^2 limits, no force limit. The thesis's velocity limit of 5 rad/s is above
  every HRP-2 arm limit (2.24-4.73 rad/s), so odori keeps the model's limits (scale 1.0), which
  imply it; the acceleration limit is exact at the knots (q'' is piecewise linear). Expected fail,
  measured on the full clip (odori run --no-render): every limit is certified, but near t = 1.88 s
  the right wrist hits the waist (contact BODY-RARM_LINK5, then RARM_LINK4 and LARM_LINK4) and the
  blocked RARM_JOINT2 trips the 2%-of-range stop at about 1.9 s: the fit has no self-collision
  constraint, and the dancer's hands pass where HRP-2's wide waist is.
  Re-measured on 2026-12-17 (full clip, with the self-contact stop and the servo's D gain
  as rotor inertia in the fit's torque): fail, RMS 0.1163 rad, certificate met; the replay stops at a self-contact BODY-RARM_LINK5 at 1.883 s. Along the
  reference the closest pair is waist|LARM_palm at -121.6 mm (no collision limit: the thesis had none).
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
