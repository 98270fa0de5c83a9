# Stands for: the online camera calibration of IC-GVINS (T_b_c and td estimated in the window) on ci_camera, with
# sensors.yaml off the truth by 2 cm, 0.5 deg and 5 ms (sensors.camera.assumed; the frames are rendered with the truth).
# Bounds: scenarios/bounds/ci_camera_calibration.MODE.yaml (doc/scenario_library.md).
# CI: a forward camera (10 Hz, 640x512) on the centre line of the campus avenue (scenes/campus/scene.yaml), between
# the two car lanes (y = +-3.5 m): 20 s static at x = -60 m, then 45 m north at up to 3 m/s (about 28 s), 12 s static
# (CI scenarios last 60..120 s, tests/simulator/scenario_test.cpp).
# The IMU rides 0.3 m above the ground, the camera 1.2 m above the IMU (1.5 m above the ground), looking north.
name: ci_camera_calibration
description: "Calibration case of the paper's camera experiments (IC-GVINS online T_b_c and td) on ci_camera, with a calibration the estimator must discover: sensors.yaml states T_b_c 2 cm and 0.5 deg and td 5 ms off the truth. Campus avenue drive with a rendered forward camera, RTK fixed, ADIS16465 IMU (about 60 s)."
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
  imu:
    rate_hz: 200
    truth: {profile: adis16465}
    assumed: {profile: icgvins}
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
    # What sensors.yaml states: 2.0 cm off (1.4 cm forward, 1 cm right, 1 cm up), 0.5 deg off (ZYX angles 0.3 deg
    # each: 0.50 deg), td 5 ms later than the truth.
    assumed: {td_ms: 5, T_b_c: {translation: [0.114, 0.01, -1.21], rpy_deg: [90.3, 0.3, 90.3]}}
