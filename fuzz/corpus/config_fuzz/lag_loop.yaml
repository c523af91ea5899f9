# A closed loop that exists before the telehandler twin does: the reference
# source steps the luff set-point, the joint controller (PID or FOPID-P)
# drives a first-order lag standing in for the axis.
#   build/default/master/telecosim run examples/lag_loop.yaml --set ctrl.algorithm=pid
simulation:
  start_time_s: 0
  stop_time_s: 6
  step_size_s: 0.01
  algorithm: gauss_seidel
  order: [ref, plant, ctrl]
components:
  ref:
    fmu: ../build/default/fmus/reference.fmu
    parameters:
      signal.luff.kind: step
      signal.luff.amplitude: 0.3
      signal.luff.start_time_s: 0.5
  ctrl:
    fmu: ../build/default/fmus/joint_controller.fmu
    parameters:
      algorithm: fopid_p
  plant:
    fmu: ../build/default/fmus/first_order_lag.fmu
    parameters:
      tau_s: 0.4
      gain: 1.0
connections:
  - ref.ref.luff -> ctrl.ref.luff
  - ctrl.cmd.luff -> plant.u
  - plant.y -> ctrl.q.luff
record:
  file: ../results/lag_loop.csv
  variables: [ref.ref.luff, plant.y, ctrl.cmd.luff, ctrl.p.luff, ctrl.i.luff, ctrl.d.luff]
metrics:
  - name: luff
    reference: ref.ref.luff
    measured: plant.y
    command: ctrl.cmd.luff
    saturated: ctrl.saturated.luff
