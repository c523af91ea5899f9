# The shipped tune's second stage (scripts/tune-shipped.sh; docs/tuning.md,
# "A second stage with a long hold"): on top of the first stage, the gains of
# the two axes whose worst comes after the motion, with every run held on 30 s
# past its scenario (the held-out verdict's sustain_s). The slew's stop swings
# the panel; the basket holds while the panel swings. In the first stage's
# 5 s hold a 1000 kg panel still sways and knocks the basket about in its
# backlash whatever the gains, so that stage penalises a fast slew for sway
# that dies out, and cannot tell a basket that settles from one that keeps
# hunting: both one-stage tunes chose slow slews and basket gains that hunted
# for good (PID: stiction hunting of +-20 mrad, growing for a minute; FOPID-P:
# 2-3 mrad).
#   build/default/master/telecosim tune --tuning examples/tuning/long_hold.yaml \
#     examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml \
#     --set ctrl.gains_file=examples/gains/tuned.yaml --gains-out examples/gains/tuned.yaml \
#     --algorithm fopid_p
# Every axis is scored as in the first stage.
tuning:
  free_axes: [slew, basket]   # the algorithm's default free gains, on these axes only
  objective:
    weights: {overshoot: 1}
    hold_on_s: 30
  randomisation: {trials: 6}
  # A wide first step: the settling basket gains are far from the first
  # stage's (FOPID-P K_p 0.1 against 17).
  optimiser: {sigma: 0.4, generations: 20, population: 8, local: none}
