# Memory study (doc/memory.md; tools/measure_montecarlo_memory.sh), not a library scenario: about 6 h of
# open-sky GNSS/INS on a 2.2 km circuit driven 83 times, RTK fixed, ADIS16465-class IMU at 200 Hz, odometer.
# Written by tools/memory/make_long_drive.py (the circuit of long_drive_3h.yaml); a stop closes every tenth lap.
name: long_drive_6h
description: "Open-sky circuit driven for about 6 h (memory study; RTK fixed, ADIS16465 IMU, odometer)."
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
    # lap 15
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 16
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 17
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 18
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 19
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 20
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 21
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 22
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 23
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 24
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 25
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 26
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 27
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 28
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 29
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 30
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 31
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 32
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 33
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 34
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 35
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 36
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 37
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 38
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 39
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 40
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 41
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 42
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 43
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 44
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 45
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 46
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 47
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 48
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 49
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 50
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 51
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 52
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 53
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 54
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 55
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 56
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 57
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 58
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 59
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 60
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 61
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 62
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 63
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 64
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 65
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 66
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 67
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 68
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 69
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 70
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 71
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 72
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 73
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 74
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 75
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 76
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 77
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 78
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 79
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 80
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 81
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 82
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 83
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
