# Multi-level set-points for the luff and extension axes (held between).
axes: [luff, extension]
points:
  - {time_from_start_s: 0, positions: [0.30, 2.0]}
  - {time_from_start_s: 2, positions: [0.30, 2.0]}
  - {time_from_start_s: 5, positions: [0.40, 2.8]}
  - {time_from_start_s: 9, positions: [0.40, 2.8]}
  - {time_from_start_s: 12, positions: [0.25, 3.5]}
  - {time_from_start_s: 16, positions: [0.25, 3.5]}
  - {time_from_start_s: 19, positions: [0.35, 2.5]}
  - {time_from_start_s: 25, positions: [0.35, 2.5]}
