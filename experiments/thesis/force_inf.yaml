# Thesis ch. 6 on the real CMU salsa clip (lead dancer, 120 fps, 14.1 s).
# The first ~4 frames ramp in from an unrelated pose, so the lead-in is trimmed.
name: thesis_force_inf
description: >-
  Thesis fig. 6.6 (left): no force limit (torque.scale null) and no velocity limit, angle limit on;
  the baseline the force limits are compared with. odori reports the torque peaks it leaves
  (certificate torque null, replay.torque_ratio measured). Expected fail: with neither force nor
  velocity limit the replay stops. Measured on the full clip (odori run --no-render, 2026-12-21,
  default solver ipopt, with odori's default self-collision limit, 1 cm): fail, RMS 0.1000 rad,
  certificate met, closest pair waist|RARM_palm at 10.0 mm; the replay stops at LARM_JOINT3
  (tracking error, 1.016 of its threshold) at 0.400 s.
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
