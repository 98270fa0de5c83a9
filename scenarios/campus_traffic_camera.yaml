# Stands for: Stress case heavy traffic, the faster figure version (ci_traffic is the CI one). Bounds:
# scenarios/bounds/campus_traffic_camera.MODE.yaml (doc/scenario_library.md).
# Issue 6 figure (moving objects rejected before triangulation): the campus avenue (scenes/campus/scene.yaml) with
# all its traffic (dynamic_level high: every car, cyclist and pedestrian). Centre line between the two car lanes
# (y = +-3.5 m, both directions), 10 s static at x = -100 m, then 140 m north at up to 6 m/s, 4 s static. About
# 44 s; frames are used from 9 s on (about 350).
name: campus_traffic_camera
description: "Stress case heavy traffic, the faster figure version (ci_traffic is the CI one). Campus avenue in heavy traffic at 6 m/s, forward camera 640x512 at 10 Hz, ADIS16465 IMU, RTK (about 44 s)."
origin: {lat_deg: 30.4604325443, lon_deg: 114.4725046685, h_m: 23.0}
start_time: {gps_week: 2200, sow_s: 357473}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 10
  static_end_s: 4
  initial_heading_deg: 0
  start_ned_m: [-100, 0, 0]
  limits: {max_accel_mps2: 1.0, max_jerk_mps3: 1.0, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 140, speed_mps: 6.0}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  imu_height_m: 0.3
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
scene: scenes/campus/scene.yaml
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss: {}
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
    dynamic_level: high
