# Tuned pid gains (telecosim tune; docs/tuning.md), produced by:
#   build/default/master/telecosim tune --tuning examples/tuning/shipped.yaml examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --output-dir results/tune --gains-out examples/gains/tuned.yaml --algorithm pid
# objective (training, 6 trials): 411.773 -> 16.7204 in 1780 evaluations
# then re-tuned on top of them by:
#   build/default/master/telecosim tune --tuning examples/tuning/long_hold.yaml examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --set ctrl.gains_file=examples/gains/tuned.yaml --output-dir results/tune/long_hold --gains-out examples/gains/tuned.yaml --algorithm pid
# objective (training, 6 trials): 27.0161 -> 14.2286 in 168 evaluations
# then re-tuned on top of them by:
#   build/default/master/telecosim tune --tuning examples/tuning/flow_sharing.yaml examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --output-dir results/tune/flow_sharing --gains-out examples/gains/tuned.yaml --set ctrl.gains_file=examples/gains/tuned.yaml --algorithm pid
# objective (training, 6 trials): 47.1929 -> 41.9181 in 490 evaluations
# then re-tuned on top of them by:
#   build/default/master/telecosim tune --tuning examples/tuning/basket_low_ki.yaml examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --output-dir results/tune/basket --gains-out examples/gains/tuned.yaml --set ctrl.gains_file=examples/gains/tuned.yaml --algorithm pid
# objective (training, 6 trials): 41.9181 -> 41.8893 in 168 evaluations
pid:
  slew: {kp: 2.2915921768646097, ki: 0.10354795312890433, kd: 0.0009707069753402492}
  luff: {kp: 12.686106666963537, ki: 1.7015656153283532, kd: 0.020073928977602965}
  extension: {kp: 11.304617927039443, ki: 33.955187380482684, kd: 0.8079169042559815}
  fork: {kp: 1.2573970093549263, ki: 0.1, kd: 0.33014271336445267}
  basket: {kp: 0.12035232107906775, ki: 0.012569330518399605, kd: 0.2199965418867078}
  crane: {kp: 1, ki: 3, kd: 0.0737}
  winch: {kp: 1.3650733402219695, ki: 2.2145967636037103, kd: 0.004501232888567124}
flow_sharing:
  budget_m3_s: 0.004
  axes:
    slew: {priority: 2}
    luff: {priority: 5}
    extension: {priority: 3}
    fork: {priority: 4}
# Tuned fopid_p gains (telecosim tune; docs/tuning.md), starting as the pid gains, produced by:
#   build/default/master/telecosim tune --tuning examples/tuning/fopid_from_pid.yaml examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --output-dir results/tune/fopid_p --gains-out examples/gains/tuned.yaml --set ctrl.gains_file=examples/gains/tuned.yaml --algorithm fopid_p
# objective (training, 6 trials): 41.8893 -> 41.761 in 175 evaluations
fopid_p:
  slew: {kp: 2.23857227320863, ki: 0.10007358819399742, kd: 0.0009263270747547035, lambda: 0.9977406336783313, mu: 0.9997677480890783, kpred: 0}
  luff: {kp: 12.772369314797654, ki: 1.7278892359683977, kd: 0.019632744453819947, lambda: 0.9987641899258801, mu: 0.999986383851208, kpred: 5.3503435288128126e-05}
  extension: {kp: 11.476020832117104, ki: 34.03543388756646, kd: 0.7820454358690676, lambda: 1.0002266254924115, mu: 1.0004503234486921, kpred: 0}
  fork: {kp: 1.2573970093549263, ki: 0.1, kd: 0.33014271336445267, lambda: 1, mu: 1, kpred: 0}
  basket: {kp: 0.12035232107906775, ki: 0.012569330518399605, kd: 0.2199965418867078, lambda: 1, mu: 1, kpred: 0}
  crane: {kp: 1, ki: 3, kd: 0.0737, lambda: 1, mu: 1, kpred: 0}
  winch: {kp: 1.3650733402219695, ki: 2.2145967636037103, kd: 0.004501232888567124, lambda: 1, mu: 1, kpred: 0}
