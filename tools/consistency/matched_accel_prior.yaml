# Estimator settings for the matched-noise consistency checks (scenarios/consistency_matched*.yaml): the initial
# accelerometer-bias prior at the icgvins profile's own bias sigma (50 mGal) instead of the 2000 mGal default, which
# is meant to cover the turn-on bias of any consumer MEMS and so keeps roll and pitch under-confident for the first
# ~20 s (doc/gins_estimator.md "Matched noise").
estimator:
  init: {accel_bias_std_mgal: 50}
