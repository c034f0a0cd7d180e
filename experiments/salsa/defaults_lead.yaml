# Issue 13's measure: every default limit, self-collision included, on the
# whole CMU salsa lead clip (subject 60, 120 fps, 14.1 s; the first ~4
# frames ramp in from an unrelated pose, so the lead-in is trimmed).
name: salsa_defaults_lead
description: >-
  Every default limit (angle 5 deg buffer, velocity 1.0x exact, torque 0.9x at every sample,
  self-collision 1 cm at every sample) with two refinement levels on the whole salsa lead clip.
  Expected pass, measured on the full clip (odori run with video, 2026-12-25 09:07, after commit d4caefb,
  default solver ipopt, ipopt refits, nothing else running): 42.4 s (91.3 s without video at
  9250378 on the same machine), every limit certified, RMS 0.1215 rad (level 0) -> 0.1036
  (level 1) -> 0.0987 (level 2); the level-2 spline's replay stops at 3.29 s (RARM_JOINT0
  tracking error 1.003 of its stop threshold, its servo at its torque cap), so the run keeps
  level 1, whose replay completes with no contact, every joint at most 0.47 of its stop
  threshold (CHEST_JOINT0). Before a refit's split rows (21dcce5) level 2 passed at 0.984
  (RARM_JOINT0): that joint is this clip's margin, and which refit passes
  is chance. Without the collision limit (--set fit.limits.collision.margin_m=null;
  alm, 2026-12-17) the replay stops at a self-contact of the right wrist and the waist near 1.9 s
  (the hands start on the hips, inside the waist). CI's --quick run is the first 3 s.
expect: pass
motion:
  source: ../../../shared/mocap/cmu_60_12_salsa_lead.bvh
  trim_start_s: 0.05

# CI's --quick run: the first 3 s (the hands start on the hips, inside the
# waist, so the collision limit pushes them out from the first sample)
quick:
  duration_s: 3
