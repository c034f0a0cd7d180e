name: fuzz_minimal
description: smallest useful config
expect: fail
motion:
  source: builtin:demo
  trim_start_s: 0.5
  duration_s: 2
fit:
  solver: alm
  joints: [RARM_JOINT0, RARM_JOINT3]
  limits:
    velocity: {scale: 0.8, mode: exact}
    torque: {scale: null}
  hand: {weight: 0.1, intervals_s: [[0, 1.5]]}
refine:
  levels: 1
#overrides
fit.limits.velocity.scale=0.9
render.enabled=false
