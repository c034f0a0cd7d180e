# The key thesis experiments on a second dialect: the Bandai Namco short dance
# (dataset 1, 30 fps, centimetres, 6 channels per joint; CC BY-NC 4.0). The
# clip is 7.3 s and used whole.
name: bandai_byebye_defaults
description: >-
  Two-hand waving (bandai1_byebye_happy_001, 7.3 s) with every default limit and two refinement
  levels: a short clip whose fast waves the velocity and torque limits must slow down. Expected
  fail, measured with --quick: every limit is certified, yet the left wrist yaw (LARM_JOINT4) trips
  the 2%-of-range stop at t = 1.245 s (0.071 rad > 0.064 rad) with no contact; why its servo falls
  behind a reference inside its torque and velocity limits is not yet explained.
expect: fail
motion:
  source: ../../../shared/mocap/bandai1_byebye_happy_001.bvh
  duration_s: null

# torque limits with two refinement levels are the expensive fit: CI's
# --quick run uses 2 s of the clip here
quick:
  duration_s: 2
