# The key thesis experiments on a second dialect: the Bandai Namco short dance
# (dataset 1, 30 fps, centimetres, 6 channels per joint; CC BY-NC 4.0). The
# clip is 63 s; the dancer stands still for the first 9 s, so 20 s from
# 9 s are used (--quick: 9-13 s).
name: bandai_defaults
description: >-
  Every default limit (angle 5 deg buffer, velocity 1.0x exact, torque 0.9x at every sample,
  self-collision 1 cm) with two refinement levels on the Bandai dance: the configuration a user
  would ship, on a 30 Hz clip of another skeleton dialect. Expected pass. On the full 20 s window
  with the default ipopt refits the run did not finish: stopped after 47 min, still refining (odori
  run --no-render, 2026-12-21, two runs at a time). With --set refine.refit_solver=alm (odori run
  --no-render, 2026-12-21, ipopt fit, alm refits; not CI) every limit is certified, the closest pair waist|LARM_finger at 10.0 mm (11.86 s), RMS 0.3133 rad (level 0, not
  converged: IPOPT ended Infeasible_Problem_Detected after 2 passes and kept its best feasible
  iterate) -> 0.3074 (level 1) -> 0.3051 (level 2), both levels kept, their alm refits blended back
  where they broke torque and velocity limits, and the replay completes with no contact, every joint
  at most 0.59 of its stop threshold (CHEST_JOINT1). At torque 1.0x the chest yaw's servo saturated
  at 9.99 s and tripped the stop: where the inverse dynamics torque sits at the effort the saturated
  servo gives only that torque, so the tracking error kept its rate (-0.43 rad/s for 80 ms); hence
  the default 0.9. CI's --quick run uses 9-11 s.
expect: pass
motion:
  source: ../../../shared/mocap/bandai1_dance-short_normal_001.bvh
  trim_start_s: 9.0
  duration_s: 20

# torque limits with two refinement levels are the expensive fit: CI's
# --quick run uses 2 s of the clip here
quick:
  duration_s: 2
