# The built-in synthetic dance (no mocap needed): waves, a clap, arms crossing
# in front of the chest and fast gestures beyond the velocity limits. The
# README's first command runs it; results land in results/demo/.
name: demo
description: >-
  Built-in demo dance (builtin:demo, about 10 s) through the whole pipeline with
  every default limit: angle buffer 5 deg, velocity 1.0x, torque 0.9x (exact
  checks), two refinement levels and the self-collision limit (1 cm margin, set
  here explicitly as the demo's point), then the servo replay with the 2%-of-range
  stop and the self-contact stop. Expected pass, measured on the full clip (odori
  run --no-render, 2026-12-21, default solver ipopt, ipopt refits): every limit
  certified, RMS 0.0338 -> 0.0239 -> 0.0208 rad (both levels kept), the closest
  pair is the two palms at 10.0 mm at 6.415 s, no contact in the replay, every
  joint at most 0.35 of its stop threshold (RARM_JOINT2). With --set
  fit.limits.collision.margin_m=null (alm, 2026-12-17) the replay stops at a
  self-contact RARM_LINK5-LARM_LINK5 at 6.41 s (the right finger goes into the
  left palm).
expect: pass
motion:
  source: builtin:demo
fit:
  limits:
    collision: {margin_m: 0.01}
