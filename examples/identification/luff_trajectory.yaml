# Luff excitation set-points (rad). Holds of 4 s let the oil column and the
# compliance ring out (their stiffness and damping); big steps saturate the
# valve (its flow: the speed); small steps stay proportional; the slow ramps
# reverse through zero speed at 0.38 rad (stiction, Coulomb and Stribeck
# friction; the backlash if any).
# The sequence runs twice (0-72 s, 72-144 s).
axes: [luff]
points:
  - {time_from_start_s: 0, positions: [0.30]}
  - {time_from_start_s: 2, positions: [0.30]}
  - {time_from_start_s: 2.01, positions: [0.50]}
  - {time_from_start_s: 10, positions: [0.50]}
  - {time_from_start_s: 10.01, positions: [0.47]}
  - {time_from_start_s: 14, positions: [0.47]}
  - {time_from_start_s: 14.01, positions: [0.50]}
  - {time_from_start_s: 18, positions: [0.50]}
  - {time_from_start_s: 18.01, positions: [0.25]}
  - {time_from_start_s: 26, positions: [0.25]}
  - {time_from_start_s: 46, positions: [0.38]}
  - {time_from_start_s: 66, positions: [0.25]}
  - {time_from_start_s: 72, positions: [0.30]}
  - {time_from_start_s: 74, positions: [0.30]}
  - {time_from_start_s: 74.01, positions: [0.50]}
  - {time_from_start_s: 82, positions: [0.50]}
  - {time_from_start_s: 82.01, positions: [0.47]}
  - {time_from_start_s: 86, positions: [0.47]}
  - {time_from_start_s: 86.01, positions: [0.50]}
  - {time_from_start_s: 90, positions: [0.50]}
  - {time_from_start_s: 90.01, positions: [0.25]}
  - {time_from_start_s: 98, positions: [0.25]}
  - {time_from_start_s: 118, positions: [0.38]}
  - {time_from_start_s: 138, positions: [0.25]}
  - {time_from_start_s: 144, positions: [0.30]}
