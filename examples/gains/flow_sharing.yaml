# Flow sharing for the joint controller (docs/controllers.md, "Flow sharing"),
# with the Table 1 gains: the pump's flow shared out by priority. The holding
# functions first (basket, crane, winch: small flows), then the slew and the
# extension, whose steps lower Table 2's IAE most per litre, then the fork,
# then the luff. The budget, 240 L/min, is above the pump's 200: what the
# valves ask beyond it they share in proportion, as without sharing, so the
# luff is slowed, not stopped, while the slew and the extension move. The
# rated flows are the controller's defaults (the machine class's valves).
#   build/default/master/telecosim compare examples/step_response.yaml \
#     --algorithms pid,fopid_p,pid@examples/gains/flow_sharing.yaml,fopid_p@examples/gains/flow_sharing.yaml
flow_sharing:
  budget_m3_s: 0.004
  axes:
    slew: {priority: 2}
    luff: {priority: 5}
    extension: {priority: 3}
    fork: {priority: 4}
