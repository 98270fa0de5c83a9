# Memory-study input (doc/memory.md, "Camera scenarios"), not a library scenario: no bounds. The camera, sensors and
# scene of scenarios/ci_camera.yaml; the route drives the avenue's 45 m north, turns (4 m radius) and comes back,
# 12 times: about 10 minutes of data and 6000 frames (320 kB each in a render cache: about 2 GB).
name: long_camera_10min
description: "Memory-study input: the camera of ci_camera driven back and forth on the campus avenue for about 10 minutes."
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
    # lap 1
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    # lap 2
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    # lap 3
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    # lap 4
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    # lap 5
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    # lap 6
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    # lap 7
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    # lap 8
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    # lap 9
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    # lap 10
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    # lap 11
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    # lap 12
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
    - {type: straight, length_m: 40, speed_mps: 3.0}
    - {type: arc, radius_m: 3, angle_deg: -180, speed_mps: 1.2}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  imu_height_m: 0.3
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
scene: ../scenes/campus/scene.yaml  # relative to the folder above this file, as scenarios/ do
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
