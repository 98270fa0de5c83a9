# Stands for: Stress cases darkness and camera blackout together (the tunnel of the paper's experiment-1), figure
# version. Bounds: scenarios/bounds/tunnel_camera.MODE.yaml (doc/scenario_library.md).
# Issue 6 figure (degenerated scenes): the end of the corridor with identical windows (repetitive texture, x < 150 m),
# the entry into the dark tunnel (x = 150..260 m, light zone factor 0.06, auto-exposure on), 1 s of black frames
# inside it (no features at all: tracking must reset cleanly) and the exit into the open (x > 260 m) of
# scenes/corridor_tunnel. 10 s static at x = 110 m, then 190 m north along y = 0 at up to 6 m/s, 3 s static; GNSS
# is lost in the tunnel (about 20..38 s). About 50 s; frames are used from 9 s on (about 410).
name: tunnel_camera
description: "Stress cases darkness and camera blackout together (the tunnel of the paper's experiment-1), figure version. Corridor (repetitive windows) into a dark tunnel and out at 6 m/s, black frames inside, forward camera 640x512 at 10 Hz (about 50 s)."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 10
  static_end_s: 3
  initial_heading_deg: 0
  start_ned_m: [110, 0, 0]
  limits: {max_accel_mps2: 1.0, max_jerk_mps3: 1.0, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 190, speed_mps: 6.0}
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
      - {start_s: 21, length_s: 18}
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
    faults: {black: [[29.0, 30.0]]}
    dynamic_level: mid
