# Identification excitation of the extension (the telescope cylinder and its chains), written by
# excitation.py: a proportional loop (gains.yaml, no integral action to hide
# friction) follows extension_trajectory.yaml: big steps (the speed), small steps
# (the proportional range), holds (the oil column and the compliance), slow
# reversals (friction, backlash), a chirp (the dynamics); twice, the second
# time with a 1000 kg panel picked up at 47 s. The other axes hold, valves
# closed. Runs unchanged through the hardware component (swap the plant's fmu
# line, as hil_step_response.yaml does).
#   build/default/master/telecosim run examples/identification/extension.yaml
simulation:
  stop_time_s: 94
  step_size_s: 0.01
  order: [ref, plant, ctrl]
components:
  ref:
    fmu: ../../build/default/fmus/reference.fmu
    parameters: {trajectory_file: extension_trajectory.yaml}
  ctrl:
    fmu: ../../build/default/fmus/joint_controller.fmu
    parameters:
      algorithm: pid
      gains_file: gains.yaml
      anti_windup: none           # no integral: back-calculation would build one
      # only the extension is driven; the others hold with their valves closed
      enabled.slew: false
      enabled.luff: false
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
  - {time_s: 47, set: plant.payload_mass_kg, value: 1000}
record:
  file: ../../results/identification/extension.csv
  variables: [ref.ref.*, plant.q.*, ctrl.cmd.*, plant.payload_mass_kg]
