# Thesis ch. 6 on the real CMU salsa clip (lead dancer, 120 fps, 14.1 s).
# The first ~4 frames ramp in from an unrelated pose, so the lead-in is trimmed.
name: thesis_force_inf
description: >-
  Thesis fig. 6.6 (left): no force limit (torque.scale null) and no velocity limit, angle limit on; the baseline the force limits are compared with. odori reports the torque peaks it leaves (certificate torque null, replay.torque_ratio measured). Expected fail: with neither force nor velocity limit the replay stops.
  Re-measured on 2026-12-17 (full clip, with the self-contact stop and the servo's D gain
  as rotor inertia in the fit's torque): fail, RMS 0.0987 rad, certificate met; the replay stops at LARM_JOINT3 (tracking error) at 0.400 s. Along the
  reference the closest pair is waist|RARM_palm at -122.0 mm (no collision limit: the thesis had none).
expect: fail
motion:
  source: ../../../shared/mocap/cmu_60_12_salsa_lead.bvh
  trim_start_s: 0.05
fit:
  limits:
    velocity: {scale: null}
    torque: {scale: null}
refine:
  levels: 0
