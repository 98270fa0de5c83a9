# Stands for: CI cut of the paper's experiment-3b on its camera world (scenarios/worlds/campus_2554_world.yaml, IC-GVINS mode):
# a stop, a left turn and the stretch of trees with a bump under them. Bounds: scenarios/bounds/ci_campus_2554_world.*.yaml
# (doc/scenario_library.md). The route's pieces at their sizes and speed (1.5 m/s, turns of radius 8 m, 5 cm bumps): campus
# all along, 10 m, a 5 s stop, a 90° left turn, 55 m with trees over 35-78 m whose canopy makes GNSS float there and a bump
# under them at 45 m. 10 s static, 5 s static at the end (86 s). 640x512 at 10 Hz.
name: ci_campus_2554_world
description: "CI cut of the paper's experiment-3b on its camera world (campus_2554_world, IC-GVINS mode): campus buildings, a stop, a 90 deg left turn (radius 8 m), trees whose canopy makes GNSS float over 35-78 m with a 5 cm bump under them, forward camera 640x512 at 10 Hz (86 s)."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 10
  static_end_s: 5
  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 10, speed_mps: 1.5}
    - {type: stop, duration_s: 5}
    - {type: arc, radius_m: 8, angle_deg: -90, speed_mps: 1.5}
    - {type: straight, length_m: 55, speed_mps: 1.5}
terrain:
  features:
    - {type: bump, at_m: 45, length_m: 0.5, height_m: 0.05}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  imu_height_m: 0.3
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
world:
  clear_corridor_m: 2.5
  environments:
    - {type: campus, from_m: 0, to_m: 35, canopy: false}
    - {type: campus, from_m: 35, to_m: 78, canopy: true, canopy_gnss: float}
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
