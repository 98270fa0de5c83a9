# Stored Monte Carlo distribution of scenarios/open_sky_loop.yaml in mode gins, and the accuracy bounds
# derived from it (rule: max*1.5). gvins scenario and the CI scenario tests read their bounds from here.
# Written by gvins montecarlo --derive-bounds; do not edit: regenerate with tools/regenerate_bounds.sh
# (doc/scenario_library.md).
scenario: open_sky_loop
scenario_file: open_sky_loop.yaml
scenario_hash: "fnv1a64:61ce8858b52b3712"
mode: gins
rule: "max*1.5"
commit: "7c51d7aef51b"
date: "2026-12-24"
seeds: [1, 2, 3]
values:  # per metric, one value per seed in the order of seeds
  are_deg: [0.0598397953, 0.0901354747, 0.0649843805]
  ate_m: [0.0171436793, 0.017346805, 0.0166761793]
  horiz_rms_m: [0.010044782, 0.00929964923, 0.0103546084]
  max_position_error_m: [0.0470057695, 0.0520627304, 0.0511983003]
  pitch_rms_deg: [0.00812912724, 0.0273551273, 0.0237929286]
  roll_rms_deg: [0.0217670688, 0.00677483463, 0.0142434211]
  rre_100m_deg: [0.0450721109, 0.0625730787, 0.0480906229]
  rre_150m_deg: [0.0519839021, 0.0759740399, 0.0597387115]
  rre_200m_deg: [0.0563558343, 0.0836896679, 0.070222516]
  rre_50m_deg: [0.0344545894, 0.042003418, 0.0328462831]
  rte_100m_percent: [0.0614101568, 0.114463301, 0.0889122636]
  rte_150m_percent: [0.0601781977, 0.112857476, 0.0870865134]
  rte_200m_percent: [0.058908651, 0.111621299, 0.0853673754]
  rte_50m_percent: [0.071184289, 0.119730785, 0.0952643587]
  yaw_rms_deg: [0.0551442904, 0.085616192, 0.0587695994]
bounds:  # max*1.5 of the values above
  are_deg: 0.135204
  ate_m: 0.0260203
  horiz_rms_m: 0.015532
  max_position_error_m: 0.0780941
  pitch_rms_deg: 0.0410327
  roll_rms_deg: 0.0326507
  rre_100m_deg: 0.0938597
  rre_150m_deg: 0.113962
  rre_200m_deg: 0.125535
  rre_50m_deg: 0.0630052
  rte_100m_percent: 0.171695
  rte_150m_percent: 0.169287
  rte_200m_percent: 0.167432
  rte_50m_percent: 0.179597
  yaw_rms_deg: 0.128425
