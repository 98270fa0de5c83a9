# Memory study (doc/memory.md; tools/measure_montecarlo_memory.sh), not a library scenario: about 24 h of
# open-sky GNSS/INS on a 2.2 km circuit driven 330 times, RTK fixed, ADIS16465-class IMU at 200 Hz, odometer.
# Written by tools/memory/make_long_drive.py (the circuit of long_drive_3h.yaml); a stop closes every tenth lap.
name: long_drive_24h
description: "Open-sky circuit driven for about 24 h (memory study; RTK fixed, ADIS16465 IMU, odometer)."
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
    # lap 84
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 85
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 86
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 87
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 88
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 89
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 90
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 91
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 92
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 93
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 94
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 95
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 96
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 97
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 98
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 99
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 100
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 101
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 102
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 103
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 104
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 105
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 106
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 107
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 108
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 109
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 110
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 111
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 112
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 113
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 114
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 115
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 116
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 117
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 118
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 119
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 120
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 121
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 122
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 123
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 124
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 125
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 126
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 127
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 128
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 129
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 130
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 131
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 132
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 133
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 134
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 135
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 136
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 137
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 138
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 139
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 140
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 141
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 142
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 143
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 144
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 145
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 146
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 147
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 148
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 149
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 150
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 151
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 152
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 153
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 154
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 155
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 156
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 157
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 158
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 159
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 160
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 161
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 162
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 163
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 164
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 165
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 166
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 167
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 168
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 169
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 170
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 171
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 172
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 173
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 174
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 175
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 176
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 177
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 178
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 179
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 180
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 181
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 182
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 183
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 184
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 185
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 186
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 187
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 188
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 189
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 190
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 191
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 192
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 193
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 194
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 195
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 196
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 197
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 198
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 199
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 200
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 201
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 202
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 203
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 204
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 205
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 206
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 207
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 208
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 209
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 210
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 211
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 212
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 213
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 214
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 215
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 216
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 217
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 218
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 219
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 220
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 221
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 222
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 223
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 224
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 225
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 226
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 227
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 228
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 229
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 230
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 231
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 232
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 233
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 234
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 235
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 236
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 237
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 238
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 239
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 240
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 241
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 242
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 243
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 244
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 245
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 246
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 247
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 248
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 249
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 250
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 251
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 252
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 253
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 254
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 255
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 256
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 257
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 258
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 259
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 260
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 261
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 262
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 263
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 264
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 265
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 266
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 267
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 268
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 269
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 270
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 271
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 272
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 273
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 274
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 275
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 276
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 277
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 278
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 279
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 280
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 281
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 282
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 283
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 284
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 285
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 286
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 287
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 288
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 289
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 290
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 291
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 292
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 293
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 294
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 295
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 296
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 297
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 298
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 299
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 300
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 301
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 302
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 303
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 304
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 305
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 306
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 307
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 308
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 309
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 310
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 311
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 312
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 313
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 314
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 315
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 316
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 317
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 318
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 319
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 320
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
    # lap 321
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 322
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 323
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 324
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 325
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 326
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 327
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 328
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 329
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    # lap 330
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: straight, length_m: 500, speed_mps: 10.0}
    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}
    - {type: stop, duration_s: 20}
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
