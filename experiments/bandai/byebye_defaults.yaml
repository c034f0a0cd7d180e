# The key thesis experiments on a second dialect: the Bandai Namco short dance
# (dataset 1, 30 fps, centimetres, 6 channels per joint; CC BY-NC 4.0). The
# clip is 7.3 s and used whole.
name: bandai_byebye_defaults
description: >-
  Two-hand waving (bandai1_byebye_happy_001, 7.3 s) with every default limit (torque 0.9x,
  self-collision 1 cm) and two refinement levels: a short clip whose fast waves the velocity and
  torque limits must slow down. Expected pass, measured on the full clip (odori run --no-render,
  2026-12-21, default solver ipopt, ipopt refits; the whole clip is also CI's --quick): every limit
  is certified, the closest pair waist|belly at 10.7 mm (the collision limit has nothing to move),
  the RMS error falls from 0.156 rad (level 0) to 0.144 (level 1) and 0.133 (level 2), both levels
  kept, and the replay completes with no contact, every joint at most 0.84 of its stop threshold
  (RARM_JOINT0). Before the fit counted the servo's D gain as the rotor inertia kd h it is in the
  1 ms replay (robot/mujoco_inverse_dynamics.h), the left wrist yaw's servo saturated at t = 1.25 s
  and tripped the stop with the inverse dynamics torque at 0.62 of its effort.
expect: pass
motion:
  source: ../../../shared/mocap/bandai1_byebye_happy_001.bvh
  duration_s: null

# CI's --quick run uses the whole 7.3 s clip (about 10 s)
quick:
  duration_s: 8
