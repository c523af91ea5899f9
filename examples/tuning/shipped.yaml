# The shipped tune's settings (scripts/tune-shipped.sh; docs/experiments.md,
# "Tuned gains"): the defaults plus an overshoot weight. Without it both
# tunes chose slews whose integral winds up on the slow approach: they
# overshot a 0.2 rad step by 42-60 mrad and crept back for 20 s.
tuning:
  objective:
    weights: {overshoot: 1}
  randomisation: {trials: 6}
  optimiser: {generations: 100, population: 16, local_evaluations: 200}
