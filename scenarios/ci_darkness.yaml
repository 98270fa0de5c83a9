# Stress case "darkness", CI version: into the dark tunnel of scenes/corridor_tunnel (x = 150..260 m, light zone
# factor 0.06: auto-exposure runs out of exposure and gain, frames turn dark and noisy) and out into the open, without
# GNSS inside. No black frames (ci_camera_blackout has those): darkness alone. 10 s static at x = 140 m, then 130 m
# north along y = 0 at up to 4 m/s (in the tunnel from about 17 s to 46 s), 9 s static in the open. Bounds: scenarios/bounds/ci_darkness.gvins.yaml
# (doc/scenario_library.md). About 60 s; 640x512 at 10 Hz.
name: ci_darkness
description: "Stress case darkness (CI): through the dark tunnel at 4 m/s without GNSS inside, auto-exposure, forward camera 640x512 at 10 Hz (about 60 s)."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 10
  static_end_s: 9
  initial_heading_deg: 0
  start_ned_m: [140, 0, 0]
  limits: {max_accel_mps2: 1.0, max_jerk_mps3: 1.0, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 130, speed_mps: 4.0}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  imu_height_m: 0.3
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
scene: scenes/corridor_tunnel/scene.yaml
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss:
    outages:
      - {start_s: 17, length_s: 29}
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
    dynamic_level: none
