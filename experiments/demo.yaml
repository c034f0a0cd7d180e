# The built-in synthetic dance (no mocap needed): waves, a clap, arms crossing
# in front of the chest and fast gestures beyond the velocity limits. The
# README's first command runs it; results land in results/demo/.
name: demo
description: >-
  Built-in demo dance (builtin:demo, about 10 s) through the whole pipeline with
  every default limit: angle buffer 5 deg, velocity 1.0x, torque 1.0x (exact
  checks), two refinement levels, then the servo replay with the 2%-of-range stop.
expect: pass
motion:
  source: builtin:demo
