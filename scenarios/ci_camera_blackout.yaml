# Stress case "camera blackout", CI version: ci_camera's drive along the campus avenue (scenes/campus) with the camera
# failing while moving: 2 s of black frames (sensor covered or exposure failure: frames arrive, all 0) at 28..30 s
# and 2 s without any frame (driver dropped out) at 36..38 s. Tracking must reset and recover, the estimator must
# carry on with GNSS and IMU. Bounds: scenarios/bounds/ci_camera_blackout.gvins.yaml (doc/scenario_library.md).
# About 60 s; 640x512 at 10 Hz.
name: ci_camera_blackout
description: "Stress case camera blackout (CI): ci_camera's avenue drive with 2 s of black frames and 2 s without frames while moving, RTK, 640x512 at 10 Hz (about 60 s)."
origin: {lat_deg: 30.4604325443, lon_deg: 114.4725046685, h_m: 23.0}
start_time: {gps_week: 2200, sow_s: 357473}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 20
  static_end_s: 12
  initial_heading_deg: 0
  start_ned_m: [-60, 0, 0]
  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 45, speed_mps: 3.0}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  imu_height_m: 0.3
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
scene: scenes/campus/scene.yaml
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
    faults: {black: [[28.0, 30.0]], drops: [[36.0, 38.0]]}
    dynamic_level: low
