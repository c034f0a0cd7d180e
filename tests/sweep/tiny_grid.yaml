# The sweep tests' grid: the built-in demo's first second x velocity x torque,
# plus a config whose cells fail to run (exit 2: a joint the model lacks,
# found only once the model is loaded), so that a sweep must record them
# and complete the others.
name: tiny_grid
experiments:
  - ../../experiments/demo.yaml
  - unknown_joint.yaml
grid:
  fit.limits.velocity.scale: [0.8, 1.0]
  fit.limits.torque.scale: [null, 0.9]
set:
  motion.duration_s: 1
  refine.levels: 1
