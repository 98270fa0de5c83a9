# Stored Monte Carlo distribution of scenarios/campus_2554.yaml in mode gins, and the accuracy bounds
# derived from it (rule: max*1.5). gvins scenario and the CI scenario tests read their bounds from here.
# Written by gvins montecarlo --derive-bounds; do not edit: regenerate with tools/regenerate_bounds.sh
# (doc/scenario_library.md).
scenario: campus_2554
scenario_file: campus_2554.yaml
scenario_hash: "fnv1a64:8a9544b77b1df4ee"
mode: gins
rule: "max*1.5"
commit: "7c51d7aef51b"
date: "2026-12-24"
seeds: [1, 2, 3]
values:  # per metric, one value per seed in the order of seeds
  are_deg: [0.0763529116, 0.0924231827, 0.0564607214]
  ate_m: [0.0637653672, 0.0591694141, 0.086975116]
  horiz_rms_m: [0.0467354777, 0.0521546841, 0.0638359247]
  max_position_error_m: [0.468331477, 0.448549161, 0.649640743]
  pitch_rms_deg: [0.0083151962, 0.0283160479, 0.0249383088]
  roll_rms_deg: [0.0147594054, 0.00884406753, 0.0147895361]
  rre_100m_deg: [0.065493066, 0.0716760314, 0.0429033126]
  rre_150m_deg: [0.0792294613, 0.0854314133, 0.0487269235]
  rre_200m_deg: [0.083979317, 0.0910283166, 0.052372943]
  rre_50m_deg: [0.0431443339, 0.0502712922, 0.0329842274]
  rte_100m_percent: [0.112881891, 0.135608567, 0.0996779911]
  rte_150m_percent: [0.103701861, 0.126615453, 0.0856708985]
  rte_200m_percent: [0.0986217509, 0.121694707, 0.0779883808]
  rte_50m_percent: [0.133343213, 0.149957223, 0.121020833]
  yaw_rms_deg: [0.0744498761, 0.0875326058, 0.0484470197]
bounds:  # max*1.5 of the values above
  are_deg: 0.138635
  ate_m: 0.130463
  horiz_rms_m: 0.0957539
  max_position_error_m: 0.974462
  pitch_rms_deg: 0.0424741
  roll_rms_deg: 0.0221844
  rre_100m_deg: 0.107515
  rre_150m_deg: 0.128148
  rre_200m_deg: 0.136543
  rre_50m_deg: 0.075407
  rte_100m_percent: 0.203413
  rte_150m_percent: 0.189924
  rte_200m_percent: 0.182543
  rte_50m_percent: 0.224936
  yaw_rms_deg: 0.131299
