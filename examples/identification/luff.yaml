# Identification excitation of the luff: a proportional loop (gains.yaml)
# follows luff_trajectory.yaml twice, the second time with a 1000 kg panel on
# the hook (picked up at 72 s: load-dependent friction and the oil column's
# stiffness under load). The other axes hold. Runs unchanged through the
# hardware component (swap the plant's fmu line, as hil_step_response.yaml).
#   build/default/master/telecosim run examples/identification/luff.yaml
simulation:
  stop_time_s: 144
  step_size_s: 0.01
  order: [ref, plant, ctrl]
components:
  ref:
    fmu: ../../build/default/fmus/reference.fmu
    parameters: {trajectory_file: luff_trajectory.yaml}
  ctrl:
    fmu: ../../build/default/fmus/joint_controller.fmu
    parameters:
      algorithm: pid
      gains_file: gains.yaml
      anti_windup: none           # no integral: back-calculation would build one
      # only the luff is driven; the others hold with their valves closed
      enabled.slew: false
      enabled.extension: false
      enabled.fork: false
      enabled.basket: false
      enabled.winch: false
  plant:
    fmu: ../../build/default/fmus/telehandler_twin.fmu
connections:
  - ref.ref.* -> ctrl.ref.*
  - ctrl.cmd.* -> plant.cmd.*
  - plant.q.* -> ctrl.q.*
events:
  - {time_s: 72, set: plant.payload_mass_kg, value: 1000}
record:
  file: ../../results/identification/luff.csv
  variables: [ref.ref.*, plant.q.*, ctrl.cmd.*, plant.payload_mass_kg]
