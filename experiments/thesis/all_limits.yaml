# Thesis ch. 6 on the real CMU salsa clip (lead dancer, 120 fps, 14.1 s).
# The first ~4 frames ramp in from an unrelated pose, so the lead-in is trimmed.
name: thesis_all_limits
description: >-
  What the thesis could not do (ch. 7: "the method that limits both velocity and force
  simultaneously and effectively is yet to be found"): angle (5 deg buffer), velocity 1.0x (exact
  span peaks) and torque 1.0x, the thesis's force limit (mj_inverse at every 200 Hz sample),
  together on the salsa, every limit certified, plus odori's default self-collision limit (1 cm).
  Expected pass, measured on the full clip (odori run --no-render, 2026-12-21, default solver ipopt;
  CI's --quick run is the whole clip too): the fit converged, with every limit certified, RMS
  0.1215 rad, the closest pair hip|RARM_finger at 10.0 mm (1.97 s), and the replay completes with no
  contact, every joint at most 0.42 of its stop threshold (RARM_JOINT2). Without the collision
  limit, as the thesis had none, the reference puts a palm 11.5 cm into the waist and the replay
  stops at a self-contact BODY-RARM_LINK5 at 1.883 s (alm, 2026-12-17: RMS 0.1207 rad).
expect: pass
motion:
  source: ../../../shared/mocap/cmu_60_12_salsa_lead.bvh
  trim_start_s: 0.05
fit:
  limits:
    torque: {scale: 1.0}  # the thesis's force limit (odori's default is 0.9)
refine:
  levels: 0

# a single-level fit of the whole clip takes seconds, and its expected pass
# is a replay of the whole clip: CI's --quick run uses the whole clip
quick:
  duration_s: 15
