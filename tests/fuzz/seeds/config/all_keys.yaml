# every config key (ResolvedConfigYaml of the defaults, paths made relative)
name: "all_keys"
description: ""
expect: pass
model: "models/hrp2_upper.xml"
scene: "scenes/stage.xml"
motion:
  source: "builtin:demo"
  trim_start_s: 0
  duration_s: null
  dialect_file: ""
  hand_opening_rad: 0
fit:
  solver: alm
  knot_period_s: 0.2
  joints: [RARM_JOINT0, RARM_JOINT3]
  limits:
    angle_buffer_rad: 0.0873
    velocity:
      scale: 1
      mode: exact
    acceleration:
      limit: null
    torque:
      scale: 0.9
      servo_error_fraction: null
      samples: all
    collision:
      margin_m: 0.01
  hand:
    weight: 5
    intervals_s: [[0, 1.5]]
  thesis:
    del: 0.001
    max_allowable: 20
refine:
  levels: 2
  error_threshold_rad: 0.035
  density: true
  min_window_control_points: 6
  refit_solver: auto
  refit_iterations: 1000
replay:
  physics_dt_s: 0.001
  interpolation: linear
  stop_threshold:
    fraction_of_range: 0.02
    rad: null
  self_collision: true
  self_contact_stops: true
  velocity_feedforward: true
render:
  enabled: true
  width: 640
  height: 480
  fps: 30
  camera: "front"
  skeleton: true
quick:
  duration_s: 4
  width: 320
  height: 240
report:
  plot_joints: [RARM_JOINT0, RARM_JOINT1, RARM_JOINT2, RARM_JOINT3]
