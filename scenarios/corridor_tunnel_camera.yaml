# Stands for: Shortened camera analog of the paper's experiment-1 (repetitive corridor, dark tunnel; 410 m of the
# paper's 1151 m). Bounds: scenarios/bounds/corridor_tunnel_camera.MODE.yaml (doc/scenario_library.md).
# Issue 6 figure (degenerated scenes), the whole of scenes/corridor_tunnel: 150 m of corridor between walls with
# identical windows (repetitive texture; side corridor at x = 100..106 m), the dark tunnel (x = 150..260 m, light
# zone factor 0.06, auto-exposure on) with 1 s of black frames inside (about x = 205 m), and the open ground to
# x = 400 m. 10 s static at x = -10 m, then 410 m north along y = 0 at up to 4 m/s, 3 s static; GNSS RTK at the
# start (the INS initializes its heading from it), float from x = 40 m,
# lost in the tunnel. About 118 s; frames from 9 s on (about 1150). A figure, too long for CI (tunnel_camera.yaml
# is the CI cut around the tunnel entry).
name: corridor_tunnel_camera
description: "Shortened camera analog of the paper's experiment-1 (repetitive corridor, dark tunnel; 410 m of the paper's 1151 m). Whole corridor (repetitive windows), dark tunnel with black frames, open ground at 4 m/s, forward camera 640x512 at 10 Hz (about 118 s)."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 10
  static_end_s: 3
  initial_heading_deg: 0
  start_ned_m: [-10, 0, 0]
  limits: {max_accel_mps2: 1.0, max_jerk_mps3: 1.0, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 410, speed_mps: 4.0}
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
    degraded:
      - {start_s: 25, length_s: 25, state: float}
    outages:
      - {start_s: 50, length_s: 32}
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
    T_b_c: {translation: [0.1, 0.0, -1.2], rpy_deg: [90, 0, 90]}
    photometric: {exposure_ms: 6, auto_exposure: true}
    faults: {black: [[66.0, 67.0]]}
    dynamic_level: mid
