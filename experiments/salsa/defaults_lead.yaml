# Issue 13's measure: every default limit, self-collision included, on the
# whole CMU salsa lead clip (subject 60, 120 fps, 14.1 s; the first ~4
# frames ramp in from an unrelated pose, so the lead-in is trimmed).
name: salsa_defaults_lead
description: >-
  Every default limit (angle 5 deg buffer, velocity 1.0x exact, torque 0.9x at every sample,
  self-collision 1 cm at every sample) with two refinement levels on the whole salsa lead clip.
  Expected pass, measured on the full clip (odori run with video, 2026-12-21 20:12, commit 21dcce5,
  default solver ipopt, ipopt refits, nothing else running): every limit certified, the closest pair
  hip|RARM_finger at 10.0 mm (2.025 s), RMS 0.1215 rad (level 0) -> 0.1034 (level 1) -> 0.0987
  (level 2, kept, though its refit stopped at refine.refit_iterations), and the replay completes
  with no contact, every joint at most 0.984 of its stop threshold (RARM_JOINT0, its servo at its
  torque cap). The level-0 fit before the span screen (0048c0c) led to a level 2 that was rejected
  (1.0 um under the margin) and a largest tracking error of 0.47 (CHEST_JOINT0): the refits are
  that sensitive to their start. Without the collision limit (--set fit.limits.collision.margin_m=null;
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
