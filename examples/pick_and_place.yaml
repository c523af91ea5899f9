# Pick-and-place (the paper's Fig. 6): a construction sequence on six axes,
# the crane held by its brake; a 400 kg sandwich panel hangs on the hook from
# 300 s to 520 s. NRMSE and NMAE per joint and their means (the paper:
# 22.0 % -> 4.3 % and 13.6 % -> 2.5 % on the real machine).
#   build/default/master/telecosim compare examples/pick_and_place.yaml
simulation:
  stop_time_s: 600
  step_size_s: 0.01
  order: [ref, plant, ctrl]
comparison:
  title: Pick and place
components:
  ref:
    fmu: ../build/default/fmus/reference.fmu
    parameters:
      trajectory_file: trajectories/pick_and_place.yaml
      interpolation: cubic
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
  - {time_s: 300, set: plant.payload_mass_kg, value: 400}
  - {time_s: 520, set: plant.payload_mass_kg, value: 0}
record:
  file: ../results/pick_and_place.csv
  decimation: 10
  variables: [ref.ref.*, plant.q.*, plant.joint.*, ctrl.cmd.*, plant.payload_mass_kg]
metrics:
  - {name: slew, reference: ref.ref.slew, measured: plant.q.slew}
  - {name: luff, reference: ref.ref.luff, measured: plant.q.luff}
  - {name: extension, reference: ref.ref.extension, measured: plant.q.extension}
  - {name: fork, reference: ref.ref.fork, measured: plant.q.fork}
  - {name: basket, reference: ref.ref.basket, measured: plant.q.basket}
  - {name: winch, reference: ref.ref.winch, measured: plant.q.winch}
