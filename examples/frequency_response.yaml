# Frequency response of the luff loop: a 0.05 rad sine around 0.3 rad.
# `telecosim freqresp` sets the frequency and the duration per point:
#   build/default/master/telecosim freqresp examples/frequency_response.yaml \
#     --frequency-parameter ref.signal.luff.frequency_hz --input ref.ref.luff \
#     --output plant.q.luff --frequencies 0.02,0.05,0.1,0.2,0.5,1 --out results/bode.csv
simulation:
  stop_time_s: 60
  step_size_s: 0.01
  order: [ref, plant, ctrl]
components:
  ref:
    fmu: ../build/default/fmus/reference.fmu
    parameters:
      signal.luff.kind: sine
      signal.luff.offset: 0.3
      signal.luff.amplitude: 0.05
      signal.luff.frequency_hz: 0.1
      signal.extension.offset: 2.0
      signal.fork.offset: -0.3
      signal.winch.offset: 1.0
  ctrl:
    fmu: ../build/default/fmus/joint_controller.fmu
    parameters: {algorithm: fopid_p, gains_file: gains/table1.yaml}
  plant:
    fmu: ../build/default/fmus/telehandler_twin.fmu
connections:
  - ref.ref.* -> ctrl.ref.*
  - ctrl.cmd.* -> plant.cmd.*
  - plant.q.* -> ctrl.q.*
record:
  file: ../results/frequency_response.csv
  variables: [ref.ref.luff, plant.q.luff]
