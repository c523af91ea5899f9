# The shipped PID tune's third stage (scripts/tune-shipped.sh; docs/tuning.md,
# "A third stage with flow sharing"): on top of the second stage, with the
# controller's flow sharing (examples/gains/flow_sharing.yaml, appended to the
# gains file it starts from), the gains of the three axes the pump's share-out
# moves most, and of the basket, which holds first in the share-out while they
# move. The step's Table 2 sum counts on its own (scenario_iae), and an axis's
# IAE beyond 1.35x its bound is paid for (bound_excess): the luff, served
# last, waits. Every run is held on 30 s, as in the second stage. Freeing the
# fork and the winch as well bought a lower step IAE with cycles on held-out
# disturbances (fork 47 mrad RMS). The basket's gains this stage finds hunt in
# its stiction on some held-out trials (2.0 mrad RMS 30 s after the step):
# scripts/tune-shipped.sh then gives it an integrator dead zone.
tuning:
  free_axes: [slew, luff, extension, basket]
  objective:
    weights: {overshoot: 1, scenario_iae: 4, bound_excess: 10}
    bound_ratio: 1.35
    hold_on_s: 30
  randomisation: {trials: 6}
  optimiser: {sigma: 0.08, generations: 25, population: 16, local_evaluations: 100}
