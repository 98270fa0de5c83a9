# Stands for: Analog of the paper's Fig. 11 (INS aiding over the speed bumps of experiment-3b), camera figure
# scenario. Bounds: scenarios/bounds/bumps_camera.MODE.yaml (doc/scenario_library.md).
# Issue 6 figure (paper Fig. 11, INS-aiding ablation): speed bumps on the campus avenue (scenes/campus/scene.yaml)
# with a forward camera and a consumer IMU. Centre line (between the car lanes y = +-3.5 m), 10 s static at
# x = -110 m, then 130 m north at up to 4 m/s over six 8 cm speed bumps (every 18 m from s = 30 m; each pitches the
# 0.6 m wheelbase by up to 7.6 deg and back, twice: front and rear axle), 4 s static. About 51 s;
# frames are used from 9 s on (about 420).
# The bumps move the truth (and so the camera) but are not part of the rendered scene (doc/scenario_schema.md).
name: bumps_camera
description: "Analog of the paper's Fig. 11 (INS aiding over the speed bumps of experiment-3b), camera figure scenario. Campus avenue over six speed bumps at 4 m/s, forward camera 640x512 at 10 Hz, ICM20602 IMU, RTK (about 51 s)."
origin: {lat_deg: 30.4604325443, lon_deg: 114.4725046685, h_m: 23.0}
start_time: {gps_week: 2200, sow_s: 357473}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 10
  static_end_s: 4
  initial_heading_deg: 0
  start_ned_m: [-110, 0, 0]
  limits: {max_accel_mps2: 1.0, max_jerk_mps3: 1.0, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 130, speed_mps: 4.0}
terrain:
  features:
    - {type: bump, at_m: 30, length_m: 0.5, height_m: 0.08}
    - {type: bump, at_m: 48, length_m: 0.5, height_m: 0.08}
    - {type: bump, at_m: 66, length_m: 0.5, height_m: 0.08}
    - {type: bump, at_m: 84, length_m: 0.5, height_m: 0.08}
    - {type: bump, at_m: 102, length_m: 0.5, height_m: 0.08}
    - {type: bump, at_m: 120, length_m: 0.5, height_m: 0.08}
  vibration: {amplitude_m: 0.0002, frequency_hz: 12}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  imu_height_m: 0.3
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
scene: scenes/campus/scene.yaml
sensors:
  imu: {rate_hz: 200, truth: {profile: icm20602}, assumed: {profile: icgvins, arw_deg_per_sqrt_hr: 0.2, vrw_m_per_s_per_sqrt_hr: 0.2}}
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
    # Camera z forward = body x, camera x right = body y, camera y down = body z; 1.5 m above the ground.
    T_b_c: {translation: [0.1, 0.0, -1.2], rpy_deg: [90, 0, 90]}
    photometric: {exposure_ms: 6, auto_exposure: true}
    dynamic_level: low
