# Stands for: Full-length analog of the paper's experiment-3a (Tables II and III), with a camera on a generated world (doc/world_generator.md):
# the route of scenarios/campus_1535.yaml unchanged; campus all along (buildings, lamp posts, fences, parked and moving cars); trees over 690-770 m, where GNSS is float (the route-only version's 40 s float window at 500 s).
# A render-at-full-length input (no stored bounds, no CI test: see doc/scenario_library.md); gvins simulate renders it.
name: campus_1535_world
description: "Full-length analog of the paper's experiment-3a (Tables II and III) with a rendered forward camera (640x512, 10 Hz) on a world generated along the route: campus all along (buildings, lamp posts, fences, parked and moving cars); trees over 690-770 m, where GNSS is float (the route-only version's 40 s float window at 500 s)."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 30
  static_end_s: 10
  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  # A driven vehicle's speed varies (7.9 % on the Wuhan RTK track's straights); at a constant speed a monocular
  # camera with an IMU cannot observe the scale (doc/scenario_schema.md, speed_variation).
  speed_variation: {fraction: 0.1}
  segments:
    - {type: straight, length_m: 300, speed_mps: 1.5}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 200, speed_mps: 1.5}
    - {type: arc, radius_m: 8, angle_deg: -90, speed_mps: 1.5}
    - {type: straight, length_m: 250, speed_mps: 1.5}
    - {type: stop, duration_s: 10}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 300, speed_mps: 1.5}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 200, speed_mps: 1.5}
    - {type: arc, radius_m: 8, angle_deg: -90, speed_mps: 1.5}
    - {type: straight, length_m: 213, speed_mps: 1.5}
terrain:
  features:
    - {type: bump, at_m: 80, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 260, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 420, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 610, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 800, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 1010, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 1200, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 1400, length_m: 0.5, height_m: 0.05}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  imu_height_m: 0.3
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
world:
  clear_corridor_m: 2.5
  environments:
    - {type: campus, from_m: 0, to_m: 690, canopy: false}
    - {type: campus, from_m: 690, to_m: 770, canopy: true, canopy_gnss: float}
    - {type: campus, from_m: 770, to_m: 1530, canopy: false}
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
