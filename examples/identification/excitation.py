#!/usr/bin/python3
"""Writes the identification excitation of every axis: <axis>.yaml (the
scenario) and <axis>_trajectory.yaml (its set-points). Run from this folder
after changing a sequence; the files are committed.

Each pass (47 s), relative to the axis's starting position q0:
  2 s at q0                      the state at rest (the replay's initial state)
  big step up, 6 s               the valve saturates: its flow, i.e. the speed
  small step back and forth, 3 s each
                                 the valve's proportional range; holds let the
                                 oil column and the compliance ring out
  big step down, 6 s             the same the other way (a cylinder's annulus)
  slow ramp up, 8 s, and back down, 8 s
                                 reversals through zero speed: stiction,
                                 Coulomb and Stribeck friction, backlash
  chirp 0.2-2 Hz, 8 s            the compliance's and the oil column's dynamics
  back to q0, 3 s
The sequence runs twice, the second time with a 1000 kg panel on the hook
(picked up at 47 s): load-dependent friction and stiffness under load.
"""
import math

PASS_S = 47.0
# axis: (q0, up, down, small, ramp top, chirp amplitude, unit, note)
AXES = {
    "slew": (0.0, 0.4, -0.4, 0.03, 0.1, 0.02, "rad", "the slewing motor through its backlashed gear ring"),
    "luff": (0.3, 0.5, 0.25, 0.03, 0.38, 0.02, "rad", "the two lift cylinders on their pin triangle"),
    "extension": (2.0, 4.0, 1.0, 0.1, 2.5, 0.05, "m", "the telescope cylinder and its chains"),
    "fork": (-0.3, 0.0, -0.5, 0.03, -0.35, 0.02, "rad", "the carriage tilt cylinder"),
    "basket": (0.0, 0.5, -0.5, 0.03, 0.15, 0.02, "rad", "the backlashed basket rotator"),
    "crane": (0.0, 0.5, -0.3, 0.03, 0.1, 0.02, "rad", "the braked crane jib"),
    "winch": (1.0, 3.0, 0.5, 0.1, 1.5, 0.05, "m", "the winch motor and drum"),
}


def one_pass(q0, up, down, small, top, chirp):
    """(time, position) waypoints of one pass, from t = 0."""
    p = [(0, q0), (2, q0), (2.01, up), (8, up), (8.01, up - small), (11, up - small),
         (11.01, up), (14, up), (14.01, down), (20, down), (28, top), (36, down)]
    # chirp about `down`: f from 0.2 to 2 Hz over 8 s, sampled at 50 ms
    f0, f1, duration = 0.2, 2.0, 8.0
    k = (f1 - f0) / duration
    for i in range(1, int(duration / 0.05) + 1):
        t = i * 0.05
        phase = 2 * math.pi * (f0 * t + 0.5 * k * t * t)
        p.append((36 + t, down + chirp * math.sin(phase)))
    p.append((PASS_S, q0))
    return p


for axis, (q0, up, down, small, top, chirp, unit, note) in AXES.items():
    points = one_pass(q0, up, down, small, top, chirp)
    points += [(t + PASS_S, q) for t, q in points[1:]]
    with open(f"{axis}_trajectory.yaml", "w") as f:
        f.write(f"# {axis} identification set-points ({unit}), written by excitation.py (see there\n"
                f"# for what each part excites). Two passes of {PASS_S:g} s, the second with a panel.\n")
        f.write(f"axes: [{axis}]\npoints:\n")
        for t, q in points:
            f.write(f"  - {{time_from_start_s: {round(t, 3):g}, positions: [{q:.6g}]}}\n")
    others = [a for a in AXES if a != axis and a != "crane"]
    enabled = "".join(f"      enabled.{a}: false\n" for a in others)
    if axis == "crane":
        enabled += "      enabled.crane: true          # the crane is not driven by default\n"
    with open(f"{axis}.yaml", "w") as f:
        f.write(f"""# Identification excitation of the {axis} ({note}), written by
# excitation.py: a proportional loop (gains.yaml, no integral action to hide
# friction) follows {axis}_trajectory.yaml: big steps (the speed), small steps
# (the proportional range), holds (the oil column and the compliance), slow
# reversals (friction, backlash), a chirp (the dynamics); twice, the second
# time with a 1000 kg panel picked up at {PASS_S:g} s. The other axes hold, valves
# closed. Runs unchanged through the hardware component (swap the plant's fmu
# line, as hil_step_response.yaml does).
#   build/default/master/telecosim run examples/identification/{axis}.yaml
simulation:
  stop_time_s: {2 * PASS_S:g}
  step_size_s: 0.01
  order: [ref, plant, ctrl]
components:
  ref:
    fmu: ../../build/default/fmus/reference.fmu
    parameters: {{trajectory_file: {axis}_trajectory.yaml}}
  ctrl:
    fmu: ../../build/default/fmus/joint_controller.fmu
    parameters:
      algorithm: pid
      gains_file: gains.yaml
      anti_windup: none           # no integral: back-calculation would build one
      # only the {axis} is driven; the others hold with their valves closed
{enabled}  plant:
    fmu: ../../build/default/fmus/telehandler_twin.fmu
connections:
  - ref.ref.* -> ctrl.ref.*
  - ctrl.cmd.* -> plant.cmd.*
  - plant.q.* -> ctrl.q.*
events:
  - {{time_s: {PASS_S:g}, set: plant.payload_mass_kg, value: 1000}}
record:
  file: ../../results/identification/{axis}.csv
  variables: [ref.ref.*, plant.q.*, ctrl.cmd.*, plant.payload_mass_kg]
""")
print("wrote", ", ".join(f"{a}.yaml" for a in AXES))
