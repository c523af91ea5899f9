# Tuned pid gains (telecosim tune; docs/tuning.md), produced by:
#   build/default/master/telecosim tune examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --output-dir results/tune --gains-out examples/gains/tuned.yaml --trials 6 --population 16 --generations 100 --local-evaluations 200 --algorithm pid
# objective (training, 6 trials): 620.315 -> 16.6081 in 1771 evaluations
pid:
  slew: {kp: 2.00006, ki: 0.292673, kd: 0.0267073}
  luff: {kp: 10.425, ki: 0.14123, kd: 0.141619}
  extension: {kp: 27.6686, ki: 32.8898, kd: 0.00122597}
  fork: {kp: 3.58325, ki: 0.142851, kd: 0.0020471}
  basket: {kp: 20.0226, ki: 1.67963, kd: 0.808759}
  crane: {kp: 1, ki: 3, kd: 0.0737}
  winch: {kp: 1.61072, ki: 1.0196, kd: 0.270562}
