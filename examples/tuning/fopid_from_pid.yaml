# The shipped FOPID-P tune (scripts/tune-shipped.sh; docs/tuning.md, "The
# FOPID-P from the tuned PID"): every axis starts as the tuned PID (start: pid:
# lambda = mu = 1, K_pred = 0, the same law), with its flow sharing, and the
# FOPID-P's six gains are polished by BOBYQA alone on the axes the PID's third
# stage tuned, with that stage's objective. The other axes stay the PID's.
# A global search instead (CMA-ES, 25 generations of 16, then 100 BOBYQA
# evaluations) found a FOPID-P that wins the disturbance and the variable set
# point by 16-20 %, but whose step is only 19 % below Table 1's.
tuning:
  start: pid
  free_axes: [slew, luff, extension]
  objective:
    weights: {overshoot: 1, scenario_iae: 4, bound_excess: 10}
    bound_ratio: 1.35
    hold_on_s: 30
  randomisation: {trials: 6}
  optimiser: {global: none, local_evaluations: 200}
