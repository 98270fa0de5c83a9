# Stands for: Real route: replay of a recorded 1616 s vehicle track (not a paper experiment), GNSS/INS. Bounds:
# scenarios/bounds/wuhan_replay.MODE.yaml (doc/scenario_library.md).
# Replay of the recorded 1616 s Wuhan vehicle track (13.3 km driven, up to 13.4 m/s) through the pure-pursuit driver.
# start_time.sow_s = first recorded SOW (357473) - static_start_s, so simulated and recorded SOW agree.
# The file is referenced, not shipped: relative paths resolve against the repository root, and when the file
# is not there the loader also looks in $GVINS_DATA_DIR.
name: wuhan_replay
description: "Real route: replay of a recorded 1616 s vehicle track (not a paper experiment), GNSS/INS. Replay of ../shared/data/wuhan_rtk_1616s.pos (1 Hz RTK of a car in Wuhan) with an ADIS16465 IMU."
origin: {lat_deg: 30.4604325443, lon_deg: 114.4725046685, h_m: 23.0}
start_time: {gps_week: 2200, sow_s: 357453}
seeds: {scenario: 1}
route:
  type: replay
  file: ../shared/data/wuhan_rtk_1616s.pos
  min_spacing_m: 2.0
  static_start_s: 20
  static_end_s: 10
  lookahead_min_m: 4.0
  lookahead_time_s: 0.8
  limits: {max_accel_mps2: 3.0, max_jerk_mps3: 3.0, max_yaw_rate_dps: 45, max_yaw_accel_dps2: 60, max_lateral_accel_mps2: 4.0}
vehicle:
  wheelbase_m: 2.7
  track_m: 1.6
  antenna_lever_b_m: [-0.37, 0.008, -1.2]
  odometer_lever_b_m: [-1.3, 0.0, 0.3]
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss: {}
  odometer: {enabled: true}
