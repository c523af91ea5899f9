# Disturbance rejection (the paper's Fig. 4 and Table 2): the machine holds
# its pose and at 2 s an impulse of -1.5e6 N.m for 0.3 s hits the luff joint.
#   build/default/master/telecosim compare examples/disturbance.yaml
simulation:
  stop_time_s: 30
  step_size_s: 0.01
  order: [ref, plant, ctrl]
comparison:
  title: Disturbance rejection
  paper: {pid: 0.945, fopid_p: 0.679}
components:
  ref:
    fmu: ../build/default/fmus/reference.fmu
    parameters:
      signal.luff.offset: 0.3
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
events:
  - {time_s: 2.0, impulse: plant.tau_ext.luff, amplitude: -1.5e6, width_s: 0.3}
record:
  file: ../results/disturbance.csv
  variables: [ref.ref.luff, plant.q.luff, ctrl.cmd.luff, ctrl.saturated.luff, plant.tau_ext.luff]
metrics:
  - {name: luff, reference: ref.ref.luff, measured: plant.q.luff, command: ctrl.cmd.luff, saturated: ctrl.saturated.luff}
