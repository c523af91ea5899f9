# The paper's Table 1 gains, on every axis. joint_controller.fmu has them as
# defaults; this file makes them explicit (gains_file parameter).
pid:
  default: {kp: 1.0, ki: 3.0, kd: 0.0737}
fopid_p:
  default: {kp: 5.98, ki: 4.38, kd: 0.088, lambda: 1.03, mu: 1.47}
