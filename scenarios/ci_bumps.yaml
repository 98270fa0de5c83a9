# Stands for: Stress case speed bumps and potholes, CI version (the bumps of the paper's experiment-3b, GNSS/INS with
# a consumer IMU). Bounds: scenarios/bounds/ci_bumps.MODE.yaml (doc/scenario_library.md).
name: ci_bumps
description: "Stress case speed bumps and potholes, CI version (the bumps of the paper's experiment-3b, GNSS/INS with a consumer IMU). Speed bumps and potholes on a short campus road with a consumer IMU (about 90 s)."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 15
  static_end_s: 5
  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 40, speed_mps: 1.5}
    - {type: stop, duration_s: 5}
    - {type: arc, radius_m: 8, angle_deg: -120, speed_mps: 1.5}
    - {type: straight, length_m: 35, speed_mps: 1.8}
terrain:
  features:
    - {type: bump, at_m: 12, length_m: 0.5, height_m: 0.06}
    - {type: pothole, at_m: 25, length_m: 0.4, depth_m: 0.04, side: left}
    - {type: bump, at_m: 60, length_m: 0.5, height_m: 0.06}
    - {type: pothole, at_m: 80, length_m: 0.4, depth_m: 0.03, side: right}
  vibration: {amplitude_m: 0.0002, frequency_hz: 12}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
sensors:
  imu: {rate_hz: 200, truth: {profile: icm20602}, assumed: {profile: icgvins, arw_deg_per_sqrt_hr: 0.2, vrw_m_per_s_per_sqrt_hr: 0.2}}
  gnss: {}
  odometer: {enabled: true}
