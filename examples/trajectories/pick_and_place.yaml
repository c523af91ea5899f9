# Pick a sandwich panel from the pile, carry it to the facade, return.
# The panel hangs on the hook from 300 s to 520 s (events in pick_and_place.yaml).
axes: [slew, luff, extension, fork, basket, winch]
points:
  - {time_from_start_s: 0,   positions: [0.0,  0.30, 2.0, -0.30, 0.0, 1.0]}
  - {time_from_start_s: 20,  positions: [0.0,  0.30, 2.0, -0.30, 0.0, 1.0]}
  - {time_from_start_s: 90,  positions: [-0.8, 0.20, 3.0, -0.20, 0.0, 1.0]}
  - {time_from_start_s: 150, positions: [-0.8, 0.20, 3.0, -0.20, 0.0, 3.0]}
  - {time_from_start_s: 290, positions: [-0.8, 0.20, 3.0, -0.20, 0.0, 3.0]}
  - {time_from_start_s: 340, positions: [-0.8, 0.20, 3.0, -0.20, 0.0, 1.5]}
  - {time_from_start_s: 430, positions: [0.9,  0.70, 6.0, -0.70, 0.5, 1.5]}
  - {time_from_start_s: 480, positions: [0.9,  0.70, 6.0, -0.70, 0.5, 2.5]}
  - {time_from_start_s: 530, positions: [0.9,  0.70, 6.0, -0.70, 0.5, 2.5]}
  - {time_from_start_s: 600, positions: [0.0,  0.30, 2.0, -0.30, 0.0, 1.0]}
