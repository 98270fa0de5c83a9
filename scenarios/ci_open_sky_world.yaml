# Stands for: CI cut of the paper's experiment-2 on its camera world (scenarios/worlds/open_sky_loop_world.yaml, IC-GVINS mode):
# its playground and hill in one short stretch. Bounds: scenarios/bounds/ci_open_sky_world.*.yaml (doc/scenario_library.md).
# The route's pieces at their sizes and speed (1.5 m/s, turns of radius 10 m, the hill's 6 % grades): a playground all along
# (mounds, crates, posts), 20 m, a 90° right turn, then 50 m over a hill (up 6 % at 40 m, level at 60 m, down 6 % to
# 80 m), open sky (RTK fixed). 10 s static, 5 s static at the end (80 s). 640x512 at 10 Hz, as the full world.
name: ci_open_sky_world
description: "CI cut of the paper's experiment-2 on its camera world (open_sky_loop_world, IC-GVINS mode): a playground with mounds, a 90 deg turn (radius 10 m) and the 6 % hill up and down, open sky, forward camera 640x512 at 10 Hz (80 s)."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 10
  static_end_s: 5
  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 20, speed_mps: 1.5}
    - {type: arc, radius_m: 10, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 50, speed_mps: 1.5}
terrain:
  features:
    - {type: slope, at_m: 40, grade_percent: 6, transition_m: 5, hold_m: 10}
    - {type: slope, at_m: 60, grade_percent: -6, transition_m: 5, hold_m: 10}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  imu_height_m: 0.3
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
world:
  clear_corridor_m: 2.5
  environments:
    - {type: playground, from_m: 0, to_m: 86}
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss: {}
  odometer: {enabled: true}
  camera:
    width: 640
    height: 512
    fx: 400
    fy: 400
    cx: 319.5
    cy: 255.5
    k1: -0.05
    k2: 0.01
    p1: 0.0
    p2: 0.0
    rate_hz: 10
    td_ms: 0
    # Camera z forward = body x, camera x right = body y, camera y down = body z.
    T_b_c: {translation: [0.1, 0.0, -1.2], rpy_deg: [90, 0, 90]}
    photometric: {exposure_ms: 6, auto_exposure: true}
    dynamic_level: low
