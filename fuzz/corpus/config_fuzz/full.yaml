simulation: {start_time_s: 0, stop_time_s: 1, step_size_s: 0.01, algorithm: jacobi, order: [a]}
components:
  a:
    fmu: /nonexistent.fmu
    isolation: process
    call_timeout_s: 2
    parameters: {gains_file: g.yaml, k: 1}
connections:
  - a.y -> a.u
events:
  - {time_s: 0.5, set: a.u, value: 1}
  - {time_s: 0.6, ramp: a.u, to: 2, duration_s: 0.1}
  - {time_s: 0.8, impulse: a.u, amplitude: 1, width_s: 0.01}
record: {file: r.csv, variables: [a.*], decimation: 2}
metrics:
  - {name: m, reference: a.u, measured: a.y, settling_band: 0.05}
comparison: {title: t, controller: a, paper: {pid: 1, fopid_p: 2}}
