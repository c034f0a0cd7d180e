# Issue 13's measure: every default limit, self-collision included, on the
# whole CMU salsa lead clip (subject 60, 120 fps, 14.1 s; the first ~4
# frames ramp in from an unrelated pose, so the lead-in is trimmed).
name: salsa_defaults_lead
description: >-
  TO BE MEASURED
expect: pass
motion:
  source: ../../../shared/mocap/cmu_60_12_salsa_lead.bvh
  trim_start_s: 0.05

# CI's --quick run: the first 3 s (the hands start on the hips, inside the
# waist, so the collision limit pushes them out from the first sample)
quick:
  duration_s: 3
