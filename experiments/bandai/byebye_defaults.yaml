# The key thesis experiments on a second dialect: the Bandai Namco short dance
# (dataset 1, 30 fps, centimetres, 6 channels per joint; CC BY-NC 4.0). The
# clip is 7.3 s and used whole.
name: bandai_byebye_defaults
description: >-
  Two-hand waving (bandai1_byebye_happy_001, 7.3 s) with every default limit and two refinement
  levels: a short clip whose fast waves the velocity and torque limits must slow down. Expected
  fail, measured on the full clip (odori run --no-render): every limit is certified and the RMS
  error falls from 0.156 rad (level 0) to 0.144 (level 1) and 0.133 (level 2), but at t = 1.25 s
  the left wrist yaw (LARM_JOINT4) trips the 2%-of-range stop (0.0647 rad > 0.0642 rad) with no
  contact: its position servo saturates at the 13.9 N m effort limit while the fit's inverse
  dynamics torque stays at most 0.62 of it. A PD servo without torque feedforward needs more than
  the inverse dynamics torque to follow the level-2 spline's accelerations on this light link;
  an acceleration limit (off by default) is the knob for it.
expect: fail
motion:
  source: ../../../shared/mocap/bandai1_byebye_happy_001.bvh
  duration_s: null

# CI's --quick run uses the whole 7.3 s clip (about 10 s)
quick:
  duration_s: 8
