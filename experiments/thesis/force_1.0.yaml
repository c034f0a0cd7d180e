# Thesis ch. 6 on the real CMU salsa clip (lead dancer, 120 fps, 14.1 s).
# The first ~4 frames ramp in from an unrelated pose, so the lead-in is trimmed.
name: thesis_force_1.0
description: >-
  Thesis fig. 6.6: force limit 1.0x the effort limit, angle limit on, no velocity limit. The
  thesis's iterative per-joint search met it only 'almost' (instantaneous force above the limit);
  odori limits tau = mj_inverse at every 200 Hz sample, all joints coupled, and certifies
  limits.*.torque <= 1. Expected fail: the torque is certified <= 1.0x, but with no velocity limit
  the joints exceed their motor speed, where the servo's torque falls off (speed derating), and the
  replay stops: force alone is not enough. Measured on the full clip (odori run --no-render,
  2026-12-21, default solver ipopt, with odori's default self-collision limit, 1 cm): fail, RMS
  0.1005 rad, certificate met, closest pair waist|RARM_palm at 10.0 mm; the replay stops at
  LARM_JOINT3 (tracking error, 1.016 of its threshold) at 0.400 s.
expect: fail
motion:
  source: ../../../shared/mocap/cmu_60_12_salsa_lead.bvh
  trim_start_s: 0.05
fit:
  limits:
    velocity: {scale: null}
    torque: {scale: 1.0, samples: all}
refine:
  levels: 0
