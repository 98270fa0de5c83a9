# The install test's dataset (tests/install/embed_estimator_test.sh): ci_gins cut to about 40 s.
# 10 s static, a straight, a right turn, a straight, 3 s static; RTK fixed, ADIS16465-class IMU, odometer.
name: install_embed_short
description: "Short GNSS/INS/odometer run for the install test (about 40 s)."
origin: {lat_deg: 30.4604325443, lon_deg: 114.4725046685, h_m: 23.0}
start_time: {gps_week: 2200, sow_s: 357473}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 10
  static_end_s: 3
  initial_heading_deg: 30
  limits: {max_accel_mps2: 0.8, max_jerk_mps3: 0.8, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 20, speed_mps: 2.0}
    - {type: arc, radius_m: 6, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 15, speed_mps: 2.0}
vehicle:
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
sensors:
  imu:
    rate_hz: 200
    truth: {profile: adis16465}
    assumed: {profile: icgvins}
  gnss:
    states:
      fixed: {white_h_m: 0.005, white_v_m: 0.01, gm_h_m: 0.005, gm_v_m: 0.01, gm_tau_s: 60}
  odometer: {enabled: true, in_imu: false, rate_hz: 50}
