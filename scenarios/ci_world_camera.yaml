# Stands for: CI version of the paper's camera experiments on a generated world (IC-GVINS mode): a turn, a speed
# bump and tree canopy over GNSS. Bounds: scenarios/bounds/ci_world_camera.gvins.yaml (doc/scenario_library.md).
# CI: the world is generated along the route (world: below, doc/world_generator.md; cached at first use): a campus
# stretch (buildings, trees whose canopy degrades GNSS to float there, parked and moving cars, lamp posts, fences)
# for the first 60 m with a 6 cm speed bump across the road at 30 m, a 90° right turn (radius 12 m), then a playground
# (a mound, crates and posts). 15 s static, 60 m at 2 m/s, the turn at 1.5 m/s, 45 m at 2 m/s, 8 s static
# (about 90 s). 640x512 at 10 Hz; the IMU 0.3 m above the ground, the camera 1.2 m above the IMU, looking ahead.
name: ci_world_camera
description: "CI version of the paper's camera experiments on a generated world (IC-GVINS mode): campus then playground along a route with a 90 deg turn and a speed bump, GNSS float under the campus canopy, forward camera 640x512 at 10 Hz (about 90 s)."
origin: {lat_deg: 30.4604325443, lon_deg: 114.4725046685, h_m: 23.0}
start_time: {gps_week: 2200, sow_s: 357473}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 15
  static_end_s: 8
  initial_heading_deg: 0
  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 60, speed_mps: 2.0}
    - {type: arc, radius_m: 12, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 45, speed_mps: 2.0}
terrain:
  features:
    - {type: bump, at_m: 30, length_m: 0.5, height_m: 0.06}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  imu_height_m: 0.3
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
world:
  clear_corridor_m: 2.5
  environments:
    - {type: campus, from_m: 0, to_m: 62}
    - {type: playground, from_m: 62, to_m: 123}
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss:
    states:
      fixed: {white_h_m: 0.005, white_v_m: 0.01, gm_h_m: 0.005, gm_v_m: 0.01, gm_tau_s: 60}
  odometer: {enabled: true, in_imu: false, rate_hz: 50}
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
