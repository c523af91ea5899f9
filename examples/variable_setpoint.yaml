# Variable set-point (the paper's Fig. 5 and Table 2): the luff and the
# extension follow smooth multi-level set-points (cubic between waypoints).
#   build/default/master/telecosim compare examples/variable_setpoint.yaml
simulation:
  stop_time_s: 25
  step_size_s: 0.01
  order: [ref, plant, ctrl]
comparison:
  title: Variable set point
  paper: {pid: 1.000, fopid_p: 0.763}
components:
  ref:
    fmu: ../build/default/fmus/reference.fmu
    parameters:
      trajectory_file: trajectories/variable_setpoint.yaml
      interpolation: cubic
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
  file: ../results/variable_setpoint.csv
  variables: [ref.ref.luff, plant.q.luff, ref.ref.extension, plant.q.extension, ctrl.cmd.luff, ctrl.cmd.extension]
metrics:
  - {name: luff, reference: ref.ref.luff, measured: plant.q.luff, command: ctrl.cmd.luff}
  - {name: extension, reference: ref.ref.extension, measured: plant.q.extension, command: ctrl.cmd.extension}
