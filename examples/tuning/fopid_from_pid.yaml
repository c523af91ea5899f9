# The shipped FOPID-P tune (scripts/tune-shipped.sh; docs/tuning.md, "The
# FOPID-P from the tuned PID"): every axis starts as the tuned PID (start: pid:
# lambda = mu = 1, K_pred = 0, the same law, its dead zones included), with its
# flow sharing, and the FOPID-P's six gains of every controlled axis (the crane
# is braked) are polished by BOBYQA alone with the PID's third-stage objective.
# Only the slew, the luff and the extension free: BOBYQA found nothing below the
# PID. A global search instead (CMA-ES, 25 generations of 16, then 100 BOBYQA
# evaluations) found a FOPID-P that wins the disturbance by 34 %, but whose step
# is only 16 % below Table 1's.
tuning:
  start: pid
  free_axes: [slew, luff, extension, fork, basket, winch]
  objective:
    weights: {overshoot: 1, scenario_iae: 4, bound_excess: 10}
    bound_ratio: 1.35
    hold_on_s: 30
  randomisation: {trials: 6}
  optimiser: {global: none, local_evaluations: 400}
