# Stress case "textureless walls", CI version: the corridor of scenes/plain_corridor between untextured 12 m walls on
# fine-grained asphalt (few corners anywhere: the front-end starves), GNSS float between the walls. 10 s static at
# x = -10 m, then 140 m north along y = 0 at up to 4 m/s (between the walls from about 17 s on), 7 s static. Bounds:
# scenarios/bounds/ci_textureless.gvins.yaml (doc/scenario_library.md). About 61 s; 640x512 at 10 Hz.
name: ci_textureless
description: "Stress case textureless walls (CI): a corridor between untextured walls on fine asphalt at 4 m/s, GNSS float inside, forward camera 640x512 at 10 Hz (about 61 s)."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 10
  static_end_s: 7
  initial_heading_deg: 0
  start_ned_m: [-10, 0, 0]
  limits: {max_accel_mps2: 1.0, max_jerk_mps3: 1.0, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 140, speed_mps: 4.0}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  imu_height_m: 0.3
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
scene: scenes/plain_corridor/scene.yaml
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss:
    degraded:
      - {start_s: 18, length_s: 40, state: float}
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
