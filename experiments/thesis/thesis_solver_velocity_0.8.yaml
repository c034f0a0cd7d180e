# Thesis ch. 6 on the real CMU salsa clip (lead dancer, 120 fps, 14.1 s).
# The first ~4 frames ramp in from an unrelated pose, so the lead-in is trimmed.
name: thesis_thesis_solver_velocity_0.8
description: >-
  The thesis's own method (ch. 5.2: per-period projection with p2 voting, velocity checked only at
  the begin and middle of each period) at velocity 0.8x, for comparison with velocity_0.8. Its
  peaks can reach 1.25x the imposed limit (thesis eq. 5.12); odori's certificate measures the
  exact peak and is expected to reject it. Measured on the full clip (odori run --no-render,
  2026-12-17, with odori's default self-collision limit, 1 cm): fail, RMS 0.2054 rad, certificate
  not met (33: CHEST_JOINT0 velocity 1.00927112x limit; RARM_JOINT0 velocity 1.19937144x limit;
  RARM_JOINT1 velocity 1.21568015x limit; ...), closest pair waist|LARM_palm at -88.8 mm; the
  replay stops at a self-contact BODY-RARM_LINK4 at 1.920 s.
expect: fail
motion:
  source: ../../../shared/mocap/cmu_60_12_salsa_lead.bvh
  trim_start_s: 0.05
fit:
  solver: thesis
  limits:
    velocity: {scale: 0.8, mode: thesis}
    torque: {scale: null}
refine:
  levels: 0
