# Re-tune a few axes on top of an existing tune, for either algorithm: the
# slew's gains and the command clamps (u_max) of the axes that share the pump
# with the extension. Every axis is scored as in the first tune, plus each
# scenario's summed IAE (Table 2's measure; docs/tuning.md). The baseline is
# the scenarios' gains_file:
#   build/default/master/telecosim tune --tuning examples/tuning/slew_and_clamps.yaml \
#     examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml \
#     --set ctrl.gains_file=examples/gains/tuned.yaml --algorithm pid
# On the gains first shipped, tuned without an overshoot weight, this moved
# little (docs/experiments.md, "What limits the tuned step response").
tuning:
  free:
    kp: {low: 0.3, high: 30, axes: [slew]}
    ki: {low: 0.05, high: 10, axes: [slew]}
    kd: {low: 1.0e-4, high: 1, axes: [slew]}
    u_max: {low: 0.2, high: 1, scale: linear, axes: [slew, luff, fork]}
  objective:
    weights: {scenario_iae: 4}
  randomisation: {trials: 6}
  optimiser: {generations: 30, population: 8, local_evaluations: 80}
