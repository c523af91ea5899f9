# The step response hardware in the loop as pure co-simulation (FMI 3.0,
# FMI-LS-BUS): telehandler_can.fmu, the plant, speaks the machine's CAN
# protocol through its LS-BUS CAN bus terminal, and telehandler_ecu.fmu (the
# virtual ECU: the twin behind that protocol) answers through its own; the
# master connects the two terminals directly (buses:). No processes, no
# sockets: `telecosim run` alone runs it, with the results of
# hil_step_response.yaml (tests/hardware/ls_bus_hil_test.cpp compares them).
# The controller stays the FMI 2.0 joint_controller.fmu: a mixed system.
simulation:
  stop_time_s: 12
  step_size_s: 0.01
  order: [ref, plant, ecu, ctrl]  # the bus point after ecu: ctrl sees the answer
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
    fmu: ../build/default/fmus/fmi3/telehandler_can.fmu
    parameters: {bus: ls-bus, lockstep: true, command_period_s: 0.01}
  ecu:
    fmu: ../build/default/fmus/fmi3/telehandler_ecu.fmu
    parameters: {step_s: 0.01}
buses:
  - [plant.CAN, ecu.CAN]
connections:
  - ref.ref.* -> ctrl.ref.*
  - ctrl.cmd.* -> plant.cmd.*
  - plant.q.* -> ctrl.q.*
record:
  file: ../results/hil_step_response_lsbus.csv
  variables: [ref.ref.*, plant.q.*, ctrl.cmd.*, ctrl.saturated.*]
metrics:
  - {name: slew, reference: ref.ref.slew, measured: plant.q.slew, command: ctrl.cmd.slew, saturated: ctrl.saturated.slew}
  - {name: luff, reference: ref.ref.luff, measured: plant.q.luff, command: ctrl.cmd.luff, saturated: ctrl.saturated.luff}
  - {name: extension, reference: ref.ref.extension, measured: plant.q.extension, command: ctrl.cmd.extension, saturated: ctrl.saturated.extension}
  - {name: fork, reference: ref.ref.fork, measured: plant.q.fork, command: ctrl.cmd.fork, saturated: ctrl.saturated.fork}
