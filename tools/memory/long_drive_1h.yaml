# Memory study (doc/memory.md; tools/measure_montecarlo_memory.sh), not a library scenario: about 1 h of
# open-sky GNSS/INS on a 2.2 km circuit driven 14 times, RTK fixed, ADIS16465-class IMU at 200 Hz, odometer.
# Written by tools/memory/make_long_drive.py (the circuit of long_drive_3h.yaml); a stop closes every tenth lap.
name: long_drive_1h
description: "Open-sky circuit driven for about 1 h (memory study; RTK fixed, ADIS16465 IMU, odometer)."
origin: {lat_deg: 30.4604325443, lon_deg: 114.4725046685, h_m: 23.0}
start_time: {gps_week: 2200, sow_s: 200000}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 20
  static_end_s: 10
  initial_heading_deg: 0
  limits: {max_accel_mps2: 1.0, max_jerk_mps3: 1.0, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    # lap 1
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 2
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 3
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 4
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 5
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 6
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 7
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 8
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 9
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 10
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 11
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 12
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 13
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 14
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
vehicle:
  wheelbase_m: 2.7
  track_m: 1.6
  antenna_lever_b_m: [-0.37, 0.008, -1.2]
  odometer_lever_b_m: [-1.3, 0.0, 0.3]
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss:
    states:
      fixed: {white_h_m: 0.005, white_v_m: 0.01, gm_h_m: 0.005, gm_v_m: 0.01, gm_tau_s: 60}
  odometer: {enabled: true, in_imu: false, rate_hz: 50}
