# The shipped FOPID-P tune (scripts/tune-shipped.sh; docs/tuning.md, "The
# FOPID-P from the tuned PID"): every axis starts as the tuned PID (start: pid:
# lambda = mu = 1, K_pred = 0, the same law), with its flow sharing, and the
# FOPID-P's six gains are searched on the axes the PID's third stage tuned, with
# that stage's objective. The other axes stay the PID's.
tuning:
  start: pid
  free_axes: [slew, luff, extension]
  objective:
    weights: {overshoot: 1, scenario_iae: 4, bound_excess: 10}
    bound_ratio: 1.35
    hold_on_s: 30
  randomisation: {trials: 6}
  optimiser: {sigma: 0.08, generations: 25, population: 16, local_evaluations: 100}
