# Step response on the telehandler twin (the paper's Fig. 3, one axis):
# the luff set-point steps by 0.1 rad at 1 s; every other axis holds its
# initial position. Run with either controller:
#   build/default/master/telecosim run examples/step_response.yaml --set ctrl.algorithm=pid
simulation:
  stop_time_s: 12
  step_size_s: 0.01
  order: [ref, plant, ctrl]
components:
  ref:
    fmu: ../build/default/fmus/reference.fmu
    parameters:
      signal.slew.offset: 0.0
      signal.luff.kind: step
      signal.luff.offset: 0.3
      signal.luff.amplitude: 0.1
      signal.luff.start_time_s: 1.0
      signal.extension.offset: 2.0
      signal.fork.offset: -0.3
      signal.winch.offset: 1.0
  ctrl:
    fmu: ../build/default/fmus/joint_controller.fmu
    parameters: {algorithm: fopid_p}
  plant:
    fmu: ../build/default/fmus/telehandler_twin.fmu
connections:
  - ref.ref.* -> ctrl.ref.*
  - ctrl.cmd.* -> plant.cmd.*
  - plant.q.* -> ctrl.q.*
record:
  file: ../results/step_response.csv
  variables: [ref.ref.luff, plant.q.luff, ctrl.cmd.luff, plant.q.extension, plant.q.slew, ctrl.saturated.luff]
metrics:
  - name: luff
    reference: ref.ref.luff
    measured: plant.q.luff
    command: ctrl.cmd.luff
    saturated: ctrl.saturated.luff
