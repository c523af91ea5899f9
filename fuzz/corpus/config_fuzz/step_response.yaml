# Step response on the telehandler twin (the paper's Fig. 3 and Table 2,
# "Step response"): at 1 s the slew, luff, extension and fork set-points step
# by moderate fractions of their travel; the basket and winch hold. Table 1
# gains (gains/table1.yaml). Compare both controllers:
#   build/default/master/telecosim compare examples/step_response.yaml
simulation:
  stop_time_s: 12
  step_size_s: 0.01
  order: [ref, plant, ctrl]
comparison:
  title: Step response
  paper: {pid: 0.795, fopid_p: 0.573}
components:
  ref:
    fmu: ../build/default/fmus/reference.fmu
    parameters:
      signal.slew.kind: step
      signal.slew.amplitude: 0.2
      signal.slew.start_time_s: 1.0
      signal.luff.kind: step
      signal.luff.offset: 0.3
      signal.luff.amplitude: 0.1
      signal.luff.start_time_s: 1.0
      signal.extension.kind: step
      signal.extension.offset: 2.0
      signal.extension.amplitude: 1.0
      signal.extension.start_time_s: 1.0
      signal.fork.kind: step
      signal.fork.offset: -0.3
      signal.fork.amplitude: -0.1
      signal.fork.start_time_s: 1.0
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
  file: ../results/step_response.csv
  variables: [ref.ref.*, plant.q.*, ctrl.cmd.*, ctrl.saturated.*]
metrics:
  - {name: slew, reference: ref.ref.slew, measured: plant.q.slew, command: ctrl.cmd.slew, saturated: ctrl.saturated.slew}
  - {name: luff, reference: ref.ref.luff, measured: plant.q.luff, command: ctrl.cmd.luff, saturated: ctrl.saturated.luff}
  - {name: extension, reference: ref.ref.extension, measured: plant.q.extension, command: ctrl.cmd.extension, saturated: ctrl.saturated.extension}
  - {name: fork, reference: ref.ref.fork, measured: plant.q.fork, command: ctrl.cmd.fork, saturated: ctrl.saturated.fork}
