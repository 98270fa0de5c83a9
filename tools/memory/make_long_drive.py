#!/usr/bin/env python3
"""Writes tools/memory/long_drive_<N>h.yaml: the circuit of long_drive_3h.yaml (a 2.2 km square driven at 10 m/s,
25 m corners at 5 m/s, a 20 s stop closing every tenth lap) driven for about N hours. Memory-study inputs
(doc/memory.md, tools/measure_montecarlo_memory.sh), not library scenarios.

usage: tools/memory/make_long_drive.py HOURS [HOURS...]
"""
import math
import os
import sys

LAP_S = 12060.0 / 46  # long_drive_3h: 46 laps in 12060 s of data
HERE = os.path.dirname(os.path.abspath(__file__))


def lap(n):
    lines = [f"    # lap {n}"]
    for _ in range(4):
        lines.append("    - {type: straight, length_m: 500, speed_mps: 10.0}")
        lines.append("    - {type: arc, radius_m: 25, angle_deg: 90, speed_mps: 5.0}")
    if n % 10 == 0:
        lines.append("    - {type: stop, duration_s: 20}")
    return lines


def write(hours):
    laps = max(1, math.ceil(hours * 3600.0 / LAP_S))
    name = f"long_drive_{hours:g}h"
    out = [
        f"# Memory study (doc/memory.md; tools/measure_montecarlo_memory.sh), not a library scenario: about {hours:g} h of",
        f"# open-sky GNSS/INS on a 2.2 km circuit driven {laps} times, RTK fixed, ADIS16465-class IMU at 200 Hz, odometer.",
        "# Written by tools/memory/make_long_drive.py (the circuit of long_drive_3h.yaml); a stop closes every tenth lap.",
        f"name: {name}",
        f'description: "Open-sky circuit driven for about {hours:g} h (memory study; RTK fixed, ADIS16465 IMU, odometer)."',
        "origin: {lat_deg: 30.4604325443, lon_deg: 114.4725046685, h_m: 23.0}",
        "start_time: {gps_week: 2200, sow_s: 200000}",
        "seeds: {scenario: 1}",
        "route:",
        "  type: segments",
        "  static_start_s: 20",
        "  static_end_s: 10",
        "  initial_heading_deg: 0",
        "  limits: {max_accel_mps2: 1.0, max_jerk_mps3: 1.0, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}",
        "  segments:",
    ]
    for n in range(1, laps + 1):
        out += lap(n)
    out += [
        "vehicle:",
        "  wheelbase_m: 2.7",
        "  track_m: 1.6",
        "  antenna_lever_b_m: [-0.37, 0.008, -1.2]",
        "  odometer_lever_b_m: [-1.3, 0.0, 0.3]",
        "sensors:",
        "  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}",
        "  gnss:",
        "    states:",
        "      fixed: {white_h_m: 0.005, white_v_m: 0.01, gm_h_m: 0.005, gm_v_m: 0.01, gm_tau_s: 60}",
        "  odometer: {enabled: true, in_imu: false, rate_hz: 50}",
    ]
    path = os.path.join(HERE, name + ".yaml")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")
    print(path)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for h in sys.argv[1:]:
        write(float(h))
