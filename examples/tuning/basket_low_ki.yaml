# The shipped PID tune's fourth stage (scripts/tune-shipped.sh; docs/tuning.md,
# "A fourth stage: the basket's integral"): on top of the third, the basket's
# gains again, with K_i free down to 0.001 instead of the default 0.1 (the
# second stage left it at that bound). A basket hunts in its stiction under
# integral action; 30 s after the step, a FOPID-P equal to the third stage's
# PID but for the slew's K_i (-1 %) and the luff's K_d (-4 %) already moved
# the worst held-out basket from 0.76 to 1.0 mrad RMS.
tuning:
  free:
    kp: {low: 0.05, high: 100, axes: [basket]}
    ki: {low: 0.001, high: 100, axes: [basket]}
    kd: {low: 1e-4, high: 10, axes: [basket]}
  objective:
    weights: {overshoot: 1, scenario_iae: 4, bound_excess: 10}
    bound_ratio: 1.35
    hold_on_s: 30
  randomisation: {trials: 6}
  optimiser: {sigma: 0.08, generations: 10, population: 12, local_evaluations: 50}
