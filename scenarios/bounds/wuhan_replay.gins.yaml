# Stored Monte Carlo distribution of scenarios/wuhan_replay.yaml in mode gins, and the accuracy bounds
# derived from it (rule: max*1.5). gvins scenario and the CI scenario tests read their bounds from here.
# Written by gvins montecarlo --derive-bounds; do not edit: regenerate with tools/regenerate_bounds.sh
# (doc/scenario_library.md).
scenario: wuhan_replay
scenario_file: wuhan_replay.yaml
scenario_hash: "fnv1a64:3bdcdf026c0732f8"
mode: gins
rule: "max*1.5"
commit: "2403bd941873"
date: "2026-12-24"
seeds: [1, 2, 3]
values:  # per metric, one value per seed in the order of seeds
  are_deg: [0.0381645847, 0.0430813453, 0.0426932855]
  ate_m: [0.0174479643, 0.0168807899, 0.017166685]
  horiz_rms_m: [0.0101757165, 0.0096514204, 0.0103788442]
  max_position_error_m: [0.048582417, 0.0475942175, 0.0703658213]
  pitch_rms_deg: [0.0081456464, 0.0276942683, 0.0208258056]
  roll_rms_deg: [0.0212855418, 0.0110394306, 0.0133887052]
  rre_100m_deg: [0.0315776187, 0.0343328492, 0.0298002964]
  rre_150m_deg: [0.0349300036, 0.0390706227, 0.0343298676]
  rre_200m_deg: [0.0366256875, 0.0421670331, 0.0365039978]
  rre_50m_deg: [0.0245304622, 0.0262532009, 0.023336172]
  rte_100m_percent: [0.0477552741, 0.0655151327, 0.0548159548]
  rte_150m_percent: [0.0465113494, 0.0629810351, 0.0528244194]
  rte_200m_percent: [0.0457730321, 0.0603784499, 0.0509953697]
  rte_50m_percent: [0.0537413354, 0.0730908795, 0.063286982]
  yaw_rms_deg: [0.0306120564, 0.0310992644, 0.0347810171]
bounds:  # max*1.5 of the values above
  are_deg: 0.0646221
  ate_m: 0.026172
  horiz_rms_m: 0.0155683
  max_position_error_m: 0.105549
  pitch_rms_deg: 0.0415415
  roll_rms_deg: 0.0319284
  rre_100m_deg: 0.0514993
  rre_150m_deg: 0.058606
  rre_200m_deg: 0.0632506
  rre_50m_deg: 0.0393799
  rte_100m_percent: 0.0982727
  rte_150m_percent: 0.0944716
  rte_200m_percent: 0.0905677
  rte_50m_percent: 0.109637
  yaw_rms_deg: 0.0521716
