# The key thesis experiments on a second dialect: the Bandai Namco short dance
# (dataset 1, 30 fps, centimetres, 6 channels per joint; CC BY-NC 4.0). The
# clip is 63 s; the dancer stands still for the first 9 s, so 20 s from
# 9 s are used (--quick: 9-13 s).
name: bandai_defaults
description: >-
  Every default limit (angle 5 deg buffer, velocity 1.0x exact, torque 0.9x at every sample,
  self-collision 1 cm) with two refinement levels on the Bandai dance: the configuration a user
  would ship, on a 30 Hz clip of another skeleton dialect. Expected pass, measured on the full 20 s
  window (odori run --no-render, 2026-12-21, default solver ipopt, ipopt refits, two runs at a
  time; 824 s): every limit is certified, the closest pair waist|LARM_palm at 10.0 mm (15.40 s),
  RMS 0.3133 rad (level 0) -> 0.3005 (level 1) -> 0.2988 (level 2), both levels kept, and the
  replay completes with no contact, every joint at most 0.58 of its stop threshold
  (CHEST_JOINT1). Its level-2 refit stops at refine.refit_iterations (1000; without it the refit
  ran on and the run did not finish in 47 min), and what it broke was blended back piece by piece.
  At torque 1.0x the chest yaw's servo saturated at 9.99 s and tripped the stop: where the inverse
  dynamics torque sits at the effort the saturated servo gives only that torque, so the tracking
  error kept its rate (-0.43 rad/s for 80 ms); hence the default 0.9. CI's --quick run uses 9-11 s.
expect: pass
motion:
  source: ../../../shared/mocap/bandai1_dance-short_normal_001.bvh
  trim_start_s: 9.0
  duration_s: 20

# torque limits with two refinement levels are the expensive fit: CI's
# --quick run uses 2 s of the clip here
quick:
  duration_s: 2
