# Issue 13's measure: every default limit, self-collision included, on the
# whole CMU salsa lead clip (subject 60, 120 fps, 14.1 s; the first ~4
# frames ramp in from an unrelated pose, so the lead-in is trimmed).
name: salsa_defaults_lead
description: >-
  Every default limit (angle 5 deg buffer, velocity 1.0x exact, torque 0.9x at every sample,
  self-collision 1 cm at every sample) with two refinement levels on the whole salsa lead clip.
  Expected pass, measured on the full clip (odori run --no-render, 2026-12-21, default solver ipopt,
  ipopt refits, two runs at a time): every limit certified, the closest pair chest|LARM_wrist at
  10.0 mm (8.115 s), RMS 0.1215 rad (level 0, converged) -> 0.1034 (level 1; level 2 rejected: its
  refit, stopped at refine.refit_iterations, left that pair 1.0 um under the margin and the blend
  could not bring it back; the run before the budget reached 0.0986 there), and the replay completes
  with no contact, every joint at most 0.47 of its stop threshold (CHEST_JOINT0). Without the collision limit (--set fit.limits.collision.margin_m=null;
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
