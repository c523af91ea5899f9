# The shipped tune's second stage (scripts/tune-shipped.sh; docs/tuning.md,
# "Holding axes"): the basket's gains again, on top of the first stage, with
# every run held on 40 s past its scenario. No scenario moves the basket; it
# holds while the other axes move the panel. In the first stage's 5 s hold a
# 1000 kg panel still knocks the basket about in its backlash whatever its
# gains, so that stage cannot tell a basket that settles from one that keeps
# hunting: both tunes chose basket gains that hunted for good (PID: stiction
# hunting of +-20 mrad that grows for a minute; FOPID-P: 2-3 mrad). 40 s later
# the sway has died out unless the basket's own controller sustains it.
#   build/default/master/telecosim tune --tuning examples/tuning/basket_hold.yaml \
#     examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml \
#     --set ctrl.gains_file=examples/gains/tuned.yaml --gains-out examples/gains/tuned.yaml \
#     --algorithm fopid_p
# Every axis is scored as in the first stage.
tuning:
  free_axes: [basket]       # the algorithm's default free gains, on the basket only
  objective:
    weights: {overshoot: 1}
    hold_on_s: 40
  randomisation: {trials: 6}
  # A wide first step: the first stage's basket gains are far from the
  # settling ones (FOPID-P K_p 17 against 0.1).
  optimiser: {sigma: 0.4, generations: 12, population: 8, local: none}
