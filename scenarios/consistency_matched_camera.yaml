# Stands for: Consistency check of the camera modes (NEES against chi-square bounds with matched IMU and GNSS noise),
# not a paper experiment. ci_camera (the rendered campus avenue, same frames) with the IMU truth equal to the
# assumed profile (icgvins on both sides: no scale factor, misalignment or g-sensitivity) and GNSS white only, with
# the sigma it reports, as consistency_matched.yaml is for GNSS/INS. The camera's errors are the rendered frames'
# own (tracking noise, wrong observations near depth edges): nothing in the image is matched by construction.
# Run with the profile's accel-bias prior: gvins montecarlo scenarios/consistency_matched_camera.yaml --mode gvins
#   --runs 20 --config tools/consistency/matched_accel_prior.yaml (doc/visual_estimator.md "Consistency").
name: consistency_matched_camera
description: "Consistency check of the camera modes, not a paper experiment. ci_camera with matched IMU and GNSS noise: the position and attitude NEES must lie inside their chi-square bounds (about 60 s)."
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
    truth: {profile: icgvins}
    assumed: {profile: icgvins}
  gnss:
    states:
      fixed: {white_h_m: 0.00707, white_v_m: 0.01414, gm_h_m: 0.0, gm_v_m: 0.0, gm_tau_s: 60}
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
