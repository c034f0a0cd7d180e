# Issue 13's measure: every default limit, self-collision included, on the
# whole CMU salsa follow clip (subject 61, 120 fps, 14.1 s; the first ~4
# frames ramp in from an unrelated pose, so the lead-in is trimmed).
name: salsa_defaults_follow
description: >-
  Every default limit (angle 5 deg buffer, velocity 1.0x exact, torque 0.9x at every sample,
  self-collision 1 cm at every sample) with two refinement levels on the whole salsa follow clip.
  Expected pass, measured on the full clip (odori run --no-render, 2026-12-21, default solver ipopt,
  ipopt refits, two runs at a time): every limit certified, the closest pair chest|LARM_forearm at
  10.0 mm (8.050 s), RMS 0.1337 rad (level 0, converged: IPOPT ended Stalled_At_Best_Feasible after
  2 passes) -> 0.1130 -> 0.1098, both levels kept (level 2's refit stopped at
  refine.refit_iterations and was blended back piece by piece), and the replay completes with no
  contact, every joint at most 0.70 of its stop threshold (LARM_JOINT0). CI's --quick run is the
  first 3 s.
expect: pass
motion:
  source: ../../../shared/mocap/cmu_61_12_salsa_follow.bvh
  trim_start_s: 0.05

# CI's --quick run: the first 3 s (the hands start on the hips, inside the
# waist, so the collision limit pushes them out from the first sample)
quick:
  duration_s: 3
