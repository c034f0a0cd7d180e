# Thesis ch. 6 on the real CMU salsa clip (lead dancer, 120 fps, 14.1 s).
# The first ~4 frames ramp in from an unrelated pose, so the lead-in is trimmed.
name: thesis_all_limits
description: >-
  What the thesis could not do (ch. 7: "the method that limits both velocity and force
  simultaneously and effectively is yet to be found"): angle (5 deg buffer), velocity 1.0x (exact
  span peaks) and torque 1.0x (mj_inverse at every 200 Hz sample) together on the salsa, every
  limit certified. Expected fail, measured on the full clip (odori run --no-render): the fit
  converges in 8 rounds with every limit certified (velocity and torque peaks both at 1.000x),
  but near t = 1.88 s the right wrist hits the waist (contact BODY-RARM_LINK5, then RARM_LINK4 and LARM_LINK4) and the blocked RARM_JOINT2 trips
  the 2%-of-range stop at about 1.9 s: the fit has no self-collision constraint, and the dancer's
  hands pass where HRP-2's wide waist is.
  Re-measured on 2026-12-17 (full clip, with the self-contact stop and the servo's D gain
  as rotor inertia in the fit's torque): fail, RMS 0.1207 rad, certificate met; the replay stops at a self-contact BODY-RARM_LINK5 at 1.883 s. Along the
  reference the closest pair is waist|LARM_palm at -114.9 mm (no collision limit: the thesis had none).
expect: fail
motion:
  source: ../../../shared/mocap/cmu_60_12_salsa_lead.bvh
  trim_start_s: 0.05
refine:
  levels: 0
