# odori sweep experiments/sweeps/thesis_grid.yaml: the thesis's ch. 6 study
# (velocity limit 0.7/0.8/0.9 x force limit none/1.0/1.5) on both CMU salsa
# dancers, each cell one `odori run` of the dancer's defaults config with
# two --set values. Single-level fits (refine.levels 0) as in the thesis's
# figures 6.2-6.7; every other limit as in the defaults (angle buffer 5 deg,
# self-collision 1 cm).
name: thesis_grid
description: >-
  Thesis ch. 6 grid on the salsa lead and follow clips: velocity 0.7/0.8/0.9 x torque null/1.0/1.5,
  single level, default angle and self-collision limits.
experiments:
  - ../salsa/defaults_lead.yaml
  - ../salsa/defaults_follow.yaml
grid:
  fit.limits.velocity.scale: [0.7, 0.8, 0.9]
  fit.limits.torque.scale: [null, 1.0, 1.5]
set:
  refine.levels: 0
