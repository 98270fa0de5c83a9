# Stored Monte Carlo distribution of scenarios/corridor_tunnel.yaml in mode gins, and the accuracy bounds
# derived from it (rule: max*1.5). gvins scenario and the CI scenario tests read their bounds from here.
# Written by gvins montecarlo --derive-bounds; do not edit: regenerate with tools/regenerate_bounds.sh
# (doc/scenario_library.md).
scenario: corridor_tunnel
scenario_file: corridor_tunnel.yaml
scenario_hash: "fnv1a64:e589cdf149b02db7"
mode: gins
rule: "max*1.5"
commit: "7c51d7aef51b"
date: "2026-12-24"
seeds: [1, 2, 3]
values:  # per metric, one value per seed in the order of seeds
  are_deg: [0.0743709669, 0.101757365, 0.106215167]
  ate_m: [0.0777383079, 0.104340925, 0.0876149714]
  horiz_rms_m: [0.0663510757, 0.0884655128, 0.0637315559]
  max_position_error_m: [0.545537419, 0.743594025, 0.404369689]
  outage_drift_rms_m: [0.360557857, 0.12474894, 0.130183707]
  pitch_rms_deg: [0.00975826093, 0.0264176719, 0.02818518]
  roll_rms_deg: [0.0151582243, 0.00828747822, 0.0154636089]
  rre_100m_deg: [0.0754336223, 0.0600748377, 0.0874379502]
  rre_150m_deg: [0.0836540923, 0.0725908053, 0.10154602]
  rre_200m_deg: [0.0868816325, 0.0784372202, 0.107851986]
  rre_50m_deg: [0.0582578306, 0.044773976, 0.0587345793]
  rte_100m_percent: [0.182517451, 0.172824647, 0.183428997]
  rte_150m_percent: [0.149346815, 0.145459702, 0.137410447]
  rte_200m_percent: [0.130959147, 0.133233609, 0.11276019]
  rte_50m_percent: [0.22672892, 0.235596969, 0.262908612]
  yaw_rms_deg: [0.0721527468, 0.0979180592, 0.101232408]
bounds:  # max*1.5 of the values above
  are_deg: 0.159323
  ate_m: 0.156512
  horiz_rms_m: 0.132699
  max_position_error_m: 1.1154
  outage_drift_rms_m: 0.540837
  pitch_rms_deg: 0.0422778
  roll_rms_deg: 0.0231955
  rre_100m_deg: 0.131157
  rre_150m_deg: 0.15232
  rre_200m_deg: 0.161778
  rre_50m_deg: 0.0881019
  rte_100m_percent: 0.275144
  rte_150m_percent: 0.224021
  rte_200m_percent: 0.199851
  rte_50m_percent: 0.394363
  yaw_rms_deg: 0.151849
