# The key thesis experiments on a second dialect: the Bandai Namco short dance
# (dataset 1, 30 fps, centimetres, 6 channels per joint; CC BY-NC 4.0). The
# clip is 7.3 s and used whole.
name: bandai_byebye_defaults
description: >-
  Two-hand waving (bandai1_byebye_happy_001, 7.3 s) with every default limit and two refinement
  levels: a short clip whose fast waves the velocity and torque limits must slow down. Expected
  pass, measured on the full clip (odori run --no-render): every limit certified, RMS error
  0.156 rad at level 0, 0.144 after level 1 and level 2, and the replay completes with every joint
  at most 0.39 of its stop threshold. It used to trip the left wrist yaw (LARM_JOINT4) stop at
  1.245 s; the retargeting now keeps the wrist yaw from winding near a straight elbow (1.3 % of
  its samples were outside the range, now none).
expect: pass
motion:
  source: ../../../shared/mocap/bandai1_byebye_happy_001.bvh
  duration_s: null

# CI's --quick run uses 2 s of the clip (the full clip takes about 10 s)
quick:
  duration_s: 2
