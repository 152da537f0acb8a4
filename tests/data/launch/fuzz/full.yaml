domain: 7
dds_config: "<CycloneDDS/>"
grace_period: 1.5
components:
  - {name: a, namespace: n, binary: x, args: [--rate, "0"], params: {p: {q: 1}}, restart: on-failure, max_restarts: 2, wait: true, required: false, clock: lockstep}
  - {name: b, executable: y}
main: n/a
