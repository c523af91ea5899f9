# Excitation loops: proportional only, gains low enough that big steps
# saturate the valve (the speed limit) and small ones do not (the valve's
# proportional range), with no integral action to hide friction. kp in
# command per unit of error: slew and basket reach full command at 0.12 and
# 0.1 rad of error, the luff at 0.1 rad, the extension and winch at 0.5 m.
pid:
  default: {kp: 8.0, ki: 0.0, kd: 0.0}
  extension: {kp: 2.0, ki: 0.0, kd: 0.0}
  winch: {kp: 2.0, ki: 0.0, kd: 0.0}
  basket: {kp: 10.0, ki: 0.0, kd: 0.0}
