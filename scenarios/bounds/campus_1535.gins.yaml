# Stored Monte Carlo distribution of scenarios/campus_1535.yaml in mode gins, and the accuracy bounds
# derived from it (rule: max*1.5). gvins scenario and the CI scenario tests read their bounds from here.
# Written by gvins montecarlo --derive-bounds; do not edit: regenerate with tools/regenerate_bounds.sh
# (doc/scenario_library.md).
scenario: campus_1535
scenario_file: campus_1535.yaml
scenario_hash: "fnv1a64:b0e47e4e4a7d3b03"
mode: gins
rule: "max*1.5"
commit: "7c51d7aef51b"
date: "2026-12-24"
seeds: [1, 2, 3]
values:  # per metric, one value per seed in the order of seeds
  are_deg: [0.0894296358, 0.107046852, 0.0645390781]
  ate_m: [0.045258508, 0.0395993884, 0.086108063]
  horiz_rms_m: [0.0403365967, 0.0348447438, 0.0469213329]
  max_position_error_m: [0.287514183, 0.324490593, 0.654843264]
  pitch_rms_deg: [0.00899586111, 0.0235941809, 0.0249957213]
  roll_rms_deg: [0.0135351037, 0.00850424309, 0.0168397159]
  rre_100m_deg: [0.077396078, 0.0804759413, 0.0541965673]
  rre_150m_deg: [0.0950445097, 0.0961580835, 0.0620491963]
  rre_200m_deg: [0.105155636, 0.105249364, 0.0671165025]
  rre_50m_deg: [0.0499875171, 0.053870182, 0.0387976841]
  rte_100m_percent: [0.134810617, 0.1466665, 0.10993325]
  rte_150m_percent: [0.127067689, 0.135470412, 0.0949796635]
  rte_200m_percent: [0.121515721, 0.127294992, 0.0861300729]
  rte_50m_percent: [0.1557774, 0.168669176, 0.147308087]
  yaw_rms_deg: [0.0879405119, 0.104067275, 0.0570687026]
bounds:  # max*1.5 of the values above
  are_deg: 0.160571
  ate_m: 0.129163
  horiz_rms_m: 0.070382
  max_position_error_m: 0.982265
  pitch_rms_deg: 0.0374936
  roll_rms_deg: 0.0252596
  rre_100m_deg: 0.120714
  rre_150m_deg: 0.144238
  rre_200m_deg: 0.157875
  rre_50m_deg: 0.0808053
  rte_100m_percent: 0.22
  rte_150m_percent: 0.203206
  rte_200m_percent: 0.190943
  rte_50m_percent: 0.253004
  yaw_rms_deg: 0.156101
